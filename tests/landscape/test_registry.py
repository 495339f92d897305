"""Every problem rebuilds from its description to the same bits; what cannot be rebuilt says so."""

import json

import numpy as np
import pytest

from landscape import (
    FunctionProblem,
    GenomeLayout,
    InputError,
    Locus,
    SimConfig,
    check_problem,
    make_problem,
    rebuild,
    register_function,
    registered_problems,
    run_set_of,
)
from landscape.check import ProblemCheckError
from landscape.synthetic import bypass_problem, multilinear_problem, rugged_problem


@register_function
def tilted_bowl(g):
    """A module-level function: a FunctionProblem over it can be rebuilt anywhere."""
    return float(-g @ g + 0.25 * g[0])


LAYOUT = GenomeLayout((Locus("c0", "control", -1.0, 1.0), Locus("m0", "morphology", 0.2, 0.8)))


@pytest.mark.parametrize("problem", [
    make_problem(3, SimConfig(max_steps=60)),
    bypass_problem(30, 3, penalty=0.1),
    rugged_problem(2, 1, k=4, slope=0.25),
    multilinear_problem(4, 2, seed=3),
    FunctionProblem(tilted_bowl, LAYOUT, name="bowl"),
], ids=lambda p: p.name)
def test_rebuild_of_the_description_evaluates_to_the_same_bits(problem):
    text = json.dumps(problem.describe())
    twin = rebuild(json.loads(text))
    assert twin is not problem and twin.name == problem.name and twin.describe() == problem.describe()
    rng = np.random.default_rng(5)
    for g in [rng.uniform(-1, 1, len(problem.layout)) for _ in range(3)]:
        assert twin.evaluate(g).fitness.hex() == problem.evaluate(g).fitness.hex()
    assert "rebuilt from its description" in check_problem(problem, samples=1)


def test_the_builtin_factories_and_the_biped_metadata():
    assert {"biped", "bypass", "rugged", "multilinear", "subspace", "function"} <= set(registered_problems())
    assert run_set_of(make_problem(4).describe()) == 4 and run_set_of(bypass_problem().describe()) is None
    legacy = {"name": "biped-set2", "run_set": 2, "genome_length": 63, "config": SimConfig(max_steps=50).to_dict()}
    assert rebuild(legacy).describe() == make_problem(2, SimConfig(max_steps=50)).describe()
    assert run_set_of(legacy) == 2


def test_a_lambda_cannot_be_rebuilt_and_check_problem_says_how_to_fix_it():
    anon = FunctionProblem(lambda g: float(g[0]), LAYOUT, name="anon")
    assert anon.describe()["factory"] is None
    with pytest.raises(ProblemCheckError, match="register_function"):
        check_problem(anon)
    with pytest.raises(ValueError, match="only a module-level function"):
        register_function(lambda g: 0.0)


@pytest.mark.parametrize(("description", "message"), [
    ({"factory": "nope", "args": {}}, "not registered; known:"),
    ({"factory": "rugged", "args": {"n_control": 2, "colour": 1}}, "does not take these arguments"),
    ({"factory": "rugged", "args": {"n_control": 2}, "genome_length": 99}, "the description says 99"),
    ({"factory": "function", "args": {"function": "os:system", "layout": [], "name": "x", "config": {}}},
     "is not registered"),
    ({"factory": "function", "args": {"function": "no_such_module_x:f", "layout": [], "name": "x", "config": {}}},
     "does not import"),
])
def test_bad_descriptions_are_refused_in_one_line(description, message):
    with pytest.raises(InputError, match=message):
        rebuild(description)


def test_a_function_of_the_script_being_run_is_refused_with_the_fix():
    def f(g):
        return 0.0

    f.__module__, f.__qualname__ = "__main__", "f"
    with pytest.raises(ValueError, match="define the function in a module"):
        register_function(f)
