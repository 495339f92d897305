import itertools
import math

import numpy as np
import pytest
from scipy.signal import argrelmax

from landscape.synthetic import Bumps, Bypass, bypass_problem, rugged_optima, rugged_problem


def test_bypass_has_two_separated_peaks_when_the_body_is_fixed():
    b = Bypass()
    c = np.linspace(-1, 1, 4001)
    v = b.value(c, 0.0)
    peaks = c[argrelmax(v)[0]]
    assert peaks == pytest.approx([-0.5, 0.5], abs=1e-3)
    assert v[argrelmax(v)[0]] == pytest.approx([1.0, 2.0])
    between = v[(c > -0.15) & (c < 0.15)]
    assert between.max() < 0.05 and b.value(0.0, 0.0) < 1e-3  # the gulf


def test_bypass_ridge_rises_monotonically_from_a_to_b():
    b = Bypass()
    path = b.ridge_path(401)
    v = b.value(path[:, 0], path[:, 1])
    assert np.all(np.diff(v) > 0)
    assert v[0] == pytest.approx(1.0) and v[-1] == pytest.approx(2.0)
    assert path[1:-1, 1].min() > 0  # it goes through the extra (morphological) dimension


def test_peak_a_is_a_local_optimum_only_while_the_body_is_fixed():
    b = Bypass()
    eps = np.linspace(-0.02, 0.02, 41)
    # along the control axis A is a maximum ...
    assert b.value(-0.5 + eps, 0.0).max() == pytest.approx(b.value(-0.5, 0.0))
    # ... but moving the body trait lifts it onto the ridge
    assert b.value(-0.5, 0.01) > b.value(-0.5, 0.0)


def test_bypass_problem_wires_the_loci():
    p = bypass_problem(n_control=3, n_morphology=2)
    ci, mi = p.config.parameters["control_locus"], p.config.parameters["morphology_locus"]
    assert ci in p.layout.control_loci and mi in p.layout.morphology_loci
    g = np.zeros(5)
    g[ci] = 0.5
    assert p.evaluate(g).fitness == pytest.approx(2.0)
    g[next(i for i in range(5) if i not in (ci, mi))] = 1.0
    assert p.evaluate(g).fitness == pytest.approx(2.0 - 0.05)


@pytest.mark.parametrize("k", [1, 2, 3, 5])
def test_bumps_have_exactly_k_maxima(k):
    x = np.linspace(-1, 1, 20001)
    v = Bumps(k=k).value(x)
    found = x[argrelmax(v)[0]]
    assert len(found) == k
    assert found == pytest.approx(Bumps(k=k).optima(), abs=2e-4)
    assert v[0] == pytest.approx(0.0) and v[-1] == pytest.approx(0.0, abs=1e-12)


def test_rugged_problem_has_k_to_the_n_optima_and_they_are_local_maxima():
    p = rugged_problem(n_control=2, n_morphology=1, k=3)
    optima = rugged_optima(p)
    assert optima.shape == (27, 3)
    assert p.config.parameters["n_optima"] == 27
    rng = np.random.default_rng(0)
    for x in optima:
        f = p.evaluate(x).fitness
        for _ in range(10):
            y = np.clip(x + rng.normal(scale=1e-3, size=3), -1, 1)
            assert p.evaluate(y).fitness <= f + 1e-12
    best = max(optima, key=lambda x: p.evaluate(x).fitness)
    assert np.all(best == optima[:, 0].max())  # the last bump on every locus


def test_rugged_optima_counted_on_a_grid():
    """A brute-force count on a grid: a point beating its 8 neighbours is an optimum."""
    p = rugged_problem(n_control=2, n_morphology=0, k=3)
    x = np.linspace(-1, 1, 301)
    f = np.array([[p.evaluate([a, b]).fitness for b in x] for a in x])
    count = 0
    for i, j in itertools.product(range(1, 300), repeat=2):
        if f[i, j] > f[i - 1:i + 2, j - 1:j + 2].ravel()[[0, 1, 2, 3, 5, 6, 7, 8]].max():
            count += 1
    assert count == 9


# --- the bypass family (issue 20): 60+ loci, peaks apart on every control locus ------------------------------------

FAMILY = {"n_control": 60, "n_morphology": 3}


