"""The power of the rank tests, and the smallest effect each could detect at its sample sizes.

The effect model is the usual one for rank tests: a shift of a normal distribution, in whose terms
an A12 of ``a`` is a shift of ``sqrt(2) * Phi^-1(a)`` standard deviations, and a matched-pairs
rank-biserial correlation ``r`` (paired differences ``N(delta, 1)``) is ``2 Phi(sqrt(2) delta) - 1``.
Data are taken continuous (no ties), so the test is the one :mod:`analyses.stats.exactness` picks
for untied data: exact up to 50 a group, the normal approximation beyond.

Power is simulated with common random numbers: ``draws`` seeded samples of standard normals are
drawn once, and for each the smallest shift at which the test rejects is found exactly. A rank
test rejects when its statistic reaches a critical value (found by bisection on scipy's own
p-values of samples built to have a given statistic), and its statistic grows with the shift one
pair (or one Walsh average) at a time, so that smallest shift is an order statistic of the
pairwise differences. Power at a shift is then the share of draws whose threshold lies below it,
and the detectable effect at power 0.8 is the 0.8 quantile of the thresholds: one sort.
Power is of rejecting in the direction of the effect (for a two-sided test, its upper half).
"""

from __future__ import annotations

from collections.abc import Callable
from functools import lru_cache

import numpy as np
from scipy import stats

from analyses.stats import validate
from analyses.stats.exactness import EXACT_MAX
from landscape.errors import InputError

DRAWS = 2000
POWER = 0.8
_CHUNK = 2_000_000  # pairwise differences held at once


def _sizes(*sizes: int) -> None:
    for s in sizes:
        if int(s) != s or s < 2:
            raise InputError(f"a group or a set of pairs needs at least 2 values, not {s!r}")


def _untied_method(largest: int) -> str:
    return "exact" if largest <= EXACT_MAX else "asymptotic"


def _mann_whitney_p(m: int, n: int, side: str, u: np.ndarray) -> np.ndarray:
    """The p scipy gives ``x`` over ``y`` at each U in ``u``, on untied samples built to have it."""
    full, rest = np.divmod(u, n)  # x_i above all n of y for the first `full` of x, one more above `rest`
    i = np.arange(m)
    below = np.where(i < full[:, None], n, np.where(i == full[:, None], rest[:, None], 0))
    x = below - 0.5 + (i + 1) / (2.0 * (m + 1))  # each x between its y's, no two x equal
    y = np.broadcast_to(np.arange(n, dtype=float), (len(u), n))
    return stats.mannwhitneyu(x, y, alternative=side, method=_untied_method(max(m, n)), axis=1).pvalue


def _wilcoxon_p(n: int, side: str, w: np.ndarray) -> np.ndarray:
    """The p scipy gives each positive-rank sum in ``w``, on untied nonzero differences built to have it."""
    left, signs = w.copy(), np.empty((len(w), n))
    for rank in range(n, 0, -1):  # greedy: every sum up to n(n+1)/2 is a subset sum of 1..n
        take = rank <= left
        signs[:, rank - 1] = np.where(take, 1.0, -1.0)
        left = left - take * rank
    return stats.wilcoxon(signs * np.arange(1, n + 1), alternative=side, method=_untied_method(n), axis=1).pvalue


def _p_function(test: str, sizes: tuple[int, ...], side: str) -> tuple[Callable[[np.ndarray], np.ndarray], int]:
    """The test's p as a function of its statistic, and the statistic's largest value."""
    if test == "mann-whitney":
        m, n = sizes
        return (lambda u: _mann_whitney_p(m, n, side, u)), m * n
    (n,) = sizes
    return (lambda w: _wilcoxon_p(n, side, w)), n * (n + 1) // 2


