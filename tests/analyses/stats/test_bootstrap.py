"""The bootstrap interval of a median."""

import numpy as np

from analyses.stats.bootstrap import median_interval


def test_the_interval_covers_the_true_median_about_as_often_as_it_says():
    # 200 samples of 40 from a normal of median 3: a 95 % interval should miss it about 10 times
    misses = 0
    for seed in range(200):
        low, high = median_interval(np.random.default_rng(seed).normal(3.0, 1.0, 40), seed)
        misses += not low <= 3.0 <= high
    assert 2 <= misses <= 22


def test_small_and_degenerate_samples():
    assert median_interval([1.0, 2.0]) == (None, None)
    assert median_interval([4.0, 4.0, 4.0]) == (4.0, 4.0)
    low, high = median_interval([1.0, 2.0, 3.0, 4.0, 50.0], seed=3)
    assert low <= 3.0 <= high and median_interval([1.0, 2.0, 3.0, 4.0, 50.0], seed=3) == (low, high)
