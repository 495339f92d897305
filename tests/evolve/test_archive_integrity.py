"""An archive cannot be misread: read-only to every writer, checked by every reader, and nothing left behind.

Each refusal is one line, a non-zero exit, and every file's bytes as they were (hashed before and after).
"""

import hashlib
import re
import shutil
import signal
import sqlite3
import subprocess
import sys
from contextlib import closing
from pathlib import Path

import pytest

from analyses.cli.main import main
from evolve import Lineage, SerialExecutor, open_store
from evolve.archive_check import MANIFEST, content_digest, recorded
from evolve.backup import backup
from evolve.study import run_study
from evolve.study_file import read_study
from evolve.study_status import study_status
from landscape.errors import InputError
from tests.analyses.helpers import one_line_error, run
from tests.evolve.helpers import GA, SYNTHETIC, tiny_study

STUDY = tiny_study()

REPLICATION = Path(__file__).parents[2] / "reports" / "replication" / "archive"


def _hashes(folder: Path) -> dict[str, str]:
    """Every file under a folder, by relative name, with its SHA-256."""
    return {str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(folder.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def made(tmp_path_factory):
    folder = tmp_path_factory.mktemp("study")
    (folder / "study.toml").write_text(STUDY)
    run_study(read_study(folder / "study.toml"), SerialExecutor)
    return folder


@pytest.fixture
def study(made, tmp_path):
    shutil.copytree(made, tmp_path / "s")
    return tmp_path / "s"


def _archive(folder: Path) -> Path:
    return folder / "archive" / "seta-seed1.lineage"


def _refused(capsys, folder: Path, *argv: str, match: str) -> None:
    before = _hashes(folder)
    code, _, err = run(capsys, *argv)
    assert code != 0 and one_line_error(err) and match in err, err
    assert _hashes(folder) == before


def test_an_archive_records_its_digests_and_nothing_is_left_beside_it(study):
    archive = _archive(study)
    assert sorted(p.name for p in archive.parent.iterdir()) == [MANIFEST, archive.name]
    assert recorded(archive.parent) == {archive.name: hashlib.sha256(archive.read_bytes()).hexdigest()}
    with closing(sqlite3.connect(f"file:{archive}?mode=ro", uri=True)) as con:
        (stored,) = con.execute("SELECT value FROM meta WHERE key = 'archive_digest'").fetchone()
        assert stored == content_digest(con)
    assert not [p for p in (study / "work").iterdir() if p.name.endswith((".lock", "-wal", "-shm", ".creating"))]


@pytest.mark.parametrize("flags", [["--resume", "--generations", "9"], ["--resume"],
                                   ["--force", "--problem", "rugged:n_control=8,k=3"]])
def test_an_archive_is_read_only_to_evolve(capsys, study, flags):
    _refused(capsys, study, "evolve", "--db", str(_archive(study)), *flags, match="is an archive, read-only")


def test_an_archive_is_read_only_to_every_writer(study):
    archive = _archive(study)
    before = _hashes(study)
    for mode in ("append", "overwrite"):
        with pytest.raises(InputError, match="is an archive, read-only to every writer"):
            open_store(archive, mode=mode)
    elsewhere = study / "copy.lineage"  # away from its DIGESTS: its meta says what it is
    shutil.copy(archive, elsewhere)
    before[elsewhere.name] = _hashes(study)[elsewhere.name]
    with pytest.raises(InputError, match="is an archive, read-only"):
        open_store(elsewhere, mode="append")
    # A study whose work store is an archive does not continue it
    shutil.copy(archive, study / "work" / "seta-seed1.db")
    before["work/seta-seed1.db"] = _hashes(study)["work/seta-seed1.db"]
    archive.unlink()
    del before["archive/seta-seed1.lineage"]
    with pytest.raises(InputError, match="is an archive, read-only"):
        run_study(read_study(study / "study.toml"), SerialExecutor)
    assert _hashes(study) == before


def _page(path: Path) -> None:
    data = bytearray(path.read_bytes())
    middle = len(data) // 4096 // 2 * 4096  # a page of rows, not of meta
    data[middle:middle + 4096] = bytes(range(256)) * 16
    path.write_bytes(bytes(data))


def _short(path: Path) -> None:
    path.write_bytes(path.read_bytes()[:-1])


def _flip(path: Path) -> None:
    data = bytearray(path.read_bytes())
    data[len(data) // 2] ^= 0x10
    path.write_bytes(bytes(data))


def _row(path: Path) -> None:
    with closing(sqlite3.connect(path)) as con, con:
        con.execute("DELETE FROM populations WHERE generation = 2")


DAMAGE = {"page": _page, "short": _short, "flip": _flip, "row": _row}


@pytest.mark.parametrize("damage", sorted(DAMAGE))
def test_a_damaged_archive_is_refused_by_every_reader(capsys, study, damage):
    archive = _archive(study)
    DAMAGE[damage](archive)
    toml = str(study / "study.toml")
    for argv in (("study", "status", toml), ("study", "run", toml), ("study", "digest", toml),
                 ("runs", str(archive)), ("lineage", str(archive), "--individual", "0")):
        _refused(capsys, study, *argv, match=f"{archive} is damaged")
    before = _hashes(study)
    for read in (lambda: Lineage(archive), lambda: study_status(read_study(toml)),
                 lambda: backup(archive, study / "b.lineage")):
        with pytest.raises(InputError, match="is damaged"):
            read()
    assert _hashes(study) == before


@pytest.mark.parametrize("damage", sorted(DAMAGE))
def test_an_archive_away_from_its_digests_file_is_checked_by_its_own(study, damage):
    archive = study / "away.lineage"
    shutil.copy(_archive(study), archive)
    Lineage(archive).close()  # whole, it is read
    DAMAGE[damage](archive)
    if damage == "flip":  # a byte its rows do not use: only DIGESTS sees that; a row's byte is seen by its own digest
        with closing(sqlite3.connect(f"file:{archive}?mode=ro", uri=True)) as con:
            con.execute("SELECT * FROM individuals").fetchall()
        shutil.copy(_archive(study), archive)
        with closing(sqlite3.connect(archive)) as con, con:
            con.execute("UPDATE generation_stats SET best = best + 1e-12 WHERE generation = 1")
    before = archive.read_bytes()
    with pytest.raises(InputError, match=re.escape(f"{archive} is damaged")):
        Lineage(archive)
    assert archive.read_bytes() == before


def _old(path: Path, to: Path) -> Path:
    """A committed archive, written before digests (no meta digest), copied away from DIGESTS."""
    shutil.copy(path, to)
    with closing(sqlite3.connect(f"file:{to}?mode=ro", uri=True)) as con:
        assert con.execute("SELECT 1 FROM meta WHERE key = 'archive_digest'").fetchone() is None
    return to


def test_an_archive_of_an_older_version_is_read_and_its_digest_recorded_once_checked(capsys, study):
    old = sorted(REPLICATION.glob("*.lineage"))[0]
    assert recorded(REPLICATION)[old.name] == hashlib.sha256(old.read_bytes()).hexdigest()  # committed beside it
    archive = _archive(study)
    with closing(sqlite3.connect(archive)) as con, con:  # what an older version wrote: no digest of its own
        con.execute("DELETE FROM meta WHERE key = 'archive_digest'")
    (archive.parent / MANIFEST).unlink()
    before = archive.read_bytes()
    Lineage(archive).close()
    code, out, _ = run(capsys, "study", "status", str(study / "study.toml"))
    assert code == 0 and "1 archive has no digest in" in out and "landscape study digest" in out
    assert not (archive.parent / MANIFEST).exists()  # status writes nothing
    assert run_study(read_study(study / "study.toml"), SerialExecutor) == []  # nothing to evolve; it records
    assert archive.read_bytes() == before
    assert recorded(archive.parent) == {archive.name: hashlib.sha256(before).hexdigest()}
    code, out, _ = run(capsys, "study", "status", str(study / "study.toml"))
    assert code == 0 and "no digest" not in out
    code, out, _ = run(capsys, "study", "digest", str(study / "study.toml"))
    assert code == 0 and "0 archives recorded (every archive had its digest)" in out
    _row(archive)
    with pytest.raises(InputError, match="is damaged: its SHA-256 is not the one"):
        Lineage(archive)


@pytest.mark.parametrize("damage", ["page", "short"])
def test_an_older_archive_without_any_digest_is_still_checked_page_by_page(tmp_path, damage):
    old = _old(sorted(REPLICATION.glob("*.lineage"))[1], tmp_path / "old.lineage")
    Lineage(old).close()
    DAMAGE[damage](old)
    before = old.read_bytes()
    with pytest.raises(InputError, match=r"old\.lineage is damaged"):
        Lineage(old)
    assert old.read_bytes() == before


def test_resume_of_a_finished_store_writes_nothing_and_leaves_nothing(capsys, tmp_path):
    store = tmp_path / "s.db"
    assert main(["evolve", "--problem", "rugged:n_control=8,k=3", "--population", "12", "--generations", "2",
                 "--db", str(store)]) == 0
    capsys.readouterr()
    before = _hashes(tmp_path)
    assert list(before) == ["s.db"]
    code, out, _ = run(capsys, "evolve", "--db", str(store), "--resume")
    assert code == 0 and "nothing to resume" in out
    assert main(["evolve", "--db", str(store), "--resume", "--generations", "2"]) == 0
    assert _hashes(tmp_path) == before


def test_a_refused_resume_writes_nothing_and_leaves_no_lock(capsys, tmp_path):
    empty = tmp_path / "e.db"
    open_store(empty, mode="create").close()  # a store whose creation stopped before its runs
    with closing(sqlite3.connect(empty)) as con, con:
        con.execute("INSERT INTO meta VALUES ('note', 'not empty, no runs')")
    _refused(capsys, tmp_path, "evolve", "--db", str(empty), "--resume", match="holds no runs")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["e.db"]


def test_backup_changes_no_byte_of_the_source_beside_a_killed_writer(tmp_path):
    store = tmp_path / "s.db"
    con = open_store(store, mode="create")
    from evolve import create_runs
    create_runs(con, 1, seed=3, problem=SYNTHETIC.describe(), ga=GA)
    con.close()
    code = ("import os, signal\nfrom evolve import open_store\n"
            f"con = open_store({str(store)!r}, mode='append')\n"
            "with con:\n    con.execute(\"UPDATE runs SET status = 'running'\")\n"
            "os.kill(os.getpid(), signal.SIGKILL)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True)
    assert out.returncode == -signal.SIGKILL
    assert {p.name for p in tmp_path.iterdir()} >= {"s.db", "s.db-wal", "s.db-shm"}
    before = _hashes(tmp_path)
    backup(store, tmp_path / "copy.db")
    after = _hashes(tmp_path)
    assert after.pop("copy.db") and after == before
    with closing(sqlite3.connect(tmp_path / "copy.db")) as con:
        assert con.execute("SELECT status FROM runs").fetchone() == ("running",)  # the -wal's commit is in it


def test_a_study_killed_while_archiving_leaves_nothing_once_resumed(made, tmp_path):
    folder = tmp_path / "s"
    shutil.copytree(made, folder)
    archive = _archive(folder)
    archive.unlink()
    (archive.parent / MANIFEST).unlink(missing_ok=True)
    # Killed as the archive, written whole, was to take its name; and what an older version left when killed
    code = ("import os, signal\nfrom evolve import SerialExecutor\n"
            "from evolve.study import run_study\nfrom evolve.study_file import read_study\n"
            "rename = os.replace\n"
            "os.replace = lambda a, b: (os.kill(os.getpid(), signal.SIGKILL) if '.lineage.' in str(a)\n"
            "                           else rename(a, b))\n"
            f"run_study(read_study({str(folder / 'study.toml')!r}), SerialExecutor)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, cwd=Path(__file__).parents[2])
    assert out.returncode == -signal.SIGKILL, out.stderr
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True)
    for suffix in (".tmp.creating", ".tmp.lock", ".tmp"):
        (archive.parent / f".{archive.name}.{int(dead.stdout)}{suffix}").write_bytes(b"")
    left = sorted(p.name for p in archive.parent.iterdir())
    assert len(left) >= 4 and all(name.startswith(f".{archive.name}.") for name in left)
    assert run_study(read_study(folder / "study.toml"), SerialExecutor)  # archived now
    assert sorted(p.name for p in archive.parent.iterdir()) == [MANIFEST, archive.name]
    assert sorted(p.name for p in (folder / "work").iterdir()) == ["seta-seed1.db"]  # no .db.lock once it ends


def test_every_committed_archive_is_the_one_its_digest_was_recorded_for():
    lines = recorded(REPLICATION)
    assert len(lines) >= 81  # the archives committed before digests, and those since
    for name, digest in lines.items():
        path = REPLICATION / name
        assert path.exists() and hashlib.sha256(path.read_bytes()).hexdigest() == digest, name