@lru_cache(maxsize=256)
def _critical(test: str, sizes: tuple[int, ...], side: str, alpha: float) -> int | None:
    """The smallest statistic in the upper half whose p is at most ``alpha``; None when none is.

    p falls as the statistic rises through the upper half, so a bisection finds it in a few scipy calls.
    """
    p, top = _p_function(test, sizes, side)
    if p(np.array([top]))[0] > alpha:
        return None
    low, high = -(-top // 2), top  # p(high) <= alpha; search [low, high]
    while low < high:
        mid = (low + high) // 2
        if p(np.array([mid]))[0] <= alpha:
            high = mid
        else:
            low = mid + 1
    return high


@lru_cache(maxsize=256)
def _mann_whitney_thresholds(m: int, n: int, alpha: float, alternative: str, draws: int, seed: int) -> np.ndarray:
    """Each draw's smallest rejecting shift, sorted (empty when no U rejects)."""
    side = "two-sided" if alternative == "two-sided" else "greater"
    k = _critical("mann-whitney", (m, n), side, alpha)
    if k is None:
        return np.empty(0)
    rng = np.random.default_rng(seed)
    out = np.empty(draws)
    chunk = max(1, _CHUNK // (m * n))
    for start in range(0, draws, chunk):
        b = min(chunk, draws - start)
        zx, zy = rng.standard_normal((b, m)), rng.standard_normal((b, n))
        diffs = (zy[:, None, :] - zx[:, :, None]).reshape(b, -1)  # U(shift) = #{diffs < shift}
        out[start:start + b] = np.partition(diffs, k - 1, axis=1)[:, k - 1]
    return np.sort(out)


@lru_cache(maxsize=256)
def _wilcoxon_thresholds(n: int, alpha: float, alternative: str, draws: int, seed: int) -> np.ndarray:
    """Each draw's smallest rejecting shift of the differences, sorted (empty when no W+ rejects)."""
    side = "two-sided" if alternative == "two-sided" else "greater"
    k = _critical("wilcoxon", (n,), side, alpha)
    if k is None:
        return np.empty(0)
    rng = np.random.default_rng(seed)
    i, j = np.triu_indices(n)
    out = np.empty(draws)
    chunk = max(1, _CHUNK // len(i))
    for start in range(0, draws, chunk):
        b = min(chunk, draws - start)
        z = rng.standard_normal((b, n))
        walsh = -(z[:, i] + z[:, j]) / 2  # W+(shift) = #{walsh < shift}
        out[start:start + b] = np.partition(walsh, k - 1, axis=1)[:, k - 1]
    return np.sort(out)


def _effect(value: float, name: str, low: float) -> float:
    v = float(value)
    if not low <= v <= 1.0:
        raise InputError(f"{name} must lie in [{low:g}, 1], not {value!r}")
    return v


def _power(thresholds: np.ndarray, shift: float) -> float:
    return float(np.count_nonzero(thresholds < shift) / len(thresholds)) if len(thresholds) else 0.0


def _quantile(thresholds: np.ndarray, power: float) -> float | None:
    if not len(thresholds):
        return None
    q = thresholds[int(np.ceil(power * len(thresholds))) - 1]
    return float(q) if np.isfinite(q) else None


def mann_whitney_power(a12: float, m: int, n: int, *, alpha: float = 0.05, alternative: str = "greater",
                       draws: int = DRAWS, seed: int = 0) -> float:
    """The probability that a Mann-Whitney test of m against n values rejects when the true A12 is ``a12``.

    For ``less`` the effect is below 0.5 (A12 = 0.29 is as strong as 0.71 is for ``greater``).

    Raises:
        InputError: A12 outside [0, 1], alpha outside (0, 1), fewer than 2 values, an unknown alternative.
    """
    a, alt = _effect(a12, "A12", 0.0), validate.alternative(alternative)
    _sizes(m, n)
    thresholds = _mann_whitney_thresholds(int(m), int(n), validate.probability(alpha, "alpha"), alt, draws, seed)
    a = 1.0 - a if alt == "less" else a
    return _power(thresholds, np.sqrt(2.0) * stats.norm.ppf(a))


def detectable_a12(m: int, n: int, *, alpha: float = 0.05, alternative: str = "greater", power: float = POWER,
                   draws: int = DRAWS, seed: int = 0) -> float | None:
    """The smallest A12 that a Mann-Whitney test of m against n values detects with probability ``power``.

    Returns:
        That A12 (below 0.5 for ``less``; for ``two-sided`` the upper one, ``1 -`` it below), or None when
        no sample of these sizes can reach ``alpha``.

    Raises:
        InputError: alpha or power outside (0, 1), fewer than 2 values, an unknown alternative.
    """
    alt = validate.alternative(alternative)
    _sizes(m, n)
    shift = _quantile(_mann_whitney_thresholds(int(m), int(n), validate.probability(alpha, "alpha"), alt, draws,
                                               seed), validate.probability(power, "power"))
    if shift is None:
        return None
    a = float(stats.norm.cdf(shift / np.sqrt(2.0)))
    return 1.0 - a if alt == "less" else a


def wilcoxon_power(r_rb: float, n: int, *, alpha: float = 0.05, alternative: str = "greater", draws: int = DRAWS,
                   seed: int = 0) -> float:
    """The probability that a Wilcoxon signed-rank test of n pairs rejects at a rank-biserial ``r_rb``.

    For ``less`` the effect is negative.

    Raises:
        InputError: r_rb outside [-1, 1], alpha outside (0, 1), fewer than 2 pairs, an unknown alternative.
    """
    r, alt = _effect(r_rb, "r_rb", -1.0), validate.alternative(alternative)
    _sizes(n)
    thresholds = _wilcoxon_thresholds(int(n), validate.probability(alpha, "alpha"), alt, draws, seed)
    r = -r if alt == "less" else r
    return _power(thresholds, stats.norm.ppf((1.0 + r) / 2.0) / np.sqrt(2.0))


def detectable_rank_biserial(n: int, *, alpha: float = 0.05, alternative: str = "greater", power: float = POWER,
                             draws: int = DRAWS, seed: int = 0) -> float | None:
    """The smallest matched-pairs rank-biserial r that a Wilcoxon test of n pairs detects with ``power``.

    Returns:
        That r (negative for ``less``; for ``two-sided`` the positive one), or None when no n pairs can
        reach ``alpha``.

    Raises:
        InputError: alpha or power outside (0, 1), fewer than 2 pairs, an unknown alternative.
    """
    alt = validate.alternative(alternative)
    _sizes(n)
    shift = _quantile(_wilcoxon_thresholds(int(n), validate.probability(alpha, "alpha"), alt, draws, seed),
                      validate.probability(power, "power"))
    if shift is None:
        return None
    r = float(2.0 * stats.norm.cdf(np.sqrt(2.0) * shift) - 1.0)
    return -r if alt == "less" else r


def mann_whitney_smallest_p(m: int, n: int, *, alternative: str = "greater") -> float:
    """The smallest p a Mann-Whitney test of m against n untied values can give (every x above every y)."""
    alt = validate.alternative(alternative)
    _sizes(m, n)
    return float(_mann_whitney_p(int(m), int(n), "two-sided" if alt == "two-sided" else "greater",
                                 np.array([int(m) * int(n)]))[0])


def wilcoxon_smallest_p(n: int, *, alternative: str = "greater") -> float:
    """The smallest p a Wilcoxon signed-rank test of n pairs can give (every difference of one sign)."""
    alt = validate.alternative(alternative)
    _sizes(n)
    return float(_wilcoxon_p(int(n), "two-sided" if alt == "two-sided" else "greater",
                             np.array([int(n) * (int(n) + 1) // 2]))[0])
