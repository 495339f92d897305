"""Random, adaptive and ridge walks: exact whatever the batch or executor, and right where the answer is known."""

import numpy as np
import pytest

from analyses.walks.steps import GaussianStep, ReplaceStep, UniformStep, step_of
from analyses.walks.walk import adaptive_walk, random_walk, ridge_walk
from evolve import Evaluator, Where
from landscape import bypass_problem, freeze_morphology
from landscape.errors import InputError
from tests.analyses.walks.functions import cone, linear, problem


def test_an_adaptive_walk_climbs_strictly_and_is_the_same_walk_for_any_batch():
    p = problem(cone, 5)
    start = np.full(5, 0.8)
    with Evaluator(p) as ev:
        one = adaptive_walk(ev, start, GaussianStep(0.05), seed=4, patience=30)
        seven = adaptive_walk(ev, start, GaussianStep(0.05), seed=4, patience=30, batch=7)
    assert np.array_equal(one.genomes, seven.genomes) and np.array_equal(one.fitness, seven.fitness)
    assert np.all(np.diff(one.fitness) > 0) and one.ended == "patience" and one.steps > 20
    assert one.fitness[-1] > -0.15  # near the top of the cone at 0 (a step is ~0.11 long)
    assert seven.evaluations >= one.evaluations == 1 + int(one.tries.sum()) + 30
    short = adaptive_walk(Evaluator(p), start, GaussianStep(0.05), seed=4, budget=10)
    assert short.evaluations == 10 and short.ended == "budget"
    # with a budget too: candidates evaluated ahead of need are not charged to it
    with Evaluator(p) as ev:
        runs = [adaptive_walk(ev, start, GaussianStep(0.05), seed=4, budget=60, batch=b) for b in (1, 7)]
    assert np.array_equal(runs[0].genomes, runs[1].genomes) and runs[0].ended == runs[1].ended == "budget"
    assert runs[0].evaluations == 60 < runs[1].evaluations


def test_a_random_walk_is_the_same_on_a_pool():
    p = problem(linear, 6)
    with Evaluator(p) as ev:
        here = random_walk(ev, np.zeros(6), 200, ReplaceStep(2), seed=9)
    with Evaluator(p, where=Where(workers=2)) as ev:
        there = random_walk(ev, np.zeros(6), 200, ReplaceStep(2), seed=9)
    assert np.array_equal(here.genomes, there.genomes) and [f.hex() for f in here.fitness] == [
        f.hex() for f in there.fitness]
    assert len(here.to_rows()) == 201 and here.to_rows()[0][:3] == [0, 0, 0.0]


@pytest.mark.parametrize(("n_control", "seed"), [(2, 0), (2, 1), (2, 2), (60, 0), (60, 1)])
def test_a_ridge_walk_from_peak_a_crosses_the_gulf_only_when_the_body_may_change(n_control, seed):
    p = bypass_problem(n_control=n_control, n_morphology=3)
    ci = p.config.parameters["control_locus"]
    a = np.zeros(len(p.layout))
    a[ci] = -0.5  # peak A, body at 0; the gulf is at c = 0, peak B at c = +0.5
    steps = 3000 if n_control == 2 else 4000
    with Evaluator(p) as ev:
        free = ridge_walk(ev, a, steps, GaussianStep(0.02), seed=seed, share=0.9, patience=500)
    frozen_problem = freeze_morphology(p, a)
    with Evaluator(frozen_problem) as ev:
        frozen = ridge_walk(ev, a[frozen_problem.free], steps, GaussianStep(0.02), seed=seed, share=0.9,
                            patience=500)
    c_frozen = frozen.genomes[:, list(frozen_problem.free).index(ci)]
    assert np.all(free.fitness >= 0.9) and np.all(frozen.fitness >= 0.9)
    # frozen, c is held on A's cap (f >= 0.9 only within 0.055 of A); free, the ridge leads to the gulf and on
    assert np.abs(c_frozen + 0.5).max() < 0.06 and free.genomes[:, ci].max() > -0.1


def test_bad_walks_and_steps_are_refused():
    p = problem(linear, 3)
    with Evaluator(p) as ev:
        with pytest.raises(InputError, match="at least 1"):
            random_walk(ev, np.zeros(3), 0, ReplaceStep(1), seed=0)
        with pytest.raises(ValueError, match="genes"):
            random_walk(ev, np.zeros(4), 5, ReplaceStep(1), seed=0)
        with pytest.raises(InputError, match="at most 3"):
            random_walk(ev, np.zeros(3), 5, ReplaceStep(4), seed=0)
    for text in ("replace:0", "gaussian:-1", "levy:2", "replace:x", "uniform:0", "uniform:1.5"):
        with pytest.raises(InputError):
            step_of(text)
    assert step_of("gaussian:0.1") == GaussianStep(0.1) and step_of("replace:3") == ReplaceStep(3)
    assert step_of("uniform:0.05") == UniformStep(0.05)


def test_a_uniform_step_moves_every_locus_within_its_share_of_the_range():
    g = np.zeros(2000)
    moved = UniformStep(0.05)(np.random.default_rng(0), g) - g
    assert np.all(moved != 0) and np.abs(moved).max() <= 0.1 and np.abs(moved).max() > 0.099
    edge = UniformStep(1.0)(np.random.default_rng(0), np.ones(500))
    assert edge.max() <= 1.0 and edge.min() < 0  # clipped to the range, and the whole range reachable


def test_walks_from_many_starts_are_summarised_with_bootstrap_intervals():
    from analyses.walks.study import WalkSettings, run_walks, spread

    p = bypass_problem(n_control=3, n_morphology=2)
    rng = np.random.default_rng(0)
    starts = [(f"random {r}", p.layout.random(rng)) for r in range(6)]
    done = run_walks(p, starts, WalkSettings("random", ReplaceStep(1), length=60, seed=1))
    summaries = [s for s, _ in done]
    assert [s.space for s in summaries] == ["full"] * 6 + ["control"] * 6
    full = spread([s for s in summaries if s.space == "full"])
    r1 = [s.r1 for s in summaries if s.space == "full"]
    assert full["r1"]["walks"] == 6 and full["r1"]["median"] == pytest.approx(np.median(r1))
    assert full["r1"]["low"] <= full["r1"]["median"] <= full["r1"]["high"]
    assert min(r1) <= full["r1"]["low"] and full["r1"]["high"] <= max(r1)
    assert spread(summaries[:2])["r1"]["low"] is None  # too few walks for an interval
    genomes = done[0][1].genomes  # the plane spread: the two largest variances of the walk's genomes
    top = np.sort(np.linalg.eigvalsh(np.cov(genomes.T, ddof=0)))[-2:]
    assert summaries[0].plane_spread == pytest.approx(np.sqrt(top.sum()))


def test_a_control_space_walk_of_a_study_is_the_walk_of_the_subspace_itself():
    from analyses.walks.study import WalkSettings, run_walks, walk_seed

    p = bypass_problem(n_control=3, n_morphology=2)
    g = p.layout.random(np.random.default_rng(5))
    ((_, through_whole),) = run_walks(p, [("s", g)], WalkSettings("random", GaussianStep(0.05), length=30, seed=2),
                                      spaces=("control",))
    sub = freeze_morphology(p, g)
    with Evaluator(sub) as ev:
        alone = random_walk(ev, g[sub.free], 30, GaussianStep(0.05), seed=walk_seed(2, 0))
    assert [f.hex() for f in through_whole.fitness] == [f.hex() for f in alone.fitness]
    assert np.array_equal(through_whole.genomes[:, sub.free], alone.genomes)
