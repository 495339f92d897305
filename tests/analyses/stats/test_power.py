"""Power and the detectable effect of the rank tests, against brute-force simulation and issue 20's numbers."""

import itertools

import numpy as np
import pytest
from scipy import stats

from analyses.stats.power import (
    detectable_a12,
    detectable_rank_biserial,
    mann_whitney_power,
    mann_whitney_smallest_p,
    wilcoxon_power,
    wilcoxon_smallest_p,
)


def brute_mann_whitney(a12, m, n, alpha, alternative, draws=1000, seed=99):
    """Fresh normal-shift samples through scipy's own test: the share that rejects."""
    rng = np.random.default_rng(seed)
    shift = np.sqrt(2) * stats.norm.ppf(a12)
    x, y = rng.normal(shift, 1, (draws, m)), rng.normal(0, 1, (draws, n))
    p = stats.mannwhitneyu(x, y, alternative=alternative, method="exact", axis=1).pvalue
    return np.mean(p <= alpha)


def brute_wilcoxon(r_rb, n, alpha, draws=1000, seed=99):
    rng = np.random.default_rng(seed)
    shift = stats.norm.ppf((1 + r_rb) / 2) / np.sqrt(2)
    p = stats.wilcoxon(rng.normal(shift, 1, (draws, n)), alternative="greater", method="exact", axis=1).pvalue
    return np.mean(p <= alpha)


def test_issue_20s_numbers_one_sided_at_0_71():
    # a one-sided Mann-Whitney at alpha 0.05 has power about 0.47 at 10 runs a set and 0.90 at 30
    assert mann_whitney_power(0.71, 10, 10) == pytest.approx(0.47, abs=0.03)
    assert mann_whitney_power(0.71, 30, 30) == pytest.approx(0.90, abs=0.03)
    assert mann_whitney_smallest_p(5, 5) == pytest.approx(1 / 252)
    assert mann_whitney_smallest_p(5, 5, alternative="two-sided") == pytest.approx(2 / 252)


def test_the_shortcut_agrees_with_brute_force_simulation():
    # 1000 fresh draws: binomial standard error about 0.016
    for a, m, n in [(0.71, 10, 10), (0.8, 5, 8), (0.65, 20, 20)]:
        assert mann_whitney_power(a, m, n) == pytest.approx(brute_mann_whitney(a, m, n, 0.05, "greater"), abs=0.05)
    assert mann_whitney_power(0.75, 10, 10, alternative="two-sided") == pytest.approx(
        brute_mann_whitney(0.75, 10, 10, 0.05, "two-sided"), abs=0.05)
    assert mann_whitney_power(0.29, 10, 10, alternative="less") == pytest.approx(
        brute_mann_whitney(0.29, 10, 10, 0.05, "less"), abs=0.05)
    for r, n in [(0.5, 10), (0.3, 25)]:
        assert wilcoxon_power(r, n) == pytest.approx(brute_wilcoxon(r, n, 0.05), abs=0.05)


def test_the_shortcut_agrees_with_noethers_normal_approximation():
    # Noether (1987): power = Phi((A - 1/2) / sqrt((m + n + 1) / (12 m n)) - z_{1 - alpha}), good from n ~ 10
    for a, m, n in [(0.71, 10, 10), (0.71, 30, 30), (0.62, 40, 25), (0.6, 80, 70)]:  # 80/70: the asymptotic test
        noether = stats.norm.cdf((a - 0.5) / np.sqrt((m + n + 1) / (12 * m * n)) - stats.norm.ppf(0.95))
        assert mann_whitney_power(a, m, n) == pytest.approx(noether, abs=0.05)


def test_the_detectable_effect_has_the_power_it_claims():
    for m, n in [(10, 10), (6, 9)]:
        a = detectable_a12(m, n)
        assert brute_mann_whitney(a, m, n, 0.05, "greater") == pytest.approx(0.8, abs=0.05)
        assert mann_whitney_power(a, m, n) == pytest.approx(0.8, abs=0.002)
    r = detectable_rank_biserial(15)
    assert brute_wilcoxon(r, 15, 0.05) == pytest.approx(0.8, abs=0.05)
    # beyond 50 pairs the asymptotic test: the power of the signed-rank test against a normal shift is
    # that of the t test times its efficiency 3 / pi (Noether), at the shift the detectable r means
    r = detectable_rank_biserial(80)
    shift = stats.norm.ppf((1 + r) / 2) / np.sqrt(2)
    t_power = stats.norm.cdf(shift * np.sqrt(80 * 3 / np.pi) - stats.norm.ppf(0.95))
    assert t_power == pytest.approx(0.8, abs=0.03)


def test_the_detectable_effect_shrinks_with_n_and_grows_with_a_stricter_alpha():
    sizes = [detectable_a12(n, n) for n in (3, 5, 10, 20, 30)]
    assert all(a > b for a, b in itertools.pairwise(sizes)) and 0.5 < sizes[-1] < 0.72
    assert detectable_a12(10, 10, alpha=0.0125) > detectable_a12(10, 10)
    assert detectable_a12(10, 10, alternative="two-sided") > detectable_a12(10, 10)
    assert detectable_a12(10, 10, alternative="less") == pytest.approx(1 - detectable_a12(10, 10))
    assert detectable_rank_biserial(30) < detectable_rank_biserial(10) < 1


def test_sizes_too_small_for_any_rejection_detect_nothing():
    assert detectable_a12(2, 2) is None and mann_whitney_power(1.0, 2, 2) == 0.0  # smallest p = 1/6
    assert detectable_a12(3, 3) is not None  # smallest p = 1/20 = alpha
    assert detectable_rank_biserial(4) is None and wilcoxon_smallest_p(4) == pytest.approx(1 / 16)
    assert wilcoxon_smallest_p(5) == pytest.approx(1 / 32)
    assert mann_whitney_power(1.0, 3, 3) == 1.0


def test_seeded_and_reproducible():
    assert detectable_a12(7, 9, seed=5) == detectable_a12(7, 9, seed=5)
    assert detectable_a12(7, 9, seed=5) != detectable_a12(7, 9, seed=6)
