"""A MuJoCo store, archive or study read where mujoco cannot be imported: one line, exit 2, nothing written.

The store is real (a tiny study evolved under MuJoCo), then mujoco is made unimportable, as on a machine
without the extra, and every command that reads the store's physics is run on it.
"""

import hashlib
import subprocess
import sys
from pathlib import Path

import pytest

from analyses.cli.main import main
from tests.analyses.helpers import TINY_MUJOCO_STUDY as STUDY
from tests.analyses.helpers import one_line_error, run

pytest.importorskip("mujoco", reason="the mujoco extra is not installed (pip install 'landscape[mujoco]')")


SAID = "pip install 'landscape[mujoco]'"


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    """A study of one run a set evolved under MuJoCo: its file, its stores (work/) and archives (archive/)."""
    folder = tmp_path_factory.mktemp("mujoco-study")
    (folder / "study.toml").write_text(STUDY)
    code = main(["study", "run", str(folder / "study.toml"), "--workers", "1"])
    assert code == 0 and sorted(p.name for p in (folder / "work").glob("*.db")) == ["set1-seed11.db", "set2-seed12.db"]
    return folder


def _tree(folder: Path) -> dict[str, str]:
    return {str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest() if p.is_file() else "dir"
            for p in sorted(folder.rglob("*"))}


def _readers(folder: Path) -> dict[str, list[str]]:
    store, archive, file = (str(folder / "work/set2-seed12.db"), str(folder / "archive/set2-seed12.lineage"),
                            str(folder / "study.toml"))
    out = str(folder / "out")
    return {
        "replay": ["replay", store, "--individual", "17"],
        "replay an archive": ["replay", archive, "--individual", "11"],  # an archive keeps the final bests' lines
        "knockout": ["knockout", store, "--individual", "17"],
        "knockout mutants": ["knockout", store, "--mutants", "--report", out],  # one generation: no improvement
        "walks": ["walks", "--store", store, "--individual", "17", "--length", "2", "--csv", out],
        "lon": ["lon", "--store", store, "--run-set", "2", "--budget", "10", "--out", out],
        "robustness": ["robustness", store],
        "smoothing": ["smoothing", store],
        "stn": ["stn", store, "--out", out],
        "project": ["project", store, "--out", out],
        "bypass": ["bypass", store, "--pair", "11,17"],
        "test-bypass": ["test-bypass", store],
        "report-evolution": ["report-evolution", store, "--out", out],
        "report-landscape": ["report-landscape", store, "--out", out],
        "report-networks": ["report-networks", "--stores", store, "--out", out],
        "evolve resumed further": ["evolve", "--resume", "--db", store, "--generations", "2"],
        "compare resumed": ["compare", "--resume", "--db", store],
        "bench slip": ["bench", "--part", "slip", "--store", store],
        "bench chaos": ["bench", "--part", "chaos", "--store", store],
        "study status": ["study", "status", file],
        "study run": ["study", "run", file, "--workers", "1"],
        "report-replication": ["report-replication", file, "--out", out],
    }


@pytest.mark.parametrize("reader", sorted(_readers(Path("."))))
def test_a_mujoco_store_without_mujoco_is_one_line_and_writes_nothing(capsys, monkeypatch, study, reader):
    before = _tree(study)
    monkeypatch.setitem(sys.modules, "mujoco", None)  # as on a machine without the extra
    code, out, err = run(capsys, *_readers(study)[reader])
    assert code == 2 and one_line_error(err) and SAID in err and "engine 'mujoco'" in err and out == ""
    assert _tree(study) == before


def test_what_needs_no_physics_still_reads_a_mujoco_store(capsys, monkeypatch, study):
    monkeypatch.setitem(sys.modules, "mujoco", None)
    code, out, err = run(capsys, "runs", str(study / "work/set2-seed12.db"))
    assert code == 0 and "completed" in out and err == ""
    code, out, err = run(capsys, "lineage", str(study / "work/set2-seed12.db"), "--individual", "17")
    assert code == 0 and "mutation of" in out
    code, out, err = run(capsys, "replay", str(study / "archive/set2-seed12.lineage"), "--individual", "0")
    assert code == 2 and one_line_error(err) and "its ids run from 11 to 11" in err  # an archive keeps the best's line


def test_a_fresh_interpreter_without_mujoco_refuses_the_study_in_one_line(study):
    before = _tree(study)
    block = ("import sys; sys.modules['mujoco'] = None; from analyses.cli.main import main; "
             "raise SystemExit(main(sys.argv[1:]))")
    done = subprocess.run([sys.executable, "-c", block, "study", "status", str(study / "study.toml")],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 2 and one_line_error(done.stderr) and SAID in done.stderr and done.stdout == ""
    assert _tree(study) == before
