"""An equivalence test: two one-sided tests (TOST) that A12 lies within a margin of 0.5.

A claim such as "set 4 does no better than set 3" cannot rest on a test that fails to reject: a
test too weak to see anything fails to reject too. TOST turns it round: its null hypothesis is
that the groups differ by at least the margin, ``A12 <= 0.5 - margin`` or ``A12 >= 0.5 + margin``,
and rejecting both (``p = max(p_lower, p_upper) <= alpha``) shows they differ by less; so does the
``1 - 2 alpha`` interval lying inside ``(0.5 - margin, 0.5 + margin)``. The upper test alone is
the one-sided "no better than" (non-superiority) test; both are reported.

The margin is in A12 units, not a shift of the medians, because A12 has no units: a margin in
fitness (ul) would change meaning with the physics and the run set, while ``|A12 - 0.5| < 0.21`` says
the same thing everywhere, "neither set beats the other by a large effect" (Vargha and Delaney's
large effect, 0.71, the effect set 2 over set 1 is tested for). Each one-sided test is the
Brunner-Munzel test of A12 against a shifted null, from statsmodels (``rank_compare_2indep``, t with
Welch-Satterthwaite degrees of freedom), valid with ties and unequal spreads.

Such a test needs many runs: with the groups truly equal, the margin it shows with power 0.8 is
about ``se * (t_{1 - alpha} + z_{0.9})`` where ``se = sqrt((m + n + 1) / (12 m n))`` is A12's null
standard error (0.40 at 10 runs a group, 0.27 at 20, 0.22 at 30); ``detectable_margin`` gives it.
When the data have no spread to estimate (every x above every y, or every value tied) the
Brunner-Munzel variance is 0 and the test is undefined; then p is 1 (nothing shown).
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
from scipy import stats
from statsmodels.stats.nonparametric import rank_compare_2indep

from analyses.stats import validate
from analyses.stats.effect_size import EffectSize
from analyses.stats.power import POWER
from analyses.stats.vargha_delaney import a12_effect
from landscape.errors import InputError

MARGIN = 0.21
PRIMARIES = ("equivalence", "non-superiority")


@dataclass(frozen=True)
class EquivalenceTest:
    """Two one-sided tests that A12 of the first group over the second lies within ``margin`` of 0.5.

    Attributes:
        label: What was tested, ``set 4 ~ set 3``; the key of this test in a Holm family.
        names: The two groups' names.
        n: Their sizes.
        margin: Equivalence means ``0.5 - margin < A12 < 0.5 + margin``.
        alpha: Level of each one-sided test.
        p_lower: p of the test against ``A12 <= 0.5 - margin``.
        p_upper: p of the test against ``A12 >= 0.5 + margin`` (alone, the non-superiority test).
        p: ``max(p_lower, p_upper)``, the TOST p.
        equivalent: ``p <= alpha``: the groups differ by less than the margin.
        interval: The Brunner-Munzel ``1 - 2 alpha`` interval of A12 that the decision matches
            (None when the data have no spread).
        a12: A12 with its 95 % bootstrap interval, as every comparison reports it.
        smallest_margin: The smallest margin these data show equivalence within (the interval's
            farther end from 0.5; None when the data have no spread).
        power: The power at which ``detectable_margin`` is stated (0.8).
        detectable_margin: The smallest margin the test shows with that power when the groups are
            equal, at these sizes and alpha (normal approximation; the tests check it by simulation);
            None when even a margin of 0.5 is out of reach.
        primary: The claim the test stands for, declared before the data: ``equivalence`` (both
            halves, ``p``) or ``non-superiority`` (the first group not above the second by the margin,
            ``p_upper`` alone); a Holm family takes :attr:`primary_p`.
    """

    label: str
    names: tuple[str, str]
    n: tuple[int, int]
    margin: float
    alpha: float
    p_lower: float
    p_upper: float
    p: float
    equivalent: bool
    interval: tuple[float, float] | None
    a12: EffectSize
    smallest_margin: float | None
    power: float
    detectable_margin: float | None
    primary: str = "equivalence"

    @property
    def primary_p(self) -> float:
        """The p of the declared primary claim: the TOST's ``p``, or ``p_upper`` for non-superiority."""
        return self.p_upper if self.primary == "non-superiority" else self.p

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready."""
        return asdict(self)


def detectable_margin(m: int, n: int, *, alpha: float = 0.05, power: float = POWER) -> float | None:
    """The margin a TOST of m against n values shows with probability ``power`` when the groups are equal.

    A normal approximation: A12's null standard error times ``t_{1 - alpha} + z_{(1 + power) / 2}``,
    the t on Welch's degrees of freedom for equal groups (``m + n - 2``). None when it is 0.5 or more
    (no margin A12 allows).
    """
    want = validate.probability(power, "power")
    se, t = _null_se_and_t(m, n, alpha)
    width = float(se * (t + stats.norm.ppf((1 + want) / 2)))
    return width if width < 0.5 else None


def equivalence_power(m: int, n: int, margin: float, *, alpha: float = 0.05) -> float:
    """The probability that a TOST of m against n values shows equal groups equivalent within ``margin``.

    :func:`detectable_margin` solved for the power (the same normal approximation); 0 when out of reach.
    """
    width = validate.probability(margin, "margin", high=0.5)
    se, t = _null_se_and_t(m, n, alpha)
    return max(0.0, float(2.0 * stats.norm.cdf(width / se - t) - 1.0))


def _null_se_and_t(m: int, n: int, alpha: float) -> tuple[float, float]:
    """A12's standard error for equal groups of m and n, and ``t_{1 - alpha}`` on ``m + n - 2`` degrees."""
    level = validate.probability(alpha, "alpha", high=0.5)
    return float(np.sqrt((m + n + 1) / (12.0 * m * n))), float(stats.t.ppf(1 - level, m + n - 2))


