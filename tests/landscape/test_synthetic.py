import itertools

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
