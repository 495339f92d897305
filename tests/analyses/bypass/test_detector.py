"""The bypass detector on landscapes whose answer is known, in 2 and in 63 dimensions, 5 seeds each."""

import numpy as np
import pytest

from analyses.bypass.detector import barrier, detect
from analyses.bypass.path import PathSettings, best_path
from evolve import Evaluator
from landscape import bypass_problem, rugged_problem
from landscape.errors import InputError
from landscape.synthetic import Bumps, Bypass

SIZES = {"2": (1, 1), "63": (60, 3)}
SEEDS = range(5)


def _peaks(shape, size):
    n_control, n_morphology = SIZES[size]
    p = bypass_problem(n_control=n_control, n_morphology=n_morphology, bypass=shape)
    ci = p.config.parameters["control_locus"]
    a, b = np.zeros(len(p.layout)), np.zeros(len(p.layout))
    a[ci], b[ci] = -0.5, 0.5
    return p, a, b


def _detect(p, a, b, seed):
    with Evaluator(p) as ev:
        return detect(ev, a, b, replicates=3, settings=PathSettings(budget=2000), seed=10 * seed)


@pytest.mark.parametrize("size", SIZES)
@pytest.mark.parametrize("seed", SEEDS)
def test_the_fig6_landscape_is_a_bypass(size, seed):
    d = _detect(*_peaks(Bypass(), size), seed)
    assert d.verdict == "bypass", d
    assert d.frozen_median > 0.9 and d.free_median < 0.3 and d.straight.below_lower > 0.99
    # the straight line is a path of both spaces: no reported path is lower than it
    assert max(d.frozen + d.free) <= d.straight.below_lower


@pytest.mark.parametrize("size", SIZES)
@pytest.mark.parametrize("seed", SEEDS)
def test_two_peaks_without_a_ridge_are_no_bypass(size, seed):
    d = _detect(*_peaks(Bypass(ridge=False), size), seed)
    assert d.verdict == "no bypass (barrier in both)", d
    assert d.free_median > 0.5


@pytest.mark.parametrize("size", SIZES)
@pytest.mark.parametrize("seed", SEEDS)
def test_peaks_joined_for_the_controller_alone_are_no_bypass(size, seed):
    d = _detect(*_peaks(Bypass(peak_width=0.7), size), seed)  # wide peaks fill the gulf: A to B stays high
    assert d.verdict == "no bypass (control path high)", d
    assert d.straight.below_lower < d.tolerance


@pytest.mark.parametrize("size", SIZES)
@pytest.mark.parametrize("seed", SEEDS)
def test_a_separable_rugged_landscape_is_no_bypass(size, seed):
    n_control, n_morphology = SIZES[size]
    p = rugged_problem(n_control=n_control, n_morphology=n_morphology, k=3)
    bumps = Bumps(k=3).optima()
    ci = int(p.layout.control_loci[0])
    a = np.full(len(p.layout), bumps[0])  # a local optimum: every locus on its first bump
    b = a.copy()
    b[ci] = bumps[2]  # another: one control locus on its last bump, two valleys away
    d = _detect(p, a, b, seed)
    assert d.verdict == "no bypass (barrier in both)", d


def test_a_path_is_the_same_for_its_seed_and_its_profile_holds_its_ends():
    p, a, b = _peaks(Bypass(), "2")
    with Evaluator(p) as ev:
        one = best_path(ev, a, b, space="free", seed=3, settings=PathSettings(budget=300))
        two = best_path(ev, a, b, space="free", seed=3, settings=PathSettings(budget=300))
        frozen = best_path(ev, a, b, space="frozen", seed=3, settings=PathSettings(budget=300))
    assert np.array_equal(one.points, two.points) and one.evaluations <= 300
    assert np.array_equal(one.points[0], a) and np.array_equal(one.points[-1], b)
    mi = p.config.parameters["morphology_locus"]
    assert np.all(frozen.pivots[:, mi] == 0)  # the body is never moved when frozen
    assert one.arc_length()[-1] >= np.linalg.norm(b - a) - 1e-12


def test_barriers_and_bad_input():
    assert barrier(np.array([1.0, 0.2, 2.0])).below_lower == pytest.approx(0.8)
    assert barrier(np.array([1.0, 0.2, 2.0])).below_mean == pytest.approx(1.3)
    assert barrier(np.array([1.0, 1.5, 2.0])).below_lower == 0.0
    p, a, b = _peaks(Bypass(), "2")
    with Evaluator(p) as ev:
        with pytest.raises(InputError, match="same genome"):
            best_path(ev, a, a, space="free")
        with pytest.raises(InputError, match="straight path alone needs"):
            best_path(ev, a, b, space="free", settings=PathSettings(budget=5))
        with pytest.raises(InputError, match="free or frozen"):
            best_path(ev, a, b, space="both")
    with pytest.raises(InputError, match="budget of 0"):
        PathSettings(budget=0)
    flat = rugged_problem(n_control=2, n_morphology=0)
    with Evaluator(flat) as ev, pytest.raises(InputError, match="no morphological locus"):
        detect(ev, np.zeros(2), np.ones(2) * 0.5)


