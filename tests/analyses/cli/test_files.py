"""What commands leave on disk: the .db alone holds every finished generation; readers and refusals leave nothing."""

import shutil
import signal
import sqlite3
import subprocess
import sys
import time

import pytest

from evolve.store import content_digest
from tests.analyses.helpers import one_line_error, run


def _names(directory):
    return sorted(p.name for p in directory.iterdir())


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    from analyses.cli.main import main

    path = tmp_path_factory.mktemp("files") / "s.db"
    assert main(["evolve", "--problem", "rugged:n_control=6,n_morphology=2", "--population", "12",
                 "--generations", "3", "--db", str(path)]) == 0
    return path


def test_a_finished_store_is_one_file_and_readers_leave_none(capsys, store):
    assert _names(store.parent) == ["s.db"]  # no lock file outlives its writer
    for argv in (["runs", str(store)], ["lineage", str(store), "--individual", "20"],
                 ["replay", str(store), "--individual", "20"], ["report-evolution", str(store), "--out",
                                                               str(store.parent / "rep")]):
        code, _, _ = run(capsys, *argv)
        assert code == 0
    assert [n for n in _names(store.parent) if n.startswith("s.db")] == ["s.db"]


def test_an_old_store_left_in_wal_mode_is_read_without_new_files(capsys, store, tmp_path):
    old = tmp_path / "old.db"
    shutil.copy(store, old)
    con = sqlite3.connect(old)
    con.execute("PRAGMA journal_mode = WAL")  # as every store was left before this version
    con.close()
    assert _names(tmp_path) == ["old.db"]
    code, out, _ = run(capsys, "runs", str(old))
    assert code == 0 and "completed" in out and _names(tmp_path) == ["old.db"]


def test_refusals_leave_nothing_beside_a_file_that_is_not_a_store(capsys, tmp_path):
    junk = tmp_path / "junk.db"
    junk.write_bytes(b"not a store" * 50)
    for argv in (["evolve", "--db", str(junk), "--resume"], ["evolve", "--db", str(junk), "--force"],
                 ["runs", str(junk)], ["knockout", str(junk), "--improvements"],
                 ["report-evolution", str(junk), "--out", str(tmp_path / "r")], ["backup", str(junk),
                                                                                str(tmp_path / "b.db")]):
        code, _, err = run(capsys, *argv)
        assert code == 2 and one_line_error(err), argv
    assert _names(tmp_path) == ["junk.db"] and junk.read_bytes() == b"not a store" * 50


def test_a_directory_given_as_a_store_is_named_a_directory(capsys, tmp_path):
    code, _, err = run(capsys, "runs", str(tmp_path))
    assert code == 2 and one_line_error(err) and "is a directory, not a store" in err


