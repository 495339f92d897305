"""When a rank test's p is exact: the one rule both comparisons follow, stated once.

Mann-Whitney (two groups of m and n):
    * no ties and m, n <= 50: scipy's exact null distribution of U (``exact``);
    * ties and at most 50,000 ways to split the pooled values into the two groups: every split
      enumerated (scipy's permutation test, ``permutation``), exact given the ties;
    * otherwise the normal approximation with the tie and continuity corrections (``asymptotic``).

Wilcoxon signed-rank (n pairs, zero differences dropped, as Wilcoxon did):
    * no zeros, no tied |differences| and n <= 50: the exact null distribution (``exact``);
    * zeros or ties and n <= 13 (8,192 sign patterns): every pattern enumerated (``permutation``);
    * otherwise the normal approximation with the tie correction (``asymptotic``).

The bounds keep every exact p under about a second on one core; scipy's own ``auto`` switches to
the approximation far sooner for Mann-Whitney (8 values a group), where it is least accurate.
"""

from __future__ import annotations

from math import comb
from typing import Literal

import numpy as np
from scipy import stats

Method = Literal["exact", "permutation", "asymptotic"]
EXACT_MAX = 50
SPLITS_MAX = 50_000
SIGNED_PERMUTATION_MAX = 13


def mann_whitney_method(x: np.ndarray, y: np.ndarray) -> Method:
    """The rule's method for a Mann-Whitney test of ``x`` against ``y``."""
    pooled = np.concatenate([x, y])
    if len(np.unique(pooled)) == len(pooled):
        return "exact" if max(len(x), len(y)) <= EXACT_MAX else "asymptotic"
    return "permutation" if comb(len(pooled), len(x)) <= SPLITS_MAX else "asymptotic"


def wilcoxon_method(d: np.ndarray) -> Method:
    """The rule's method for a Wilcoxon signed-rank test of the differences ``d``."""
    nonzero = d[d != 0]
    if len(nonzero) == len(d) and len(np.unique(np.abs(d))) == len(d):
        return "exact" if len(d) <= EXACT_MAX else "asymptotic"
    return "permutation" if len(nonzero) <= SIGNED_PERMUTATION_MAX else "asymptotic"


def scipy_method(method: Method, splits: int) -> str | stats.PermutationMethod:
    """The ``method`` argument of scipy for ``method``; a permutation test enumerates all ``splits``."""
    if method == "permutation":
        return stats.PermutationMethod(n_resamples=splits)
    return method
