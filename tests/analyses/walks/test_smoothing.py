"""The smoothing study: the same neighbours under each K, the spread, and the K it suggests."""

import numpy as np
import pytest

from analyses.walks.smoothing import SmoothingLevel, smoothed, smoothing_study, suggest
from analyses.walks.steps import GaussianStep
from landscape.biped.config import SimConfig
from landscape.biped.problem import make_problem
from landscape.errors import InputError
from landscape.synthetic import rugged_problem


@pytest.fixture(scope="module")
def biped():
    return make_problem(2, SimConfig(max_steps=120))


def test_k_1_is_the_problem_itself_and_every_k_scores_the_same_neighbours(biped):
    rng = np.random.default_rng(3)
    genomes = [(f"g{i}", biped, biped.layout.random(rng)) for i in range(3)]
    study = smoothing_study(genomes, [3, 1], sigma=1e-2, neighbours=4, seed=5)
    assert [lv.k for lv in study.levels] == [1, 3]
    # the K = 1 spread, computed by hand from the problem's own evaluations of the same neighbours
    spreads = []
    for index, (_, _, g) in enumerate(genomes):
        step_rng = np.random.default_rng((5, index))
        near = [GaussianStep(1e-2)(step_rng, g) for _ in range(4)]
        f0 = biped.evaluate(g).fitness
        spreads.append(np.median([abs(biped.evaluate(n).fitness - f0) for n in near]))
    assert study.levels[0].median_spread == pytest.approx(float(np.median(spreads)), abs=0)
    assert study.levels[0].simulations == 15 and study.levels[1].simulations == 45
    three = smoothed(biped, 3)
    assert [row[2] for row in study.per_genome if row[1] == 3] == [three.evaluate(g).fitness for _, _, g in genomes]
    assert study.to_dict()["levels"][1]["k"] == 3 and study.plateaued == (study.suggested == 1)


def test_the_suggested_k_is_where_the_relative_spread_stops_shrinking():
    def levels(relative):
        return [SmoothingLevel(k, 1.0, None, None, r, 1.0, 1) for k, r in zip((1, 3, 5, 9), relative, strict=False)]

    assert suggest(levels([0.14, 0.03, 0.0136, 0.0139])) == 5
    assert suggest(levels([0.14, 0.03, 0.02, 0.005])) == 9  # still shrinking: the largest
    assert suggest(levels([0.14, 0.03, 0.02, 0.005]), plateau=5) == 5
    assert suggest(list(reversed(levels([0.1, 0.1])))) == 1 and suggest(levels([0.1])) is None


def test_bad_input_is_refused(biped):
    g = [("g", biped, biped.layout.random(np.random.default_rng(0)))]
    with pytest.raises(InputError, match="has no starts"):
        smoothing_study([("g", rugged_problem(), np.zeros(2))], [1, 3])
    with pytest.raises(InputError, match="at least 1"):
        smoothing_study(g, [0, 3])
    with pytest.raises(InputError, match="at least one genome"):
        smoothing_study([], [1])


def test_genomes_of_two_run_sets_are_each_scored_on_their_own_biped(biped):
    one = make_problem(1, SimConfig(max_steps=120))
    rng = np.random.default_rng(1)
    g1, g2 = one.layout.random(rng), biped.layout.random(rng)
    study = smoothing_study([("a", one, g1), ("b", biped, g2)], [1], neighbours=2)
    assert [row[2] for row in study.per_genome] == [one.evaluate(g1).fitness, biped.evaluate(g2).fitness]