def _member(kind, seed=0, **kw):
    from landscape.synthetic import bypass_family_peaks, bypass_family_problem

    p = bypass_family_problem(kind=kind, seed=seed, **(FAMILY | kw))
    return p, *bypass_family_peaks(p)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_family_peaks_differ_on_every_control_locus_and_share_a_body(seed):
    members = [_member(kind, seed) for kind in ("ridge", "control", "none")]
    p, a, b = members[0]
    ctrl, morph = p.layout.control_loci, p.layout.morphology_loci
    assert len(p.layout) == 63 and np.all(np.abs(a[ctrl] - b[ctrl]) >= 0.1)
    assert np.array_equal(a[morph], b[morph])
    for _, a2, b2 in members[1:]:  # the three kinds share their peaks, and the background
        assert np.array_equal(a, a2) and np.array_equal(b, b2)
    f = {q.config.parameters["kind"]: q for q, _, _ in members}
    g = np.clip(a + np.random.default_rng(seed).normal(0, 0.3, a.size), -1, 1)
    assert f["none"].function.background(g) == f["ridge"].function.background(g)


@pytest.mark.parametrize("kind", ["ridge", "control", "none"])
def test_family_straight_segment_falls_into_a_gulf(kind):
    p, a, b = _member(kind)
    fa, fb = p.evaluate(a).fitness, p.evaluate(b).fitness
    assert 0.95 < fa < fb
    line = np.array([p.evaluate(a + t * (b - a)).fitness for t in np.linspace(0, 1, 101)])
    assert line[30:71].max() < 0.05 * fa  # narrow peaks: the middle of the way is a gulf
    assert fa - line.min() > 0.95 * fa  # the straight segment's barrier is nearly all of A's fitness


