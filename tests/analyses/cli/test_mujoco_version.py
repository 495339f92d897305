"""A MuJoCo run's bits depend on MuJoCo's version: it is never resumed, continued in a study, or cached under another.

The stores are real (a tiny study evolved under MuJoCo); another version is shown to the code by
changing what :func:`evolve.provenance.versions` reports, as a machine with another MuJoCo would.
"""

import hashlib
from pathlib import Path

import pytest

import evolve.runs
import evolve.study_numerics
from analyses.cli.main import main
from evolve.cache import problem_key
from evolve.provenance import fitness_identity, mujoco_version_of, uses_mujoco, versions
from landscape.biped.config import SimConfig
from landscape.biped.problem import make_problem
from tests.analyses.helpers import TINY_MUJOCO_STUDY as STUDY
from tests.analyses.helpers import one_line_error

pytest.importorskip("mujoco", reason="the mujoco extra is not installed (pip install 'landscape[mujoco]')")



@pytest.fixture(scope="module")
def study(tmp_path_factory):
    folder = tmp_path_factory.mktemp("mujoco-version")
    (folder / "study.toml").write_text(STUDY)
    assert main(["study", "run", str(folder / "study.toml"), "--workers", "1"]) == 0
    return folder


def _tree(folder: Path) -> dict[str, str]:
    return {str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(folder.rglob("*"))
            if p.is_file()}


def _another_mujoco(monkeypatch, module) -> None:
    monkeypatch.setattr(module, "versions", lambda: {**versions(), "mujoco": "0.0.1"})


def test_a_mujoco_run_is_not_resumed_under_another_mujoco(capsys, monkeypatch, study):
    before = _tree(study)
    _another_mujoco(monkeypatch, evolve.runs)
    code = main(["evolve", "--resume", "--db", str(study / "work/set2-seed12.db"), "--generations", "2"])
    err = capsys.readouterr().err
    assert code == 2 and one_line_error(err)
    assert f"was evolved under MuJoCo {versions()['mujoco']} and this machine has 0.0.1" in err
    assert f"pip install mujoco=={versions()['mujoco']}" in err
    assert _tree(study) == before
    monkeypatch.undo()  # under its own version it resumes
    assert main(["evolve", "--resume", "--db", str(study / "work/set2-seed12.db"), "--generations", "2"]) == 0


def test_a_mujoco_study_is_not_continued_under_another_mujoco(capsys, monkeypatch, study):
    before = _tree(study)
    _another_mujoco(monkeypatch, evolve.study_numerics)
    code = main(["study", "run", str(study / "study.toml"), "--workers", "1"])
    err = capsys.readouterr().err
    assert code == 2 and one_line_error(err) and "its runs were evolved under MuJoCo" in err
    assert _tree(study) == before


def test_a_mujoco_problem_is_cached_under_its_mujoco_and_a_pybullet_one_is_not(monkeypatch):
    import evolve.provenance

    mj = make_problem(2, SimConfig(engine="mujoco", max_steps=50)).describe()
    pb = make_problem(2, SimConfig(max_steps=50)).describe()
    assert uses_mujoco(mj) and not uses_mujoco(pb)
    keys = problem_key(mj), problem_key(pb)
    monkeypatch.setattr(evolve.provenance, "versions", lambda: {**versions(), "mujoco": "0.0.1"})
    assert problem_key(mj) != keys[0] and problem_key(pb) == keys[1]
    assert "mujoco" not in fitness_identity(versions(), pb)


def test_a_run_from_before_the_version_was_recorded_is_taken_as_any():
    mj = make_problem(2, SimConfig(engine="mujoco", max_steps=50)).describe()
    assert mujoco_version_of({"numpy": "2"}, mj) is None and mujoco_version_of({"mujoco": "3.2.0"}, mj) == "3.2.0"
    assert mujoco_version_of({"mujoco": "3.2.0"}, {"factory": "rugged", "args": {}}) is None
