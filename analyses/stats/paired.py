"""A paired comparison: the Wilcoxon signed-rank test, its effect size, and what it could see.

Pairs are (after, before) values of one event each, a child and its parent say; the test is of the
differences ``after - before``, zero differences dropped (Wilcoxon's own rule, scipy's default),
exact where :mod:`analyses.stats.exactness` says.

The effect size is the matched-pairs rank-biserial correlation (Kerby 2014), chosen because it is
the signed-rank statistic itself rescaled: ``r = (W+ - W-) / (W+ + W-)``, the sums of the ranks of
the positive and the negative |differences|, so it is 0 when the test sees nothing, 1 when every
pair rose, and ``(1 + r) / 2`` is the share of Walsh averages ``(d_i + d_j) / 2`` (i <= j) above 0,
the paired counterpart of A12. Its interval is the BCa bootstrap over pairs.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
from scipy import stats

from analyses.stats import validate
from analyses.stats.effect_size import EffectSize, bootstrap_effect
from analyses.stats.exactness import scipy_method, wilcoxon_method
from analyses.stats.power import POWER, detectable_rank_biserial, wilcoxon_smallest_p
from analyses.stats.two_groups import RELATION
from landscape.errors import InputError


def _rank_biserial(d: np.ndarray, axis: int = -1) -> np.ndarray:
    """(W+ - W-) / (W+ + W-) along ``axis``, zeros dropped (0 when every difference is 0)."""
    d = np.moveaxis(d, axis, -1)
    ranks = stats.rankdata(np.where(d == 0, np.nan, np.abs(d)), axis=-1, nan_policy="omit")
    ranks = np.nan_to_num(ranks)
    signed = np.sum(np.sign(d) * ranks, axis=-1)
    total = np.sum(ranks, axis=-1)
    return np.divide(signed, total, out=np.zeros_like(signed, dtype=float), where=total > 0)


def rank_biserial(after: Sequence[float] | np.ndarray, before: Sequence[float] | np.ndarray) -> float:
    """The matched-pairs rank-biserial correlation of ``after - before``.

    Raises:
        InputError: Fewer than 2 pairs, unequal lengths, or a non-finite value.
    """
    return float(_rank_biserial(_differences(after, before)))


def _differences(after: Sequence[float] | np.ndarray, before: Sequence[float] | np.ndarray) -> np.ndarray:
    a, b = validate.sample(after, "after"), validate.sample(before, "before")
    if len(a) != len(b):
        raise InputError(f"pairs need as many 'after' as 'before' values, not {len(a)} and {len(b)}")
    return a - b


@dataclass(frozen=True)
class PairedComparison:
    """A Wilcoxon signed-rank test of after minus before, with its effect and its power.

    Attributes:
        label: What was tested, ``child > parent``; the key of this test in a Holm family.
        names: The names of the after and the before values.
        alternative: scipy's alternative, for after against before.
        pairs: The number of pairs.
        nonzero: Pairs whose difference is not 0 (the ones the test ranks).
        median_difference: Median of after minus before.
        w_plus: Sum of the ranks of the positive differences.
        p: The test's p.
        method: ``exact``, ``permutation`` (every sign pattern, given ties or zeros) or ``asymptotic``.
        alpha: The level the test is judged at.
        rejected: ``p <= alpha``.
        r_rb: The matched-pairs rank-biserial correlation, with its interval.
        smallest_p: The smallest p the test can give at this many nonzero pairs.
        power: The power at which ``detectable`` is stated (0.8).
        detectable: The smallest r_rb detected with that power at these pairs and alpha (negative for
            ``less``), or None when no set of this many pairs can reach alpha.
    """

    label: str
    names: tuple[str, str]
    alternative: str
    pairs: int
    nonzero: int
    median_difference: float
    w_plus: float
    p: float
    method: str
    alpha: float
    rejected: bool
    r_rb: EffectSize
    smallest_p: float
    power: float
    detectable: float | None

    def detectable_at(self, alpha: float) -> float | None:
        """The smallest detectable r_rb at another level (a family's Bonferroni step ``alpha / k``)."""
        return (detectable_rank_biserial(self.nonzero, alpha=alpha, alternative=self.alternative, power=self.power)
                if self.nonzero >= 2 else None)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready."""
        return asdict(self)


def compare_pairs(after: Sequence[float] | np.ndarray, before: Sequence[float] | np.ndarray, *,
                  names: Sequence[str] = ("after", "before"), alternative: str = "greater", alpha: float = 0.05,
                  confidence: float = 0.95, seed: int = 0, label: str | None = None) -> PairedComparison:
    """Test whether ``after`` rises above ``before`` pair by pair, with r_rb and power.

    Args:
        after: The later (or treated) value of each pair.
        before: The earlier value of each pair, in the same order.
        names: Their names, used in the label.
        alternative: ``greater`` (after above before), ``less`` or ``two-sided``.
        alpha: Level of the test.
        confidence: Level of the effect's interval.
        seed: Seed of the bootstrap.
        label: What was tested, when not ``"<after> > <before> (paired)"``.

    Raises:
        InputError: Fewer than 2 pairs, unequal lengths, a non-finite value, alpha or confidence outside
            (0, 1), an unknown alternative, or not two names.
    """
    first, second = validate.names(names)
    d = _differences(after, before)
    alt, level = validate.alternative(alternative), validate.probability(alpha, "alpha")
    level_ci = validate.probability(confidence, "confidence")
    nonzero = d[d != 0]
    ranks = stats.rankdata(np.abs(nonzero))
    w_plus = float(ranks[nonzero > 0].sum())
    if len(nonzero) == 0:  # every pair equal: nothing to rank, no evidence of a change
        p, method = 1.0, "exact"
    else:
        method = wilcoxon_method(nonzero)
        p = float(stats.wilcoxon(nonzero, alternative=alt,
                                 method=scipy_method(method, 2 ** len(nonzero))).pvalue)
    detectable = (detectable_rank_biserial(len(nonzero), alpha=level, alternative=alt)
                  if len(nonzero) >= 2 else None)
    return PairedComparison(
        label=label or f"{first} {RELATION[alt]} {second} (paired)", names=(first, second), alternative=alt,
        pairs=len(d), nonzero=len(nonzero), median_difference=float(np.median(d)), w_plus=w_plus, p=p,
        method=method, alpha=level, rejected=p <= level,
        r_rb=bootstrap_effect("r_rb", (d,), _rank_biserial, confidence=level_ci, seed=seed),
        smallest_p=wilcoxon_smallest_p(len(nonzero), alternative=alt) if len(nonzero) >= 2 else 1.0,
        power=POWER, detectable=detectable)
