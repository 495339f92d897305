"""The rule that decides when a rank test's p is exact."""

import numpy as np

from analyses.stats.exactness import mann_whitney_method, wilcoxon_method


def test_mann_whitney_rule():
    rng = np.random.default_rng(0)
    assert mann_whitney_method(rng.normal(size=30), rng.normal(size=30)) == "exact"
    assert mann_whitney_method(rng.normal(size=51), rng.normal(size=5)) == "asymptotic"
    tied = np.round(rng.normal(size=9))
    assert mann_whitney_method(tied, np.round(rng.normal(size=9))) == "permutation"  # C(18, 9) = 48,620 splits
    assert mann_whitney_method(tied, np.round(rng.normal(size=10))) == "asymptotic"  # C(19, 9) = 92,378


def test_wilcoxon_rule():
    rng = np.random.default_rng(0)
    assert wilcoxon_method(rng.normal(size=50)) == "exact"
    assert wilcoxon_method(rng.normal(size=51)) == "asymptotic"
    assert wilcoxon_method(np.array([1.0, 0.0, 2.0, 3.0])) == "permutation"
    assert wilcoxon_method(np.r_[np.round(rng.normal(size=13), 1), 0.0]) == "permutation"  # 13 nonzero
    assert wilcoxon_method(np.r_[1.0, np.arange(1.0, 14.0)]) == "asymptotic"  # 14 nonzero, one tie