def equivalence_test(x: Sequence[float] | np.ndarray, y: Sequence[float] | np.ndarray, *, margin: float = MARGIN,
                     alpha: float = 0.05, names: Sequence[str] = ("x", "y"), seed: int = 0,
                     label: str | None = None, primary: str = "equivalence") -> EquivalenceTest:
    """Test whether A12 of ``x`` over ``y`` lies within ``margin`` of 0.5 (TOST, Brunner-Munzel).

    Args:
        x: The first group (final bests of set 4, say).
        y: The second group.
        margin: Half-width of the equivalence region in A12 units, in (0, 0.5).
        alpha: Level of each one-sided test, in (0, 0.5).
        names: The groups' names, used in the label.
        seed: Seed of A12's bootstrap.
        label: What was tested, when not ``"<x name> ~ <y name>"``.
        primary: ``equivalence`` or ``non-superiority``: which p a Holm family takes
            (:attr:`EquivalenceTest.primary_p`).

    Raises:
        InputError: Fewer than 2 values in a group, a non-finite value, a margin or alpha outside
            (0, 0.5), not two names, or another primary.
    """
    if primary not in PRIMARIES:
        raise InputError(f"primary must be one of {', '.join(PRIMARIES)}, not {primary!r}")
    first, second = validate.names(names)
    xs, ys = validate.sample(x, f"group {first!r}"), validate.sample(y, f"group {second!r}")
    width = validate.probability(margin, "margin (in A12 units)", high=0.5)
    level = validate.probability(alpha, "alpha (of each one-sided test)", high=0.5)
    with warnings.catch_warnings():  # statsmodels divides by a zero variance on data without spread
        warnings.simplefilter("ignore", category=RuntimeWarning)
        compared = rank_compare_2indep(xs, ys)
        tost = compared.tost_prob_superior(0.5 - width, 0.5 + width)
        low, high = (float(v) for v in compared.conf_int(alpha=2 * level))
    p_lower, p_upper = float(tost.results_larger.pvalue), float(tost.results_smaller.pvalue)
    spread = np.isfinite(low) and np.isfinite(high) and np.isfinite(p_lower) and np.isfinite(p_upper)
    if not spread:
        p_lower = p_upper = 1.0
    p = max(p_lower, p_upper)
    return EquivalenceTest(
        label=label or f"{first} ~ {second}", names=(first, second), n=(len(xs), len(ys)), margin=width,
        alpha=level, p_lower=p_lower, p_upper=p_upper, p=p, equivalent=p <= level,
        interval=(low, high) if spread else None, a12=a12_effect(xs, ys, seed=seed),
        smallest_margin=max(0.5 - low, high - 0.5) if spread else None, power=POWER,
        detectable_margin=detectable_margin(len(xs), len(ys), alpha=level), primary=primary)
