"""A bypass verdict from the replicates' barriers, with the difference it rests on and its interval.

Two rules:

- ``best`` (for a deterministic fitness, and the default): each replicate's path was profiled
  afresh, so its barrier is an honest bound on what that path costs; the lowest over replicates
  is the best path found in that space. The frozen barrier is the lowest frozen one; the free one
  is the lowest free one, or the frozen one if that is lower (a frozen path is a free path). A
  replicate that finds the ridge decides, as it should: the ridge is there.
- ``median`` (issue 13's rule, kept to measure against): medians over replicates, with the larger
  interquartile range of the two spaces as the margin a difference must clear. Replicates that
  did and did not find a ridge make the spread large, which is why it misses real bypasses.

The verdict: ``no bypass (control path high)`` when the frozen barrier is within ``tolerance``
of 0; ``bypass`` when frozen minus free exceeds the tolerance (and, for ``median``, the spread);
``no bypass (barrier in both)`` otherwise.

Every verdict reports the **difference**, frozen minus free barrier, relative to the lower
endpoint's fitness (when that is positive; otherwise in fitness units), with a percentile
bootstrap interval over replicates: the replicates are drawn again with replacement, in pairs
(free replicate ``r`` was searched from frozen replicate ``r``, or with its seed), and the rule
applied to each draw. With one replicate there is no interval.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import asdict, dataclass

import numpy as np
from scipy import stats

from landscape.bypass_family import BypassVerdict
from landscape.errors import InputError

RULES = ("best", "median")
VERDICTS = tuple(BypassVerdict)
RESAMPLES = 2000


@dataclass(frozen=True)
class Verdict:
    """What the replicates say.

    Attributes:
        verdict: One of :class:`BypassVerdict` (:data:`VERDICTS`).
        rule: ``best`` or ``median``.
        frozen: The rule's frozen barrier (the lowest, or the median).
        free: The rule's free barrier.
        spread: The larger interquartile range of the two spaces' barriers (the median rule's margin).
        difference: ``frozen - free``, fitness units.
        scale: What the difference is divided by: the lower endpoint's fitness, or 1 when that is
            not positive.
        relative: ``difference / scale``.
        interval: The ``1 - alpha`` bootstrap interval of ``relative`` over replicates, or
            ``None`` with one replicate.
        alpha: One minus the interval's confidence.
        tolerance: The barrier that counts as none.
    """

    verdict: BypassVerdict
    rule: str
    frozen: float
    free: float
    spread: float
    difference: float
    scale: float
    relative: float
    interval: tuple[float, float] | None
    alpha: float
    tolerance: float

    def to_dict(self) -> dict[str, object]:
        """JSON-ready."""
        return asdict(self) | {"interval": None if self.interval is None else list(self.interval)}


def check_settings(tolerance: float | None, alpha: float) -> None:
    """Refuses a tolerance that is not a finite barrier of 0 or more, and an alpha outside (0, 1).

    Raises:
        InputError: Saying which and what is expected.
    """
    if tolerance is not None and not (isinstance(tolerance, int | float) and math.isfinite(tolerance)
                                      and tolerance >= 0):
        raise InputError(f"a tolerance of {tolerance!r}: expected a finite barrier of 0 or more (fitness units)")
    if not (isinstance(alpha, int | float) and 0 < alpha < 1):
        raise InputError(f"an alpha of {alpha!r}: expected a number strictly between 0 and 1, e.g. 0.05")


def _statistic(rule: str, frozen: np.ndarray, free: np.ndarray, axis: int = -1) -> tuple[np.ndarray, np.ndarray]:
    if rule == "best":
        f = np.min(frozen, axis=axis)
        return f, np.minimum(np.min(free, axis=axis), f)
    return np.median(frozen, axis=axis), np.median(free, axis=axis)


def _iqr(x: np.ndarray) -> float:
    q1, q3 = np.quantile(x, [0.25, 0.75])
    return float(q3 - q1)


def decide(frozen: Sequence[float], free: Sequence[float], *, rule: str = "best", tolerance: float,
           lower: float, alpha: float = 0.05, seed: int = 0) -> Verdict:
    """The verdict, the difference and its interval, from paired replicate barriers.

    Args:
        frozen: Each replicate's frozen barrier.
        free: Each replicate's free barrier, in the same order.
        rule: ``best`` or ``median``.
        tolerance: The barrier that counts as none.
        lower: The lower endpoint's fitness (the difference's scale when positive).
        alpha: One minus the interval's confidence.
        seed: Seed of the bootstrap.

    Raises:
        InputError: On an unknown rule, unpaired or empty barriers, or a tolerance or alpha out of range.
    """
    if rule not in RULES:
        raise InputError(f"verdict rule {rule!r}: expected one of {', '.join(RULES)}")
    check_settings(tolerance, alpha)
    f, g = np.asarray(frozen, dtype=float), np.asarray(free, dtype=float)
    if f.size == 0 or f.shape != g.shape:
        raise InputError(f"{f.size} frozen and {g.size} free barriers: expected as many of each, at least one")
    fz, fr = (float(x) for x in _statistic(rule, f, g))
    spread = max(_iqr(f), _iqr(g))
    if fz <= tolerance:
        verdict = BypassVerdict.CONTROL_HIGH
    elif fz - fr > (max(spread, tolerance) if rule == "median" else tolerance):
        verdict = BypassVerdict.BYPASS
    else:
        verdict = BypassVerdict.BARRIER_BOTH
    scale = float(lower) if lower > 0 else 1.0
    interval = None
    if f.size >= 2:
        def relative(x: np.ndarray, y: np.ndarray, axis: int = -1) -> np.ndarray:
            a, b = _statistic(rule, x, y, axis)
            return (a - b) / scale

        values = relative(f, g)
        if np.ptp(f - g) == 0 and np.ptp(f) == 0:
            interval = (float(values), float(values))
        else:
            ci = stats.bootstrap((f, g), relative, paired=True, vectorized=True, n_resamples=RESAMPLES,
                                 method="percentile", confidence_level=1 - alpha,
                                 random_state=np.random.default_rng(seed)).confidence_interval
            interval = (float(ci.low), float(ci.high))
    return Verdict(verdict, rule, fz, fr, spread, fz - fr, scale, (fz - fr) / scale, interval, float(alpha),
                   float(tolerance))
