"""A two-group comparison as every report gives it: the Mann-Whitney test, A12 and what it could see.

The test is scipy's Mann-Whitney U (one- or two-sided), exact where :mod:`analyses.stats.exactness`
says; beside it the effect it tests, A12 with its bootstrap interval, the group sizes, the smallest p
the test could have given at those sizes, and the smallest A12 it detects with power 0.8 at them
(:mod:`analyses.stats.power`), which is what a non-rejection means: not "no effect" but "no effect
this large".
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict, dataclass
from math import comb
from typing import Any

import numpy as np
from scipy import stats

from analyses.stats import validate
from analyses.stats.effect_size import EffectSize
from analyses.stats.exactness import mann_whitney_method, scipy_method
from analyses.stats.power import POWER, detectable_a12, mann_whitney_smallest_p
from analyses.stats.vargha_delaney import a12_effect

RELATION = {"greater": ">", "less": "<", "two-sided": "vs"}


@dataclass(frozen=True)
class GroupComparison:
    """A Mann-Whitney test of the first group against the second, with its effect and its power.

    Attributes:
        label: What was tested, ``set 2 > set 1`` (``<`` for ``less``, ``vs`` for two-sided); the key
            of this test in a Holm family.
        names: The two groups' names, first then second.
        alternative: scipy's alternative, for the first group against the second.
        n: The sizes of the two groups.
        medians: The two groups' medians.
        u: Mann-Whitney U of the first group (so ``a12.estimate == u / (n[0] * n[1])``).
        p: The test's p.
        method: How p was computed: ``exact``, ``permutation`` (every split, given ties) or ``asymptotic``.
        alpha: The level the test is judged at.
        rejected: ``p <= alpha``.
        a12: A12 of the first group over the second, with its interval.
        smallest_p: The smallest p the test can give at these sizes (untied data).
        power: The power at which ``detectable`` is stated (0.8).
        detectable: The smallest A12 detected with that power at these sizes and alpha (below 0.5 for
            ``less``), or None when no sample of these sizes can reach alpha.
    """

    label: str
    names: tuple[str, str]
    alternative: str
    n: tuple[int, int]
    medians: tuple[float, float]
    u: float
    p: float
    method: str
    alpha: float
    rejected: bool
    a12: EffectSize
    smallest_p: float
    power: float
    detectable: float | None

    def detectable_at(self, alpha: float) -> float | None:
        """The smallest detectable A12 at another level (a family's Bonferroni step ``alpha / k``)."""
        return detectable_a12(*self.n, alpha=alpha, alternative=self.alternative, power=self.power)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready."""
        return asdict(self)


def compare_groups(x: Sequence[float] | np.ndarray, y: Sequence[float] | np.ndarray, *,
                   names: Sequence[str] = ("x", "y"), alternative: str = "greater", alpha: float = 0.05,
                   confidence: float = 0.95, seed: int = 0, label: str | None = None) -> GroupComparison:
    """Test whether ``x`` is stochastically greater (or less, or other) than ``y``, with A12 and power.

    Args:
        x: The first group (final bests of set 2, say).
        y: The second group.
        names: Their names, used in the label.
        alternative: ``greater`` (x above y), ``less`` or ``two-sided``.
        alpha: Level of the test.
        confidence: Level of A12's interval.
        seed: Seed of the bootstrap.
        label: What was tested, when not ``"<x name> > <y name>"``.

    Raises:
        InputError: Fewer than 2 values in a group, a non-finite value, alpha or confidence outside
            (0, 1), an unknown alternative, or not two names.
    """
    first, second = validate.names(names)
    xs, ys = validate.sample(x, f"group {first!r}"), validate.sample(y, f"group {second!r}")
    alt, level = validate.alternative(alternative), validate.probability(alpha, "alpha")
    method = mann_whitney_method(xs, ys)
    test = stats.mannwhitneyu(xs, ys, alternative=alt, method=scipy_method(method, comb(len(xs) + len(ys), len(xs))))
    p = float(test.pvalue)
    return GroupComparison(
        label=label or f"{first} {RELATION[alt]} {second}", names=(first, second), alternative=alt,
        n=(len(xs), len(ys)), medians=(float(np.median(xs)), float(np.median(ys))), u=float(test.statistic), p=p,
        method=method, alpha=level, rejected=p <= level, a12=a12_effect(xs, ys, confidence=confidence, seed=seed),
        smallest_p=mann_whitney_smallest_p(len(xs), len(ys), alternative=alt), power=POWER,
        detectable=detectable_a12(len(xs), len(ys), alpha=level, alternative=alt))
