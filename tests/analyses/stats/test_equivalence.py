"""TOST equivalence in A12 units: its decisions, its interval, its level and its detectable margin."""

import numpy as np
import pytest
from scipy import stats
from statsmodels.stats.nonparametric import rank_compare_2indep

from analyses.stats.equivalence import MARGIN, detectable_margin, equivalence_power, equivalence_test


def draw(a12, n, seed):
    rng = np.random.default_rng(seed)
    return rng.normal(np.sqrt(2) * stats.norm.ppf(a12), 1, n), rng.normal(0, 1, n)


def test_equal_groups_are_shown_equivalent_and_shifted_ones_are_not():
    x, y = draw(0.5, 60, 0)
    r = equivalence_test(x, y, names=("set 4", "set 3"))
    assert r.label == "set 4 ~ set 3" and r.margin == MARGIN == 0.21 and r.equivalent
    assert r.p == max(r.p_lower, r.p_upper) <= 0.05
    assert 0.5 - r.margin < r.interval[0] < r.interval[1] < 0.5 + r.margin
    assert r.smallest_margin == pytest.approx(max(0.5 - r.interval[0], r.interval[1] - 0.5))
    far = equivalence_test(*draw(0.85, 30, 1))
    assert not far.equivalent and far.p_upper > 0.05 and far.p_lower < 0.05


def test_decision_matches_the_interval_inside_the_margin():
    for seed in range(20):
        r = equivalence_test(*draw(0.55, 25, seed), margin=0.2)
        inside = r.interval[0] > 0.3 and r.interval[1] < 0.7
        assert r.equivalent == inside


def test_a12_is_the_groups_a12():
    x, y = draw(0.6, 20, 2)
    r = equivalence_test(x, y)
    assert r.a12.estimate == pytest.approx(stats.mannwhitneyu(x, y).statistic / 400)
    assert r.interval[0] < r.a12.estimate < r.interval[1]


def test_the_level_holds_at_the_margin_and_the_detectable_margin_has_its_power():
    # 400 simulated pairs of groups of 20: at the margin, equivalence at most about 5 %; with equal groups
    # and the detectable margin (the normal approximation), about 80 % (the TOST of statsmodels directly,
    # which equivalence_test wraps, to skip 800 bootstraps of A12)
    def share(a12, width):
        return np.mean([rank_compare_2indep(*draw(a12, 20, s)).tost_prob_superior(0.5 - width, 0.5 + width).pvalue
                        <= 0.05 for s in range(400)])

    assert equivalence_test(*draw(0.5, 20, 7)).p == rank_compare_2indep(*draw(0.5, 20, 7)).tost_prob_superior(
        0.29, 0.71).pvalue
    assert share(0.71, 0.21) <= 0.08
    width = detectable_margin(20, 20)
    assert 0.25 < width < 0.3
    assert share(0.5, width) == pytest.approx(0.8, abs=0.08)
    # the same approximation solved for the power: 0.8 at the detectable margin, and the simulated share at 0.21
    assert equivalence_power(20, 20, width) == pytest.approx(0.8)
    assert 0.3 < equivalence_power(20, 20, 0.21) < 0.6
    assert share(0.5, 0.21) == pytest.approx(equivalence_power(20, 20, 0.21), abs=0.08)
    assert equivalence_power(4, 4, 0.21) == 0.0 and equivalence_power(10, 10, 0.21) < equivalence_power(20, 20, 0.21)
    assert detectable_margin(10, 10) > width > detectable_margin(30, 30)
    assert detectable_margin(4, 4) is None


def test_data_without_spread_show_nothing():
    r = equivalence_test([1.0, 1.0, 1.0], [1.0, 1.0, 1.0])
    assert r.p == 1.0 and not r.equivalent and r.interval is None and r.smallest_margin is None
    assert not equivalence_test([5, 6, 7.0], [1, 2, 3.0]).equivalent


def test_the_declared_primary_picks_the_p_holm_takes_and_another_is_refused():
    import numpy as np
    import pytest

    from analyses.stats import equivalence_test
    from landscape.errors import InputError

    rng = np.random.default_rng(0)
    x, y = rng.normal(size=15), rng.normal(size=15) + 0.3
    both, upper = equivalence_test(x, y), equivalence_test(x, y, primary="non-superiority")
    assert both.primary_p == both.p and upper.primary_p == upper.p_upper != upper.p
    with pytest.raises(InputError, match="primary"):
        equivalence_test(x, y, primary="superiority")
