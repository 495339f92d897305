"""The share of bypass-holding pairs a count allows: the joint bound, its exact coverage, the test and its power."""

import math

import numpy as np
import pytest
from scipy import stats

from analyses.bypass.share import coverage, critical_count, detectable_share, share_bound
from landscape.errors import InputError


def test_each_bound_is_clopper_pearson_at_the_root_of_the_joint_confidence():
    b = share_bound(0, 7, rate=(20, 20), confidence=0.95)
    assert b.each == pytest.approx(math.sqrt(0.95)) and b.each ** 2 == pytest.approx(0.95)
    # Clopper-Pearson from the beta quantiles, not from binomtest: 0 of 7 and 20 of 20
    assert b.verdict_upper == pytest.approx(stats.beta.ppf(b.each, 1, 7))
    assert b.detection_lower == pytest.approx(stats.beta.ppf(1 - b.each, 20, 1))
    assert b.share_upper == pytest.approx(b.verdict_upper / b.detection_lower)
    ratio_of_95 = stats.beta.ppf(0.95, 1, 7) / stats.beta.ppf(0.05, 20, 1)
    assert b.share_upper > ratio_of_95  # wider than the ratio of two 95 % bounds, as a joint 95 % must be


def test_no_rate_no_bound_and_a_zero_rate_bounds_nothing():
    assert share_bound(0, 10, rate=None).share_upper is None
    assert share_bound(0, 10, rate=(0, 20)).share_upper == 1.0


@pytest.mark.parametrize(("share", "detection", "pairs"), [(0.1, 1.0, 7), (0.42, 1.0, 7), (0.3, 0.9, 14),
                                                           (0.15, 0.8, 30), (0.6, 0.95, 20), (0.05, 1.0, 60)])
def test_the_joint_bound_holds_the_share_at_its_confidence(share, detection, pairs):
    held = coverage(share, detection, pairs, 20, 0.95)
    assert held >= 0.95, held


def test_coverage_is_the_frequency_of_bounds_that_hold():
    rng = np.random.default_rng(0)
    share, detection, pairs, tried = 0.3, 0.9, 14, 20
    k = rng.binomial(pairs, detection * share, 400)
    d = rng.binomial(tried, detection, 400)
    bounds = {(a, b): share_bound(a, pairs, rate=(b, tried)).share_upper for a in set(k.tolist())
              for b in set(d.tolist())}  # each outcome's bound once
    held = np.mean([share <= bounds[a, b] for a, b in zip(k.tolist(), d.tolist(), strict=True)])
    assert abs(held - coverage(share, detection, pairs, tried)) < 0.03


def test_the_test_against_the_false_rate_and_its_detectable_share():
    b = share_bound(3, 20, rate=(20, 20), false_rate=0.05, alpha=0.05)
    assert b.p_some == pytest.approx(stats.binom.sf(2, 20, 0.05)) and not b.shown
    assert share_bound(5, 20, rate=(20, 20)).shown
    k = critical_count(20, 0.05, 0.05)
    assert stats.binom.sf(k - 1, 20, 0.05) <= 0.05 < stats.binom.sf(k - 2, 20, 0.05)
    q = detectable_share(20, 0.9, 0.05, 0.05)
    power = stats.binom.sf(k - 1, 20, 0.9 * q + 0.05 * (1 - q))
    below = stats.binom.sf(k - 1, 20, 0.9 * (q - 0.01) + 0.05 * (1 - q + 0.01))
    assert power >= 0.8 > below
    assert detectable_share(3, 0.9, 0.05, 0.05) is not None  # 3 of 3 verdicts reject: a share of 1 shows
    assert detectable_share(20, 0.05, 0.05, 0.05) is None  # a detector no better than its false rate sees nothing


@pytest.mark.parametrize("args", [(0, 0, None), (4, 3, None), (1, 5, (21, 20)), (1, 5, (0, 0))])
def test_bad_counts_are_refused(args):
    k, n, rate = args
    with pytest.raises(InputError):
        share_bound(k, n, rate=rate)
    with pytest.raises(InputError, match="confidence"):
        share_bound(0, 5, rate=None, confidence=1.0)
