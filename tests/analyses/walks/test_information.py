"""Information content: analytic values, and flacco's definitions computed on the same order.

The check against flacco: ``_flacco_ic`` below transcribes flacco's R functions
(``computePsi``, ``computeH``, ``computeM`` and the feature formulas of
``computeInfoContentStatistics``, flacco 1.8) line by line into plain Python loops; on random
sequences, with random step lengths, our curves H and M equal its at every one of the 1001
sensitivities, and so do the features (its -Inf, where a feature's sensitivity is 0, too; its
eps.max is taken as pflacco defines it).
"""

import itertools
import math

import numpy as np
import pytest

from analyses.walks.information import EPSILONS, information_content, nearest_neighbour_order, sample_information
from landscape.errors import InputError


def _flacco_ic(y, d, eps_grid):
    h_curve, m_curve = [], []
    for eps in eps_grid:
        psi = []
        for i in range(len(y) - 1):
            ratio = (y[i + 1] - y[i]) / d[i]
            psi.append(0 if abs(ratio) < eps else int(math.copysign(1, ratio)) if ratio != 0 else 0)
        pairs = list(itertools.pairwise(psi))
        h = 0.0
        for p, q in ((-1, 0), (-1, 1), (0, -1), (0, 1), (1, -1), (1, 0)):
            prob = sum(1 for a, b in pairs if (a, b) == (p, q)) / len(pairs)
            h -= prob * math.log(prob, 6) if prob > 0 else 0.0
        h_curve.append(h)
        kept = [s for s in psi if s != 0]
        changes = sum(1 for a, b in itertools.pairwise(kept) if a != b)
        m_curve.append(changes / (len(psi) - 1))
    m0 = m_curve[list(eps_grid).index(0.0)]
    flat = [e for e, h in zip(eps_grid, h_curve, strict=True) if h < 0.05]
    half = [e for e, m in zip(eps_grid, m_curve, strict=True) if m > 0.5 * m0]
    log = lambda v: -math.inf if v == 0 else math.log10(v)  # noqa: E731
    return {"H": h_curve, "M": m_curve, "ic.h_max": max(h_curve), "ic.eps_s": log(min(flat)) if flat else None,
            "ic.eps_ratio": log(max(half)) if half else None, "ic.m0": m0,
            "ic.eps_max": float(np.median([e for e, h in zip(eps_grid, h_curve, strict=True) if h == max(h_curve)]))}


@pytest.mark.parametrize("seed", range(5))
def test_our_information_content_is_flaccos_on_the_same_order(seed):
    rng = np.random.default_rng(seed)
    n = 60
    y = np.cumsum(rng.normal(size=n)) * 10.0 ** rng.integers(-3, 4)
    y[rng.integers(n, size=8)] = y[0]  # some flat stretches, so that psi has zeros at eps 0 too
    d = rng.uniform(0.01, 2.0, n - 1)
    ours = information_content(y, d)
    theirs = _flacco_ic(list(y), list(d), list(EPSILONS))
    assert np.allclose(ours.h, theirs["H"], rtol=0, atol=1e-12) and np.allclose(ours.m, theirs["M"], atol=1e-12)
    for name, value in ours.features().items():
        expected = theirs[name]
        if expected in (None, -math.inf):
            assert value == expected, name
        else:
            assert value == pytest.approx(expected, abs=1e-12), name


def test_white_noise_has_the_analytic_information_content():
    # for i.i.d. values, consecutive slopes go up-down or down-up with probability 1/3 each
    # (and up-up, down-down with 1/6): H(0) = (2/3) log_6 3 and M(0) = 2/3
    rng = np.random.default_rng(0)
    ic = information_content(rng.normal(size=60_000), np.ones(59_999))
    assert ic.h[0] == pytest.approx(2 / 3 * math.log(3, 6), abs=0.005)
    assert ic.m0 == pytest.approx(2 / 3, abs=0.005)


def test_hand_built_sequences():
    zigzag = information_content(np.array([0.0, 1, 0, 1, 0]), np.ones(4))
    assert zigzag.h[0] == pytest.approx(-(2 / 3 * math.log(2 / 3, 6) + 1 / 3 * math.log(1 / 3, 6)))
    assert zigzag.m0 == 1.0 and zigzag.eps_s == pytest.approx(0.0, abs=0.03)  # flat once eps passes the slope 1
    rising = information_content(np.arange(10.0), np.ones(9))
    assert rising.h_max == 0.0 and rising.m0 == 0.0 and rising.eps_s == -math.inf and rising.eps_ratio is None
    assert rising.to_dict()["eps_s"] == "-inf"
    with pytest.raises(InputError, match="distance of 0"):
        information_content(np.arange(4.0), np.array([1.0, 0.0, 1.0]))
    with pytest.raises(InputError, match="at least 3"):
        information_content(np.arange(2.0), np.ones(1))


def _flacco_tour(x, start, hood):
    n = len(x)
    full = np.linalg.norm(x[:, None] - x[None], axis=2)
    nn = np.argsort(full, axis=1, kind="stable")[:, :min(hood, n)]
    order, left = [start], [i for i in range(n) if i != start]
    for _ in range(n - 1):
        here = order[-1]
        cand = [j for j in nn[here] if j in left]
        nxt = cand[0] if cand else min(left, key=lambda j: full[here, j])
        order.append(int(nxt))
        left.remove(nxt)
    return order


@pytest.mark.parametrize("hood", [1, 3, 20])
def test_the_nearest_neighbour_tour_is_flaccos(hood):
    rng = np.random.default_rng(hood)
    x = rng.uniform(-1, 1, (80, 3))
    order, steps = nearest_neighbour_order(x, start=5, hood=hood)
    assert order.tolist() == _flacco_tour(x, 5, hood)
    assert np.allclose(steps, np.linalg.norm(np.diff(x[order], axis=0), axis=1))
    ic = sample_information(np.vstack([x, x[:3]]), np.r_[x.sum(axis=1), x[:3].sum(axis=1)], start=5, hood=hood)
    assert ic.features() == information_content(x.sum(axis=1)[order], steps).features()  # repeats merged
