"""A resume is compared with the store it continues, setting by setting (evolve/resume.py)."""

import pytest

from analyses.cli.main import main
from evolve.resume import ResumeRequest, recipe, resume_conflicts
from landscape import bypass_problem


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    path = tmp_path_factory.mktemp("resume") / "r.db"
    assert main(["evolve", "--problem", "bypass:n_control=4", "--runs", "2", "--population", "8", "--generations",
                 "2", "--seed", "3", "--db", str(path)]) == 0
    return path


def test_what_the_store_was_made_with_conflicts_with_nothing(store):
    same = ResumeRequest(problem=(bypass_problem(n_control=4).describe(), "bypass:n_control=4"), seed=3, runs=2,
                         ga={"--population": ("population", 8)}, generations=5)
    assert resume_conflicts(store, same) == [] and resume_conflicts(store, ResumeRequest()) == []


def test_each_setting_that_differs_is_named_with_what_the_store_has(store):
    other = ResumeRequest(problem=(bypass_problem(n_control=5).describe(), "bypass:n_control=5"), seed=4, runs=3,
                          ga={"--population": ("population", 9)}, generations=1,
                          physics={"--steps": ("max_steps", 100)})
    assert resume_conflicts(store, other) == [
        "--problem bypass:n_control=5 (the store has bypass:n_control=4,n_morphology=1,penalty=0.05)",
        "--seed 4 (the store has 3)",
        "--runs 3 (the store has 2)",
        "--population 9 (the store has 8)",
        "--generations 1 is below the 2 run 0 is set to (--generations only raises)",
        "--steps 100 (the store has no physics)",
    ]
    assert recipe(bypass_problem(n_control=5).describe()).startswith("bypass:")