def test_many_pairs_give_a_share_and_a_paired_test():
    from analyses.bypass.pairs import pairs_test

    bypasses = [_detect(*_peaks(Bypass(), "2"), seed) for seed in range(6)]
    others = [_detect(*_peaks(Bypass(ridge=False), "2"), seed) for seed in range(2)]
    t = pairs_test(bypasses + others)
    assert (t.pairs, t.bypasses, t.share) == (8, 6, 0.75) and t.median_difference > 0.5
    # six pairs whose frozen barrier exceeds the free one: the exact one-sided p is 1/64
    assert pairs_test(bypasses).wilcoxon_p == pytest.approx(1 / 64)
    assert pairs_test(others).share == 0.0


def test_a_frozen_path_carries_its_bodies_on_the_line_between_a_and_bs():
    p = bypass_problem(n_control=2, n_morphology=3)
    morph = p.layout.morphology_loci
    rng = np.random.default_rng(0)
    a, b = rng.uniform(-0.8, 0.8, (2, len(p.layout)))
    with Evaluator(p) as ev:
        path = best_path(ev, a, b, space="frozen", seed=1, settings=PathSettings(budget=600, insert_every=5))
    assert len(path.pivots) > 5  # some pivots were inserted
    t = (path.pivots[:, morph] - a[morph]) / (b[morph] - a[morph])  # each body's fraction of the way, per locus
    assert np.allclose(t, t[:, :1], atol=1e-12)  # the same fraction on every body locus: on the line
    assert np.all(np.diff(t[:, 0]) > 0) and t[0, 0] == 0 and t[-1, 0] == pytest.approx(1)


# --- issue 20: the body search and the best-replicate verdict, in the biped's dimensions ---------------------------

def _family(kind, seed):
    from landscape.synthetic import bypass_family_peaks, bypass_family_problem

    p = bypass_family_problem(n_control=60, n_morphology=3, kind=kind, seed=seed)
    return p, *bypass_family_peaks(p)


@pytest.mark.parametrize(("kind", "verdict"), [("ridge", "bypass"), ("none", "no bypass (barrier in both)")])
def test_the_body_search_sees_a_bypass_in_63_dimensions_and_no_false_one(kind, verdict):
    p, a, b = _family(kind, seed=3)
    with Evaluator(p) as ev:
        d = detect(ev, a, b, replicates=2, settings=PathSettings(budget=1000), seed=3)
    assert d.verdict == verdict == p.config.parameters["right_verdict"], d
    assert d.search == "body" and d.decision.rule == "best" and d.frozen_median > 0.9
    low, high = d.decision.interval
    assert low <= d.decision.relative <= high
    assert (d.decision.relative > 0.5) == (kind == "ridge")  # the difference, relative to f(A)
    assert d.evaluations <= 2 * 2 * 1000 + 1000  # both spaces, both replicates, the profiles


def test_the_random_search_and_median_rule_of_issue_13_remain():
    p, a, b = _family("ridge", seed=3)
    with Evaluator(p) as ev:
        d = detect(ev, a, b, replicates=3, settings=PathSettings(budget=300), seed=0, search="random")
    assert d.search == "random" and d.decision.rule == "median" and d.verdict == "no bypass (barrier in both)"
    assert d.decision.frozen == d.frozen_median and d.spread == d.decision.spread


def test_paths_are_measured_on_the_measuring_problem():
    """Searched on the bypass, measured on its twin without a ridge: the verdict is the twin's."""
    p, a, b = _family("ridge", seed=3)
    twin, _, _ = _family("none", seed=3)
    with Evaluator(p) as ev, Evaluator(twin) as mv:
        d = detect(ev, a, b, replicates=2, settings=PathSettings(budget=1000), seed=3, measure=mv)
    assert d.verdict == "no bypass (barrier in both)" and min(d.free) > 0.9


def test_bad_pairs_tolerances_and_alphas_are_one_line():
    p, a, b = _peaks(Bypass(), "2")
    other, _, _ = _family("none", seed=0)
    with Evaluator(p) as ev:
        for kwargs, fragment in (({"b": np.zeros(63)}, "a pair must be two genomes of one problem"),
                                 ({"tolerance": -1.0}, "a tolerance of -1.0"),
                                 ({"alpha": 1.0}, "an alpha of 1.0"),
                                 ({"search": "annealing"}, "bypass search 'annealing'"),
                                 ({"measure": Evaluator(other)}, "has another genome")):
            with pytest.raises(InputError, match=fragment) as err:
                detect(ev, **({"a": a, "b": b} | kwargs))
            assert "\n" not in str(err.value)
