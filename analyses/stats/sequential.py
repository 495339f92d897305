"""The error of a test looked at several times as the data grow, simulated over a given sequence of looks.

A study that reports its tests at every stage and reads a rejection at any stage as the answer
tests many times: its chance of a false rejection is that of *any* look rejecting, above the
level of each look alone. :func:`simulate_looks` draws whole studies (the final counts of two
groups, from a given true effect), takes each look as a prefix of them (runs are added in order,
so the data of an earlier look are part of every later one), and tests at every look, giving the
rate of rejection at each look alone, at the final look (the chance of a false rejection when the
verdict is given only at the planned counts), and at any look (when every look gives one).

The tests are the replication's: the one-sided exact Mann-Whitney (H1) and the Brunner-Munzel
one-sided tests against a shifted A12 (H4: ``tost``, both halves; ``non-superiority``, the upper one
alone). Groups are normal, shifted so that the true A12 is ``a12`` (``Phi(delta / sqrt 2)``); the
level of H4's tests is reached at the margin's edge, ``a12 = 0.5 + margin``. The Brunner-Munzel
statistic is computed over all draws at once (:func:`brunner_munzel_p`), the same arithmetic as
statsmodels' ``rank_compare_2indep`` (checked against it in the tests), about 100 times faster.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
from scipy import stats

from analyses.stats import validate
from landscape.errors import InputError

TESTS = ("mann-whitney", "tost", "non-superiority")


def brunner_munzel_p(x: np.ndarray, y: np.ndarray, value: float, alternative: str) -> np.ndarray:
    """Brunner-Munzel's p, row by row, that ``P(x > y) + P(x = y) / 2`` is above or below ``value``.

    ``alternative`` is ``larger`` or ``smaller``; each row of ``x`` is tested against the same row of ``y``:
    statsmodels' ``rank_compare_2indep(x, y).test_prob_superior(value, alternative)`` row by row
    (t on Welch-Satterthwaite degrees of freedom); rows without spread give NaN, as there.
    """
    m, n = x.shape[1], y.shape[1]
    pooled = stats.rankdata(np.concatenate([x, y], axis=1), axis=1)
    r1, r2 = pooled[:, :m], pooled[:, m:]
    i1, i2 = stats.rankdata(x, axis=1), stats.rankdata(y, axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        s1 = np.sum((r1 - i1 - r1.mean(axis=1, keepdims=True) + i1.mean(axis=1, keepdims=True)) ** 2, axis=1) / (m - 1)
        s2 = np.sum((r2 - i2 - r2.mean(axis=1, keepdims=True) + i2.mean(axis=1, keepdims=True)) ** 2, axis=1) / (n - 1)
        df = (m * s1 + n * s2) ** 2 / ((m * s1) ** 2 / (m - 1) + (n * s2) ** 2 / (n - 1))
        total = m + n
        var = total * (s1 / n**2 / m + s2 / m**2 / n)
        prob = (r1.mean(axis=1) - (m + 1) / 2) / n
        t = (prob - value) / np.sqrt(var / total)
        return stats.t.sf(t, df) if alternative == "larger" else stats.t.cdf(t, df)


@dataclass(frozen=True)
class LookErrors:
    """How often a test rejected over a sequence of looks at growing data.

    Attributes:
        test: ``mann-whitney``, ``tost`` or ``non-superiority``.
        looks: The sizes of the two groups at each look, the final (planned) look last.
        a12: The true A12 the groups were drawn with.
        alpha: Each look's level.
        margin: H4's margin (its tests' nulls are at ``0.5 +- margin``).
        draws: Simulated studies.
        seed: Their seed.
        per_look: The rejection rate at each look alone.
        final: The rejection rate at the final look: a false rejection's chance when only the planned
            counts give a verdict (when ``a12`` is on the null).
        any_look: The rate of studies rejected at one look or more: the chance when every look gives one.
        stderr: The binomial standard error of ``any_look`` (the others' are no larger than 0.5 / sqrt(draws)).
    """

    test: str
    looks: tuple[tuple[int, int], ...]
    a12: float
    alpha: float
    margin: float
    draws: int
    seed: int
    per_look: tuple[float, ...]
    final: float
    any_look: float
    stderr: float

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready."""
        return asdict(self)


def _rejects(test: str, x: np.ndarray, y: np.ndarray, alpha: float, margin: float) -> np.ndarray:
    if test == "mann-whitney":
        return stats.mannwhitneyu(x, y, axis=1, alternative="greater", method="exact").pvalue <= alpha
    upper = brunner_munzel_p(x, y, 0.5 + margin, "smaller")
    if test == "non-superiority":
        return np.nan_to_num(upper, nan=1.0) <= alpha
    lower = brunner_munzel_p(x, y, 0.5 - margin, "larger")
    return np.nan_to_num(np.maximum(lower, upper), nan=1.0) <= alpha


def _looks(looks: Sequence[tuple[int, int]]) -> tuple[tuple[int, int], ...]:
    out = tuple((int(a), int(b)) for a, b in looks)
    if not out or any(min(a, b) < 2 for a, b in out):
        raise InputError(f"every look needs at least 2 values a group, not {out}")
    if any(a2 < a1 or b2 < b1 for (a1, b1), (a2, b2) in itertools.pairwise(out)):
        raise InputError(f"looks must come at growing sizes, the final (planned) one last, not {out}")
    return out


def simulate_looks(test: str, looks: Sequence[tuple[int, int]], *, a12: float = 0.5, alpha: float = 0.05,
                   margin: float = 0.21, draws: int = 4000, seed: int = 0, chunk: int = 2000) -> LookErrors:
    """The rejection rates of ``test`` over ``looks`` when the true A12 is ``a12``.

    Args:
        test: ``mann-whitney`` (one-sided exact, first group above the second), ``tost`` (equivalence
            within ``0.5 +- margin``) or ``non-superiority`` (first group not above by the margin).
        looks: ``(m, n)`` at each look, growing, the final one last.
        a12: The true A12 of the first group over the second (0.5 for H1's null; ``0.5 + margin`` for
            H4's least favourable null).
        alpha: Each look's level.
        margin: H4's margin.
        draws: Simulated studies (the same draws whatever ``chunk``).
        seed: Seed of the draws.
        chunk: Studies drawn at once (memory only).

    Raises:
        InputError: An unknown test, fewer than 2 values at a look, looks that shrink, a level or
            A12 out of range, fewer than 1 draw.
    """
    if test not in TESTS:
        raise InputError(f"test must be one of {', '.join(TESTS)}, not {test!r}")
    sizes = _looks(looks)
    level = validate.probability(alpha, "alpha", high=0.5 if test != "mann-whitney" else 1.0)
    width = validate.probability(margin, "margin", high=0.5)
    effect = validate.probability(a12, "a12")
    if int(draws) != draws or draws < 1:
        raise InputError(f"draws must be a whole number of at least 1, not {draws!r}")
    delta = np.sqrt(2.0) * stats.norm.ppf(effect)
    m, n = sizes[-1]
    rng = np.random.default_rng(seed)
    hits = np.zeros((int(draws), len(sizes)), dtype=bool)
    for start in range(0, int(draws), chunk):  # one stream, drawn in chunks of whole studies
        b = min(chunk, int(draws) - start)
        z = rng.standard_normal((b, m + n))
        x, y = z[:, :m] + delta, z[:, m:]
        for k, (a, c) in enumerate(sizes):
            hits[start:start + b, k] = _rejects(test, x[:, :a], y[:, :c], level, width)
    any_look = float(hits.any(axis=1).mean())
    return LookErrors(test=test, looks=sizes, a12=effect, alpha=level, margin=width, draws=int(draws), seed=seed,
                      per_look=tuple(float(v) for v in hits.mean(axis=0)), final=float(hits[:, -1].mean()),
                      any_look=any_look, stderr=float(np.sqrt(any_look * (1 - any_look) / int(draws))))