@pytest.mark.parametrize("kind", ["ridge", "control"])
def test_family_crest_rises_from_a_to_b_through_its_detour_locus(kind):
    p, a, b = _member(kind, seed=1)
    land = p.function
    crest = land.crest_genomes
    v = np.array([p.evaluate(np.clip(g, -1, 1)).fitness for g in crest[::4]])
    assert v.min() >= p.evaluate(a).fitness - 0.02 and v[-1] == pytest.approx(p.evaluate(b).fitness)
    assert np.all(np.diff(v) > -0.02)  # rising, to the background's ripple
    i = land.detour_locus
    assert (i in p.layout.morphology_loci) == (kind == "ridge")
    middle = crest[len(crest) // 2]
    assert abs(middle[i] - a[i]) >= 1.0  # the crest crosses the middle with the locus moved half its range


def test_family_ridge_opens_only_when_the_body_moves_half_its_range():
    p, a, _ = _member("ridge", seed=2)
    land = p.function
    i = land.detour_locus
    middle = land.crest_genomes[len(land.crest_genomes) // 2]
    moves = np.linspace(-1, 1, 201)
    best_closed = max(p.evaluate(np.where(np.arange(a.size) == i, np.clip(a[i] + m, -1, 1), middle)).fitness
                      for m in moves if abs(m) <= 1.0)
    assert best_closed < 0.25 * p.evaluate(a).fitness  # with the locus moved at most half its range: no way across
    assert p.evaluate(middle).fitness > p.evaluate(a).fitness  # on the crest, above A


def test_family_without_a_ridge_is_low_on_the_crest():
    p, _, _ = _member("none", seed=1)
    q, _, _ = _member("ridge", seed=1)
    crest = q.function.crest_genomes[96:-96]
    assert max(p.evaluate(g).fitness for g in crest[::16]) < 0.05


def test_family_rebuilds_and_passes_the_conformance_suite():
    from landscape import check_problem, rebuild

    p, a, _ = _member("ridge", seed=4, n_control=8, n_morphology=2)
    check_problem(p)
    q = rebuild(p.describe())
    g = np.clip(a + 0.1, -1, 1)
    assert q.evaluate(g).fitness == p.evaluate(g).fitness and q.name == p.name
    r = rebuild({"factory": "bypass_family", "args": {"n_control": 8, "n_morphology": 2, "kind": "ridge", "seed": 4}})
    assert r.evaluate(g).fitness == p.evaluate(g).fitness


@pytest.mark.parametrize(("kwargs", "fragment"), [
    ({"kind": "tunnel"}, "kind 'tunnel'"),
    ({"n_control": 1}, "at least 2 control loci"),
    ({"n_morphology": 0}, "1 morphological locus"),
    ({"seed": -1}, "seed -1"),
    ({"shape": {"detour": 3.0}}, "detour 3.0"),
    ({"shape": {"height_a": 2.0, "height_b": 1.0}}, "height_a <= height_b"),
])
def test_family_bad_input_is_one_clear_line(kwargs, fragment):
    from landscape.errors import InputError
    from landscape.synthetic import BypassShape, bypass_family_problem

    shape = kwargs.pop("shape", None)
    with pytest.raises(InputError, match=fragment) as err:
        bypass_family_problem(**kwargs, shape=None if shape is None else BypassShape(**shape))
    assert "\n" not in str(err.value)


def test_family_peaks_of_another_problem_are_refused():
    from landscape.errors import InputError
    from landscape.synthetic import bypass_family_peaks

    with pytest.raises(InputError, match="not of the bypass family"):
        bypass_family_peaks(bypass_problem())


# --- issue 29: the split twin, detours along random directions, white noise ------------------------------------------


def test_split_twin_lifts_the_middle_through_two_bodies_that_do_not_join():
    p, a, _ = _member("split", seed=1)
    land = p.function
    one, two = land.pieces
    assert one.hi == pytest.approx(math.pi / 2) and two.lo == pytest.approx(math.pi / 2)
    crest = land.crest_genomes
    half = len(one.theta)
    end_one, start_two = np.clip(crest[half - 1], -1, 1), np.clip(crest[half], -1, 1)
    fa = p.evaluate(a).fitness
    # each half ridge rises from its peak to the middle, and the middle is lifted above A
    v = np.array([p.evaluate(np.clip(g, -1, 1)).fitness for g in crest[::8]])
    assert v.min() >= fa - 0.02
    # the two halves meet the middle with bodies far apart (many ridge widths), and the join between them dips
    morph = p.layout.morphology_loci
    assert np.linalg.norm(end_one[morph] - start_two[morph]) > 1.0
    join = [p.evaluate(end_one + t * (start_two - end_one)).fitness for t in np.linspace(0, 1, 41)]
    assert min(join) < 0.05 * fa
    assert p.config.parameters["right_verdict"] == "no bypass (barrier in both)"


def test_a_detour_along_a_random_direction_of_eight_body_loci():
    from landscape.synthetic import BypassShape, bypass_family_peaks, bypass_family_problem

    p = bypass_family_problem(60, 8, kind="ridge", seed=3, shape=BypassShape(detour_loci=8))
    a, _ = bypass_family_peaks(p)
    land = p.function
    morph = p.layout.morphology_loci
    middle = land.crest_genomes[len(land.crest_genomes) // 2]
    move = middle[morph] - a[morph]
    assert np.all(np.abs(move) > 1e-3) and np.linalg.norm(move) == pytest.approx(1.2)  # every body locus moves
    assert np.max(np.abs(move)) < 1.0 and np.all(np.abs(middle[morph]) <= 0.95)  # none by half its range; in range
    assert p.evaluate(middle).fitness > p.evaluate(a).fitness
    # along any one body locus, moved over its whole range, the middle stays in the gulf
    base = middle.copy()
    base[morph] = a[morph]
    for i in morph:
        best = max(p.evaluate(np.where(np.arange(a.size) == i, x, base)).fitness for x in np.linspace(-1, 1, 41))
        assert best < 0.05


def test_white_noise_is_deterministic_chaotic_and_of_its_scale():
    from landscape import rebuild
    from landscape.synthetic import BypassShape, bypass_family_peaks, bypass_family_problem

    p = bypass_family_problem(16, 2, kind="none", seed=0, shape=BypassShape(white=0.2))
    quiet = bypass_family_problem(16, 2, kind="none", seed=0)
    a, b = bypass_family_peaks(p)
    g = np.clip(0.5 * (a + b), -1, 1)
    assert p.evaluate(g).fitness == rebuild(p.describe()).evaluate(g).fitness  # the same bits, rebuilt
    steps = [g + 1e-12 * np.eye(g.size)[i] for i in range(g.size)]
    noise = np.array([p.evaluate(h).fitness - quiet.evaluate(h).fitness for h in steps])
    assert len(set(noise.tolist())) == len(steps)  # every tiny step draws a new value
    rng = np.random.default_rng(0)
    many = np.array([p.function.white(np.clip(g + rng.normal(0, 0.1, g.size), -1, 1)) for _ in range(400)])
    assert abs(many.mean()) < 0.15 and 0.85 < many.std() < 1.15  # a standard normal deviate, times white


@pytest.mark.parametrize(("shape", "fragment"), [({"detour_loci": 0}, "detour_loci 0"),
                                                 ({"detour_loci": 1.5}, "whole number"),
                                                 ({"white": -0.1}, "white -0.1")])
def test_issue29_shape_bad_input_is_one_line(shape, fragment):
    from landscape.errors import InputError
    from landscape.synthetic import BypassShape, bypass_family_problem

    with pytest.raises(InputError, match=fragment) as err:
        BypassShape(**shape)
    assert "\n" not in str(err.value)
    with pytest.raises(InputError, match="split twin needs at least 2"):
        bypass_family_problem(8, 1, kind="split")


def _peaks(land, g):
    s, two = land.shape, 2 * land.shape.peak_width ** 2
    da, db = g - land.a, g - land.b
    return max(s.height_a * math.exp(-float(np.sum(da * da)) / two),
               s.height_b * math.exp(-float(np.sum(db * db)) / two))


def _most_lift_from_the_line(bend, seed=0):
    """The most the ridge lifts a genome above the peaks with the controller on the straight segment, body free."""
    from landscape.synthetic import BypassShape, bypass_family_problem

    p = bypass_family_problem(60, 3, kind="ridge", seed=seed, shape=BypassShape(bend=bend, noise=0.0))
    land, morph = p.function, p.layout.morphology_loci
    crest = land.crest_genomes
    best = 0.0
    for s in np.linspace(0, 1, 41):
        for body in crest[::4, morph]:
            g = land.a + s * (land.b - land.a)
            g[morph] = body
            best = max(best, land.ridge(g) - _peaks(land, g))
    return best


def test_a_crest_bent_six_widths_shows_nowhere_from_the_straight_line():
    # docs/bypass.md, what no search can see: bent 1 and 3 widths the ridge still shows from the straight
    # segment's controller; at 6 widths it lies under the peaks or below 2e-8 everywhere
    assert 0.9 < _most_lift_from_the_line(0.1) < 1.0
    assert 0.03 < _most_lift_from_the_line(0.3) < 0.075
    assert _most_lift_from_the_line(0.6) < 2e-8


def test_a_tube_of_eight_body_loci_shows_only_near_its_direction():
    from landscape.synthetic import BypassShape, bypass_family_problem

    p = bypass_family_problem(60, 8, kind="ridge", seed=0, shape=BypassShape(detour_loci=8, noise=0.0))
    land, morph = p.function, p.layout.morphology_loci
    crest = land.crest_genomes
    rng = np.random.default_rng(0)
    middle = crest[len(crest) // 2]
    for _ in range(5):  # at the dip, the ridge lifts fitness by the tolerance (0.075) only within 0.24 of its body
        d = rng.normal(size=morph.size)
        d /= np.linalg.norm(d)
        near, far = middle.copy(), middle.copy()
        near[morph] += 0.22 * d
        far[morph] += 0.26 * d
        assert land.ridge(near) > 0.075 > land.ridge(far)
    # near the end, at 0.3 rad (t = 0.022 of the way) the tube shows above the peak only along its own direction
    theta = 0.3
    k = round(theta / math.pi * (len(crest) - 1))
    out = crest[len(crest) // 2][morph] - land.a[morph]
    u = out / np.linalg.norm(out)

    def lift(beta):
        v = rng.normal(size=morph.size)
        v -= float(np.sum(v * u)) * u
        v /= np.linalg.norm(v)
        best = 0.0
        for r in np.linspace(0, 1.6, 161):
            g = crest[k].copy()
            g[morph] = land.a[morph] + r * (math.cos(beta) * u + math.sin(beta) * v)
            best = max(best, land.ridge(g) - _peaks(land, g))
        return best

    assert lift(0.1) > 0.01 and lift(0.35) < 0.005
