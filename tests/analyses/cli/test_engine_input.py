"""Bad input about the engine, on the commands that take physics: one line, a non-zero exit, nothing written."""

import sys

import pytest

from tests.analyses.helpers import one_line_error, run

CASES = {
    "unknown engine": (["--physics", "engine=ode"], "engine is 'ode'; expected 'pybullet' or 'mujoco'"),
    "a mujoco setting given to pybullet": (["--physics", "mujoco_impratio=10", "--physics", "mujoco_cone=elliptic"],
                                           "mujoco_impratio, mujoco_cone are settings of the mujoco engine"),
    "a contact too stiff for the step": (["--physics", "engine=mujoco", "--physics", "mujoco_contact_timeconst=0.001"],
                                         "under two MuJoCo steps"),
}


@pytest.mark.parametrize("case", sorted(CASES))
@pytest.mark.parametrize("command", ["evolve", "evaluate", "bench"])
def test_bad_engine_settings_are_one_line_and_write_nothing(capsys, tmp_path, case, command):
    flags, said = CASES[case]
    db = tmp_path / "runs.db"
    argv = {"evolve": ["evolve", "--population", "10", "--generations", "1", "--workers", "1", "--db", str(db)],
            "evaluate": ["evaluate", "--run-set", "1", "--random", "1"],
            "bench": ["bench", "--part", "fidelity", "--random", "1", "--report", str(tmp_path / "report")]}[command]
    code, out, err = run(capsys, *argv, *flags)
    assert code == 2 and one_line_error(err) and said in err and out == ""
    assert list(tmp_path.iterdir()) == []


def test_without_mujoco_every_command_says_what_to_install_and_writes_nothing(capsys, tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "mujoco", None)  # as if it were not installed
    for argv in (["evolve", "--population", "10", "--generations", "1", "--workers", "1", "--db",
                  str(tmp_path / "runs.db")], ["evaluate", "--run-set", "1", "--random", "1"],
                 ["bench", "--part", "simulation", "--genomes", "1", "--repeats", "1", "--engines", "pybullet,mujoco"]):
        code, out, err = run(capsys, *argv, "--physics", "engine=mujoco")
        assert code == 2 and one_line_error(err) and "pip install 'landscape[mujoco]'" in err and out == ""
    assert list(tmp_path.iterdir()) == []


def test_the_engines_of_the_simulation_bench_are_checked(capsys):
    with pytest.raises(SystemExit) as exc:
        run(capsys, "bench", "--part", "simulation", "--engines", "pybullet,ode")
    err = capsys.readouterr().err
    assert exc.value.code == 2 and one_line_error(err) and "pick from pybullet, mujoco" in err
    pytest.importorskip("mujoco", reason="the mujoco extra is not installed")
    code, _, err = run(capsys, "bench", "--part", "simulation", "--engines", "mujoco,pybullet",
                       "--physics", "engine=mujoco", "--physics", "mujoco_noslip_iterations=5")
    assert code == 2 and one_line_error(err) and "--engines pybullet: mujoco_noslip_iterations is a setting" in err