def test_backup_copies_a_store_being_written_and_never_overwrites(capsys, store, tmp_path):
    db = tmp_path / "w.db"
    proc = subprocess.Popen([sys.executable, "-m", "analyses.cli", "evolve", "--run-set", "2", "--steps", "300",
                             "--population", "24", "--generations", "30", "--db", str(db)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        copy = tmp_path / "copy.db"
        t = time.monotonic()
        while True:  # wait for the first generation, then copy while the run writes
            code, out, _ = run(capsys, "backup", str(db), str(copy)) if db.exists() else (1, "", "")
            if code == 0 and "generations 0 completed" not in out and "generations -1" not in out:
                break
            copy.unlink(missing_ok=True)
            assert time.monotonic() - t < 60
            time.sleep(0.2)
        assert proc.poll() is None  # the run was still writing
        # the .db file alone, copied by hand mid-run (as people do), also holds the finished generations:
        # those the backup's reads held back reach it at the next generation's checkpoint
        assert _copied_alone(db, tmp_path / "alone.db", proc) >= 1
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait()
    assert _names(tmp_path).count("copy.db") == 1 and not (tmp_path / "copy.db-wal").exists()
    code, _, err = run(capsys, "backup", str(store), str(copy))
    assert code == 2 and one_line_error(err) and "never overwrites" in err
    whole = tmp_path / "whole.db"
    code, _, _ = run(capsys, "backup", str(store), str(whole))
    a, b = sqlite3.connect(store), sqlite3.connect(whole)
    assert code == 0 and content_digest(a) == content_digest(b)
    a.close()
    b.close()


def _copied_alone(db, alone, proc, wait=60.0):
    """The generations completed in a plain file copy of ``db`` (no -wal, no SQLite lock taken), copied
    again until one holds a finished generation or ``wait`` s pass; the run must still be writing."""
    t, completed = time.monotonic(), 0
    while completed < 1 and time.monotonic() - t < wait:
        shutil.copy(db, alone)
        a = sqlite3.connect(f"file:{alone}?mode=ro&immutable=1", uri=True)
        try:
            completed = a.execute("SELECT generations_completed FROM runs").fetchone()[0]
        except sqlite3.DatabaseError:  # copied while a checkpoint was being written
            pass
        finally:
            a.close()
        assert proc.poll() is None  # still mid-run
        time.sleep(0.1)
    return completed


def _without_tables(path):
    """A file whose meta says it is a schema-2 store, and nothing else (as a damaged or foreign copy may be)."""
    con = sqlite3.connect(path)
    con.execute("CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)")
    con.executemany("INSERT INTO meta VALUES (?, ?)", [("application", "landscape-lineage"), ("schema_version", "2")])
    con.commit()
    con.close()
    return path


_READERS = (["walks", "--store", "{db}", "--final-bests"], ["project", "{db}", "--out", "{dir}/p"],
            ["bypass", "{db}", "--final-bests", "--out", "{dir}/b"], ["stn", "{db}", "--out", "{dir}/s"],
            ["report-landscape", "{db}", "--out", "{dir}/r"],
            ["report-networks", "--stores", "{db}", "--out", "{dir}/n"],
            ["lon", "--space", "body", "--store", "{db}", "--body", "0", "--out", "{dir}/l"],
            ["backup", "{db}", "{dir}/copy.db"], ["runs", "{db}"], ["evolve", "--db", "{db}", "--resume"])


@pytest.mark.parametrize("argv", _READERS, ids=lambda a: a[0])
def test_a_store_without_its_tables_is_one_line_in_every_reader_and_leaves_nothing(capsys, tmp_path, argv):
    db = _without_tables(tmp_path / "t.db")
    before = db.read_bytes()
    code, _, err = run(capsys, *[a.format(db=db, dir=tmp_path) for a in argv])
    assert code == 2 and one_line_error(err), err
    assert "t.db is a landscape lineage store of schema 2 without its tables runs, individuals" in err
    assert _names(tmp_path) == ["t.db"] and db.read_bytes() == before


def _damage(path):
    """Overwrites the root page of a store's individuals table (its runs table stays readable)."""
    with sqlite3.connect(path) as con:
        (root,) = con.execute("SELECT rootpage FROM sqlite_master WHERE name = 'individuals'").fetchone()
        (size,) = con.execute("PRAGMA page_size").fetchone()
    con.close()
    with path.open("r+b") as f:
        f.seek((root - 1) * size)
        f.write(b"\xa5" * 64)


def test_a_damaged_store_is_never_written_and_only_writers_offer_resume(capsys, store, tmp_path):
    db = tmp_path / "d.db"
    shutil.copy(store, db)
    _damage(db)
    before = db.read_bytes()
    code, out, err = run(capsys, "evolve", "--db", str(db), "--resume")
    assert code == 2 and one_line_error(err) and "d.db is damaged (SQLite: " in err and "left as it is" in err
    assert "every run is completed" not in out
    code, out, err = run(capsys, "evolve", "--db", str(db), "--resume", "--generations", "5")
    assert code == 2 and "is damaged" in err
    code, out, err = run(capsys, "backup", str(db), str(tmp_path / "copy.db"))
    assert code == 2 and one_line_error(err) and "is damaged" in err and "no copy was made" in err and not out
    for argv in (["runs", str(db)], ["report-evolution", str(db), "--out", str(tmp_path / "r")]):
        code, _, err = run(capsys, *argv)
        assert code == 2 and one_line_error(err) and "damaged" in err and "--resume" not in err, err
    assert db.read_bytes() == before
    assert [n for n in _names(tmp_path) if n != "r"] == ["d.db"]  # a refused resume leaves no lock
