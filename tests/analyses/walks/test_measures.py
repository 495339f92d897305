"""Each walk measure against its analytic value on a landscape where that value is known."""

import numpy as np
import pytest

from analyses.walks.measures import autocorrelation, correlation_length, fitness_distance_correlation, neutrality
from analyses.walks.steps import GaussianStep, ReplaceStep
from analyses.walks.walk import random_walk
from evolve import Evaluator
from landscape.errors import InputError
from tests.analyses.walks.functions import cone, linear, problem, steps_of_ten


@pytest.mark.parametrize(("n", "k"), [(10, 1), (20, 2), (8, 4)])
def test_replacement_on_a_linear_function_decorrelates_as_one_minus_k_over_n_per_step(n, k):
    with Evaluator(problem(linear, n)) as ev:
        walk = random_walk(ev, np.zeros(n), 20_000, ReplaceStep(k), seed=n * k)
    r = autocorrelation(walk.fitness, 5)
    expected = (1 - k / n) ** np.arange(1, 6)
    assert np.allclose(r, expected, atol=0.03), (r, expected)
    assert correlation_length(walk.fitness) == pytest.approx(-1 / np.log(1 - k / n), rel=0.1)


def test_neutrality_on_plateaus_is_the_chance_of_staying_on_one():
    # replacing 1 of n loci: neutral unless the first gene is drawn (1/n) and leaves its
    # plateau of width 0.2 out of 2 (9/10): P(neutral) = 1 - (1/n)(9/10)
    n = 5
    with Evaluator(problem(steps_of_ten, n)) as ev:
        walk = random_walk(ev, np.zeros(n), 20_000, ReplaceStep(1), seed=3)
    nt = neutrality(walk.fitness)
    assert nt.share == pytest.approx(1 - 0.9 / n, abs=0.01)
    # the steps are independent, so neutral runs are geometric: mean length 1 / (1 - q), q = 1 - 0.9/n
    assert np.mean(nt.runs) == pytest.approx(n / 0.9, rel=0.05) and nt.longest == max(nt.runs)
    assert neutrality(np.array([1.0, 1.0, 2.0, 2.0, 2.0, 3.0])).runs == (1, 2)
    assert neutrality(np.array([0.0, 0.5, 0.7]), threshold=0.5).share == 1.0


def test_fitness_distance_correlation_is_minus_one_on_a_cone_and_zero_off_it():
    rng = np.random.default_rng(1)
    g = rng.uniform(-1, 1, (200, 6))
    f = np.array([cone(x) for x in g])
    assert fitness_distance_correlation(g, f, np.zeros(6)) == pytest.approx(-1.0)
    assert abs(fitness_distance_correlation(g, rng.normal(size=200), np.zeros(6))) < 0.2
    with pytest.raises(InputError, match="reference genome of 5 genes"):
        fitness_distance_correlation(g, f, np.zeros(5))


def test_a_gaussian_walk_keeps_its_steps_small_and_inside_the_box():
    from scipy import stats

    with Evaluator(problem(linear, 4)) as ev:
        edge = random_walk(ev, np.full(4, 0.99), 500, GaussianStep(0.05), seed=2)
        walk = random_walk(ev, np.zeros(4), 2000, GaussianStep(0.01), seed=2)
    assert edge.genomes.max() <= 1.0 and edge.genomes.min() >= -1.0
    # away from the box's faces a step's length is sigma times a chi with 4 degrees of freedom
    assert np.median(walk.distances()) == pytest.approx(0.01 * np.sqrt(stats.chi2.ppf(0.5, 4)), rel=0.05)
    # a smooth landscape under small steps is strongly correlated
    assert autocorrelation(edge.fitness, 1)[0] > 0.9


def test_bad_lags_and_thresholds_are_refused():
    with pytest.raises(InputError):
        autocorrelation(np.arange(5.0), 0)
    with pytest.raises(InputError):
        neutrality(np.arange(5.0), threshold=-1)
    assert np.isnan(correlation_length(np.ones(10)))
