"""The paired comparison: Wilcoxon signed-rank, the matched-pairs rank-biserial and its power."""

from itertools import product

import numpy as np
import pytest
from scipy import stats

from analyses.stats.paired import compare_pairs, rank_biserial


def test_rank_biserial_worked_by_hand():
    # differences 1, 2, 2, -1, 0: the zero is dropped; |d| ranks 1.5, 3.5, 3.5, 1.5; W+ = 8.5, W- = 1.5
    after, before = np.array([2, 4, 5, 0, 7.0]), np.array([1, 2, 3, 1, 7.0])
    assert rank_biserial(after, before) == pytest.approx((8.5 - 1.5) / 10)
    assert rank_biserial([3, 4, 5], [1, 1, 1]) == 1.0 and rank_biserial([1, 1, 1], [3, 4, 5]) == -1.0
    r = compare_pairs(after, before)
    assert (r.pairs, r.nonzero, r.w_plus, r.median_difference) == (5, 4, 8.5, 1.0)


def test_rank_biserial_is_the_signed_rank_statistic_rescaled():
    rng = np.random.default_rng(1)
    for n in (6, 15, 40):
        before = rng.normal(size=n)
        after = before + rng.normal(0.3, 1, n)
        w_plus = stats.wilcoxon(after, before, alternative="greater").statistic
        assert rank_biserial(after, before) == pytest.approx(2 * w_plus / (n * (n + 1) / 2) - 1)
        # (1 + r) / 2 is the share of Walsh averages above 0
        d = after - before
        i, j = np.triu_indices(n)
        assert (1 + rank_biserial(after, before)) / 2 == pytest.approx(np.mean((d[i] + d[j]) / 2 > 0))


def test_exact_p_and_its_floor():
    r = compare_pairs([2, 3, 4, 5, 6.5], [1, 1, 1, 1, 1], names=("child", "parent"))
    assert r.label == "child > parent (paired)" and r.method == "exact"
    assert r.p == pytest.approx(1 / 32) and r.smallest_p == pytest.approx(1 / 32) and r.rejected
    assert r.r_rb.estimate == 1.0 and r.r_rb.method == "degenerate"


def test_ties_and_zeros_get_every_sign_pattern_enumerated():
    d = np.array([1, -2, 3, 3, 4, 0, 5, -1.0])
    r = compare_pairs(d, np.zeros_like(d))
    assert r.method == "permutation" and r.nonzero == 7
    nz = d[d != 0]
    ranks = stats.rankdata(np.abs(nz))
    observed = ranks[nz > 0].sum()
    sums = [ranks[np.array(s) > 0].sum() for s in product([-1, 1], repeat=len(nz))]
    assert r.p == pytest.approx(np.mean(np.array(sums) >= observed))


def test_non_rejection_states_the_detectable_effect():
    rng = np.random.default_rng(3)
    before = rng.normal(size=12)
    r = compare_pairs(before + rng.normal(0, 1, 12), before, alternative="two-sided")
    assert r.detectable is not None and 0.6 < r.detectable < 0.95
    assert r.detectable_at(0.01) > r.detectable
    all_equal = compare_pairs([1, 2, 3.0], [1, 2, 3.0])
    assert all_equal.p == 1.0 and all_equal.nonzero == 0 and all_equal.detectable is None and not all_equal.rejected
