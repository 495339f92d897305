import numpy as np
import pytest

from landscape import FunctionProblem, GenomeLayout, Locus, check_problem, make_problem
from landscape.biped.config import SimConfig
from landscape.check import ProblemCheckError
from landscape.evaluation import Evaluation
from landscape.problem import Problem
from landscape.registry import register_problem
from landscape.synthetic import bypass_problem, rugged_problem


@pytest.mark.parametrize("run_set", [1, 2, 3, 4])
def test_check_problem_passes_for_every_run_set(problems, run_set):
    p = problems[run_set]
    assert isinstance(p, Problem)
    assert len(check_problem(p, samples=1)) == 7
    assert p.describe()["genome_length"] == {1: 60, 2: 63, 3: 60, 4: 68}[run_set]


@pytest.mark.parametrize("factory", [bypass_problem, rugged_problem, lambda: rugged_problem(1, 0, k=5)])
def test_check_problem_passes_for_synthetic_problems(factory):
    assert len(check_problem(factory())) == 7


@pytest.mark.parametrize("bad", [0, 5, -1, "2", 2.0, True, None])
def test_unknown_run_set_is_refused(bad):
    with pytest.raises(ValueError, match="expected one of 1, 2, 3, 4"):
        make_problem(bad)


def test_variable_morphology_genes_change_the_body_and_fixed_ones_do_not(problems):
    g = np.zeros(63)
    g[10] = 1.0  # lower-leg radius to 0.8 ul
    assert problems[2].morphology(g).lower_leg_radius == pytest.approx(0.8)
    assert problems[1].morphology(np.ones(60)).lower_leg_radius == 0.5
    g4 = np.zeros(68)
    g4[55] = -1.0  # lower block placement to 0.8 ul
    assert problems[4].morphology(g4).blocks.lower_block_position == pytest.approx(0.8)
    assert problems[3].morphology(np.ones(60)).blocks is not None


def test_morphology_genes_matter_to_fitness(problems):
    rng = np.random.default_rng(4)
    g = problems[2].layout.random(rng)
    other = g.copy()
    other[problems[2].layout.morphology_loci] = -g[problems[2].layout.morphology_loci]
    assert problems[2].evaluate(g).fitness != problems[2].evaluate(other).fitness


def test_max_steps_caps_the_evaluation():
    p = make_problem(1, SimConfig(max_steps=7))
    assert p.evaluate(np.zeros(60)).steps <= 7


def _layout(n=2):
    return GenomeLayout(tuple(Locus(f"x{i}", "control", -1.0, 1.0) for i in range(n)))


def test_check_problem_catches_a_nondeterministic_problem():
    rng = np.random.default_rng(0)
    noisy = FunctionProblem(lambda g: float(rng.normal()), _layout(), name="noisy")
    with pytest.raises(ProblemCheckError, match="not exact"):
        check_problem(noisy)


class Lax:
    """Evaluates anything: the last check must catch it."""

    name = "lax"
    layout = _layout()
    config = SimConfig()

    def evaluate(self, genome, *, trajectory=False):
        return Evaluation(fitness=0.0, steps=0, halt="none")

    def describe(self):
        return {"factory": "test-lax", "args": {}, "name": "lax", "genome_length": 2}


register_problem("test-lax")(Lax)


def test_check_problem_catches_a_problem_that_accepts_bad_genomes():
    with pytest.raises(ProblemCheckError, match="was accepted"):
        check_problem(Lax())


def test_check_problem_catches_bad_fields():
    class NaNFitness:
        name = "nan"
        layout = _layout()
        config = SimConfig()

        def evaluate(self, genome, *, trajectory=False):
            self.layout.validate(genome)
            return Evaluation(fitness=float("nan"), steps=0, halt="none")

        def describe(self):
            return {}

    with pytest.raises(ProblemCheckError, match="finite"):
        check_problem(NaNFitness())


def test_function_problem_refuses_non_numbers():
    p = FunctionProblem(lambda g: "high", _layout(), name="words")
    with pytest.raises(ValueError, match="not a number"):
        p.evaluate([0.0, 0.0])
    q = FunctionProblem(lambda g: float("inf"), _layout(), name="inf")
    with pytest.raises(ValueError, match="finite"):
        q.evaluate([0.0, 0.0])


def test_a_problem_says_what_it_can_do_instead_of_its_factory():
    """The biped smooths over starts and states its physics; a synthetic problem does neither."""
    from landscape import Simulated, Smoothable, rebuild

    biped, synthetic = make_problem(2, SimConfig(max_steps=40)), bypass_problem()
    assert isinstance(biped, Smoothable) and isinstance(biped, Simulated)
    assert not isinstance(synthetic, Smoothable) and not isinstance(synthetic, Simulated)
    smooth = biped.with_starts(3)
    d = biped.describe()
    edited = rebuild({**d, "args": {**d["args"], "config": {**d["args"]["config"], "starts": 3}}})
    assert smooth.describe() == edited.describe() and smooth.config.starts == 3 and biped.config.starts == 1
    g = np.full(63, 0.3)
    assert smooth.evaluate(g).fitness.hex() == edited.evaluate(g).fitness.hex()
    assert biped.physics() == d["args"]["config"]
    with pytest.raises(ValueError, match="starts"):
        biped.with_starts(0)
