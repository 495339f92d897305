"""The two-group comparison: Mann-Whitney, its exactness, A12 and the detectable effect."""

from itertools import combinations

import numpy as np
import pytest
from scipy import stats

from analyses.stats.two_groups import compare_groups


def test_five_against_five_cannot_go_below_p_0_004():
    r = compare_groups([5, 6, 7, 8, 9], [1, 2, 3, 4, 4.5], names=("set 2", "set 1"))
    assert r.label == "set 2 > set 1" and r.method == "exact" and r.rejected
    assert r.p == pytest.approx(1 / 252) and r.smallest_p == pytest.approx(1 / 252)
    assert round(r.p, 3) == 0.004 and r.a12.estimate == 1.0 and r.u == 25


def test_a12_is_u_over_m_n_and_the_p_is_scipys():
    rng = np.random.default_rng(2)
    x, y = rng.normal(0.5, 1, 12), rng.normal(0, 1, 9)
    for alternative in ("greater", "less", "two-sided"):
        r = compare_groups(x, y, alternative=alternative)
        assert r.a12.estimate == pytest.approx(r.u / (12 * 9))
        assert r.p == pytest.approx(stats.mannwhitneyu(x, y, alternative=alternative, method="exact").pvalue)
        assert r.n == (12, 9) and r.medians == (np.median(x), np.median(y))
    assert compare_groups(x, y, alternative="less", names=("a", "b")).label == "a < b"
    assert compare_groups(x, y, alternative="two-sided", names=("a", "b")).label == "a vs b"


def test_tied_small_groups_get_every_split_enumerated():
    x, y = np.array([1, 2, 2, 3, 4.0]), np.array([0, 1, 2, 2, 5.0])
    r = compare_groups(x, y)
    assert r.method == "permutation"
    # by hand: U of x over every split of the pooled values into 5 and 5, against the observed U
    pooled = np.concatenate([x, y])
    observed = stats.mannwhitneyu(x, y).statistic
    def u(a, b):
        return np.sum(a[:, None] > b[None, :]) + 0.5 * np.sum(a[:, None] == b[None, :])

    us = np.array([u(pooled[list(s)], np.delete(pooled, list(s))) for s in combinations(range(10), 5)])
    assert u(x, y) == observed
    assert r.p == pytest.approx(np.mean(us >= observed))
    assert r.p == pytest.approx(77 / 252)


def test_large_groups_with_ties_use_the_normal_approximation():
    rng = np.random.default_rng(0)
    x, y = np.round(rng.normal(size=40)), np.round(rng.normal(size=40))
    r = compare_groups(x, y, alternative="two-sided")
    assert r.method == "asymptotic"
    assert r.p == pytest.approx(stats.mannwhitneyu(x, y, alternative="two-sided", method="asymptotic").pvalue)


def test_a_non_rejection_states_the_effect_it_could_have_seen():
    r = compare_groups([3.1, 1.2, 2.5, 4.0, 0.3, 2.2, 1.9, 3.3, 0.8, 2.7], [2.0, 1.1, 3.5, 0.4, 2.9, 1.6, 2.4, 0.9,
                                                                          3.0, 1.3])
    assert not r.rejected and r.power == 0.8
    assert 0.75 < r.detectable < 0.86  # 0.81 at 10/10, alpha 0.05 (power module's test pins it)
    assert r.detectable_at(0.05 / 4) > r.detectable
    assert compare_groups([1, 2], [0, 3]).detectable is None  # 2 against 2 can never reach 0.05
