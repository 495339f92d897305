"""Vargha-Delaney A12 and its bootstrap interval."""

import numpy as np
from scipy import stats

from analyses.stats.vargha_delaney import a12, a12_effect


def test_a12_worked_by_hand():
    # x = 1, 2, 3 against y = 2, 2, 0: 1 beats only 0 (1); 2 ties both 2s and beats 0 (0.5 + 0.5 + 1);
    # 3 beats all three (3); (1 + 2 + 3) / 9
    assert a12([1, 2, 3], [2, 2, 0]) == 6 / 9
    assert a12([5, 6], [1, 2, 3]) == 1.0 and a12([1, 2, 3], [5, 6]) == 0.0
    assert a12([4, 4], [4, 4, 4]) == 0.5


def test_a12_is_mann_whitney_u_over_m_n_with_and_without_ties():
    rng = np.random.default_rng(4)
    for m, n, decimals in [(5, 7, 8), (10, 10, 0), (30, 20, 1), (3, 40, 0)]:
        x, y = np.round(rng.normal(0.3, 1, m) * 3, decimals), np.round(rng.normal(0, 1, n) * 3, decimals)
        u = stats.mannwhitneyu(x, y).statistic
        assert abs(a12(x, y) - u / (m * n)) < 1e-12
        assert abs(a12(x, y) + a12(y, x) - 1.0) < 1e-12


def test_interval_holds_the_estimate_and_is_reproducible():
    rng = np.random.default_rng(0)
    x, y = rng.normal(0.8, 1, 10), rng.normal(0, 1, 10)
    e = a12_effect(x, y, seed=3)
    assert e.name == "A12" and e.method == "BCa" and e.confidence == 0.95
    assert e.low <= e.estimate <= e.high and 0.0 <= e.low < e.high <= 1.0
    assert a12_effect(x, y, seed=3) == e and a12_effect(x, y, seed=4) != e
    assert a12_effect(x, y, confidence=0.5).high - a12_effect(x, y, confidence=0.5).low < e.high - e.low


def test_interval_covers_the_true_a12_about_as_often_as_it_says():
    # normal shift with true A12 = 0.71 at 10 a group: a 95 % interval should miss it about 5 times in 100
    shift = np.sqrt(2) * stats.norm.ppf(0.71)
    misses = 0
    for seed in range(100):
        rng = np.random.default_rng(seed)
        e = a12_effect(rng.normal(shift, 1, 10), rng.normal(0, 1, 10), seed=seed)
        misses += not e.low <= 0.71 <= e.high
    assert misses <= 12


def test_complete_separation_has_no_interval_and_says_so():
    e = a12_effect([5, 6, 7, 8, 9], [1, 2, 3, 4, 4.5])
    assert (e.estimate, e.low, e.high, e.method) == (1.0, 1.0, 1.0, "degenerate")
