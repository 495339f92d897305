"""A side's stage names only the sets the engine report reads, and says which of the study's are left out."""

from analyses.engines.study import EngineSide
from analyses.replication.collect import collect
from evolve.study_file import read_study
from tests.small_study import small_study

SET = '[sets.{}]\nproblem = {{factory = "bypass", args = {{n_control = 6}}}}\nseeds = "{}"\n'
STUDY = small_study("".join(SET.format(x, seeds) for x, seeds in (("1", "11-13"), ("2", "21-22"), ("3", "31-32"),
                                                                     ("4", "41-44"))))


def test_the_stage_counts_the_sets_read_and_names_the_rest(tmp_path):
    (tmp_path / "study.toml").write_text(STUDY)
    runs = collect(read_study(tmp_path / "study.toml"))
    assert runs.stage_text == "runs so far per set (1, 2, 3, 4): 0, 0, 0, 0 of 3, 2, 2, 4"
    assert EngineSide("pybullet", runs, ("1", "2"), {}).stage == (
        "runs so far per set (1, 2): 0, 0 of 3, 2 (its sets 3, 4 are not read: the other study has no such run set)")
    assert EngineSide("pybullet", runs, ("1", "2", "4"), {}).stage.endswith("(its set 3 is not read: the other "
                                                                             "study has no such run set)")
    assert EngineSide("mujoco", runs, ("1", "2", "3", "4"), {}).stage == runs.stage_text
