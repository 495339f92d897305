"""What a count of bypass verdicts allows about the share of pairs that hold a bypass, at one stated confidence.

A run set's ``k`` bypass verdicts in ``n`` pairs bound the **verdict rate** ``p`` (the share of such
pairs the detector calls a bypass). What the paper asks about is the **share** ``q`` of pairs that
*hold* a bypass, and the detector finds one with probability ``r`` (its detection rate, measured on
a family with a known answer: ``d`` right of ``m`` tried), so ``p = r q + e (1 - q) >= r q`` for
any false-bypass rate ``e >= 0``, and ``q <= p / r``.

The bound on ``q`` is a bound on two unknowns, so its confidence is the **joint** one of both
bounds. The two counts come from independent experiments (the run set's pairs; the power curve's
seeds), so the event "``p <= p_U`` and ``r >= r_L``" has probability at least the product of the
two bounds' confidences; each is taken at ``sqrt(confidence)`` (0.9747 for 0.95), so the product is
``confidence``, and on that event ``q <= p_U / r_L``. (A ratio of two 95 % bounds holds at a joint
0.9025 only, by this argument; the coverage of both, computed exactly by enumeration, is in
``docs/test-bypass.md``.) Each bound is one-sided Clopper-Pearson (``scipy.stats.binomtest``).

Whether some pairs hold a bypass at all is a one-sided binomial test of ``k`` against the largest
false-bypass rate the detector was validated at (:data:`analyses.bypass.validated.FALSE_MAX`, 5 %):
more bypass verdicts than false ones alone would give. Its **detectable share** is the smallest
``q`` that this test finds with power 0.8 when the detector finds bypasses at ``r_L``.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

from scipy import stats

from landscape.errors import InputError

POWER = 0.8
"""The power at which the detectable share is given (as every detectable effect of the project is)."""


@dataclass(frozen=True)
class ShareBound:
    """What ``bypasses`` verdicts in ``pairs`` allow.

    Attributes:
        bypasses: Pairs called a bypass.
        pairs: Pairs tested.
        rate: The detection rate's count, ``(right, tried)`` on the family (None: not measured).
        confidence: The joint confidence of ``share_upper``.
        each: The confidence of each of the two bounds (``sqrt(confidence)``).
        verdict_upper: The one-sided upper bound of the verdict rate, at ``each``.
        detection_lower: The one-sided lower bound of the detection rate, at ``each`` (None without ``rate``).
        share_upper: ``min(1, verdict_upper / detection_lower)``: at most this share of such pairs hold a
            bypass, at ``confidence`` (None without ``rate``; 1 when the detection rate's bound is 0).
        false_rate: The false-bypass rate the test below is against.
        p_some: One-sided binomial p of ``bypasses`` or more at ``false_rate``: small when more pairs are
            called bypasses than false verdicts alone would give.
        alpha: The level of that test.
        detectable: The smallest share of bypass-holding pairs that test finds with power :data:`POWER` at
            the detection rate ``detection_lower`` (None: not even a share of 1, or no rate).
    """

    bypasses: int
    pairs: int
    rate: tuple[int, int] | None
    confidence: float
    each: float
    verdict_upper: float
    detection_lower: float | None
    share_upper: float | None
    false_rate: float
    p_some: float
    alpha: float
    detectable: float | None

    @property
    def shown(self) -> bool:
        """Whether the test finds more bypass verdicts than false ones alone would give."""
        return self.p_some <= self.alpha

    def to_dict(self) -> dict[str, object]:
        """JSON-ready."""
        return asdict(self) | {"rate": None if self.rate is None else list(self.rate), "shown": self.shown}


def upper_bound(k: int, n: int, confidence: float) -> float:
    """The one-sided Clopper-Pearson upper bound of a rate with ``k`` of ``n``."""
    return float(stats.binomtest(k, n, alternative="less").proportion_ci(confidence).high)


def lower_bound(k: int, n: int, confidence: float) -> float:
    """The one-sided Clopper-Pearson lower bound of a rate with ``k`` of ``n`` (0 for ``k = 0``)."""
    return float(stats.binomtest(k, n, alternative="greater").proportion_ci(confidence).low) if k else 0.0


def critical_count(pairs: int, false_rate: float, alpha: float) -> int | None:
    """The fewest bypass verdicts in ``pairs`` the test against ``false_rate`` rejects at (None: no count does)."""
    for k in range(pairs + 1):
        if stats.binom.sf(k - 1, pairs, false_rate) <= alpha:
            return k
    return None


def detectable_share(pairs: int, detection: float, false_rate: float, alpha: float,
                     power: float = POWER) -> float | None:
    """The smallest share of bypass-holding pairs the test against ``false_rate`` finds with ``power``.

    A share ``q`` makes the verdict rate ``detection q + false_rate (1 - q)``; the power is the
    chance of at least :func:`critical_count` verdicts. None when even ``q = 1`` falls short.
    """
    k = critical_count(pairs, false_rate, alpha)
    if k is None:
        return None

    def power_at(q: float) -> float:
        return float(stats.binom.sf(k - 1, pairs, detection * q + false_rate * (1 - q)))

    if power_at(1.0) < power:
        return None
    low, high = 0.0, 1.0
    for _ in range(60):  # bisection: the power rises with q when the detector beats its false rate
        mid = (low + high) / 2
        low, high = (mid, high) if power_at(mid) < power else (low, mid)
    return high


def share_bound(bypasses: int, pairs: int, *, rate: tuple[int, int] | None, confidence: float = 0.95,
                false_rate: float = 0.05, alpha: float = 0.05) -> ShareBound:
    """The bound on the share of bypass-holding pairs at a joint ``confidence``, and the test that some hold one.

    Args:
        bypasses: Pairs called a bypass.
        pairs: Pairs tested.
        rate: ``(right, tried)`` of the detector on bypasses of a known family, at the body size and
            budget used (:func:`analyses.bypass.validated.detection_rate`); None: not measured.
        confidence: The joint confidence of the bound.
        false_rate: The false-bypass rate the test is against.
        alpha: The test's level.

    Raises:
        InputError: Under 1 pair, more bypasses than pairs, a rate of more right than tried, or a
            confidence, false rate or alpha outside (0, 1).
    """
    if pairs < 1 or not 0 <= bypasses <= pairs:
        raise InputError(f"{bypasses} bypasses of {pairs} pairs: expected at least 1 pair and no more bypasses")
    if rate is not None and (rate[1] < 1 or not 0 <= rate[0] <= rate[1]):
        raise InputError(f"a detection rate of {rate[0]} right of {rate[1]}: expected at least 1 tried, at most "
                         "all right")
    for name, value in (("confidence", confidence), ("false-bypass rate", false_rate), ("alpha", alpha)):
        if not 0 < value < 1:
            raise InputError(f"a {name} of {value!r}: expected a number strictly between 0 and 1")
    each = math.sqrt(confidence)
    verdicts = upper_bound(bypasses, pairs, each)
    detection = share = None
    if rate is not None:
        detection = lower_bound(rate[0], rate[1], each)
        share = min(1.0, verdicts / detection) if detection > 0 else 1.0
    p_some = float(stats.binom.sf(bypasses - 1, pairs, false_rate))
    detectable = detectable_share(pairs, detection, false_rate, alpha) if detection is not None else None
    return ShareBound(bypasses, pairs, rate, confidence, each, verdicts, detection, share, false_rate, p_some,
                      alpha, detectable)


def coverage(share: float, detection: float, pairs: int, tried: int, confidence: float = 0.95, *,
             each: float | None = None) -> float:
    """The exact probability that :func:`share_bound` holds ``share`` when the detector finds bypasses at ``detection``.

    Every outcome (``k`` verdicts of ``pairs``, ``d`` right of ``tried``) is enumerated with its
    binomial probability, with no false bypass (the case that makes the bound tightest). ``each``
    sets the two bounds' own confidence instead of ``sqrt(confidence)`` (0.95: the ratio of two
    95 % bounds).
    """
    each = math.sqrt(confidence) if each is None else each
    uppers = [upper_bound(k, pairs, each) for k in range(pairs + 1)]
    lowers = [lower_bound(d, tried, each) for d in range(tried + 1)]
    pk = stats.binom.pmf(range(pairs + 1), pairs, detection * share)
    pd = stats.binom.pmf(range(tried + 1), tried, detection)
    held = 0.0
    for k, u in enumerate(uppers):
        for d, low in enumerate(lowers):
            if share <= (min(1.0, u / low) if low > 0 else 1.0):
                held += float(pk[k] * pd[d])
    return held
