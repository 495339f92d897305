"""What the replication says at its stage: one verdict a claim, with what this stage and the full study could see.

A reader opening the report asks three things of each claim: did it hold, how large is the effect,
and, if it did not hold, could this many runs have shown it, and could the study's planned counts?
So each claim gets a :class:`Verdict` (from Holm's decision over its experiment's claims, never
from a test alone), A12 with its interval, and the smallest effect detectable with power 0.8 at Holm's
strictest step (``alpha / k``), both at the sizes archived and at the sizes the study file plans.
An A12 whose whole interval lies on the other side of 0.5 is called so (``OPPOSITE``): a one-sided
test cannot reject the other way, and a reader should not take "not shown" for "no effect".
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, replace
from enum import StrEnum
from typing import Any

from analyses.replication.claims import Claims
from analyses.replication.collect import StudyRuns
from analyses.stats import (
    EquivalenceTest,
    GroupComparison,
    HolmFamily,
    detectable_a12,
    detectable_margin,
    mann_whitney_power,
)
from analyses.stats.sequential import simulate_looks


class Verdict(StrEnum):
    """A claim's verdict at a stage; its value is the text the report prints."""

    SHOWN = "shown"
    OPPOSITE = "not shown: the effect's interval lies wholly the other way"
    NOT_SHOWN = "not shown"
    UNDERPOWERED = "not shown, and this many runs could not have shown it"
    NOT_TESTED = "not yet tested"
    INTERIM = "interim look: no verdict before the planned counts"


@dataclass(frozen=True)
class ClaimReading:
    """One claim at this stage.

    Attributes:
        name: ``H1``, ``H1 smoothed``, ``H3``, ``H4``.
        question: The claim in the paper's terms.
        verdict: Its :class:`Verdict`.
        a12: A12 of the first set over the second (None when not tested).
        low: A12's 95 % interval, low end.
        high: Its high end.
        holm_p: Holm's adjusted p over its family.
        family: That family's name.
        n: The runs archived in the two sets.
        planned: The runs the study plans in the two sets.
        detectable: The smallest effect detectable with power 0.8 at ``n`` and ``level``: an A12,
            or for H4 an equivalence margin; None when none is.
        detectable_planned: The same at ``planned``.
        power_planned: The power at ``planned`` and ``level`` of the effect seen (its A12, when above
            0.5; None otherwise), or for H4 of showing equal sets equivalent within the margin.
        margin: H4's margin (None for the others).
        p_upper: H4's non-superiority half alone (set 4 not better by the margin), unadjusted.
        level: The level the detectable effects are at: Holm's strictest, ``alpha / k`` over the
            family's k tests (a test's own ``detectable`` in ``summary.json``'s claims is at alpha).
        interval: H4's TOST interval (``1 - 2 alpha``), None for the others.
        equivalent: H4's two-sided equivalence (TOST) at its level, beside the primary; None for the others.
        tost_power_planned: H4's TOST's power at ``planned`` for equal sets, simulated.
    """

    name: str
    question: str
    verdict: Verdict
    a12: float | None = None
    low: float | None = None
    high: float | None = None
    holm_p: float | None = None
    family: str = ""
    n: tuple[int, int] = (0, 0)
    planned: tuple[int, int] = (0, 0)
    detectable: float | None = None
    detectable_planned: float | None = None
    power_planned: float | None = None
    margin: float | None = None
    p_upper: float | None = None
    level: float | None = None
    interval: tuple[float, float] | None = None
    equivalent: bool | None = None
    tost_power_planned: float | None = None

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready."""
        return asdict(self)


QUESTIONS = (("H1", "h1", ("2", "1"), "does a variable body (set 2) evolve fitter walkers than a fixed one (set 1)?"),
             ("H1 smoothed", "h1_smoothed", ("2", "1"), "does it hold on the same final bests scored again "
                                             "over several starts, not only the one they were selected on?"),
             ("H3", "h3", ("2", "1t"), "does the search through the body matter beyond the body found (set 2 "
                                       "above set 1t, its bodies fixed and evolved again)?"),
             ("H4", "h4", ("4", "3"), "are mass-block bodies no easier when variable (set 4 not better than set 3 "
                                      "by a large effect)?"))


def _level(family: HolmFamily) -> float:
    return family.alpha / family.size


def _superiority(name: str, question: str, test: GroupComparison, family: HolmFamily, planned: tuple[int, int]
                 ) -> ClaimReading:
    level = _level(family)
    detectable = test.detectable_at(level)
    if family.is_rejected(test.label):
        verdict = Verdict.SHOWN
    elif test.a12.method != "degenerate" and test.a12.high < 0.5:
        verdict = Verdict.OPPOSITE
    else:
        verdict = Verdict.NOT_SHOWN if detectable is not None else Verdict.UNDERPOWERED
    return ClaimReading(name=name, question=question, verdict=verdict, a12=test.a12.estimate, low=test.a12.low,
                        high=test.a12.high, holm_p=family.adjusted_p(test.label), family=family.family, n=test.n,
                        planned=planned, level=level,
                        detectable=detectable, detectable_planned=detectable_a12(*planned, alpha=level),
                        power_planned=(mann_whitney_power(test.a12.estimate, *planned, alpha=level)
                                       if test.a12.estimate > 0.5 else None))


def _equivalence(name: str, question: str, test: EquivalenceTest, family: HolmFamily, planned: tuple[int, int]
                 ) -> ClaimReading:
    """H4: its primary, non-superiority, decides; its power at the planned counts is simulated for equal sets."""
    level = _level(family)
    detectable = detectable_margin(*test.n, alpha=level, power=test.power)
    verdict = Verdict.SHOWN if family.is_rejected(test.label) else Verdict.NOT_SHOWN
    power = {t: simulate_looks(t, (planned,), a12=0.5, alpha=level, margin=test.margin, draws=POWER_DRAWS).final
             for t in ("non-superiority", "tost")}
    return ClaimReading(name=name, question=question, verdict=verdict, a12=test.a12.estimate, low=test.a12.low,
                        high=test.a12.high, holm_p=family.adjusted_p(test.label), family=family.family, n=test.n,
                        planned=planned, level=level,
                        detectable=detectable, detectable_planned=detectable_margin(*planned, alpha=level,
                                                                                    power=test.power),
                        power_planned=power["non-superiority"], margin=test.margin, p_upper=test.p_upper,
                        interval=test.interval, equivalent=test.equivalent, tost_power_planned=power["tost"])


POWER_DRAWS = 4000
"""Simulated studies behind H4's power at the planned counts (its standard error below 0.008)."""


def _interim(reading: ClaimReading) -> ClaimReading:
    """A claim short of its planned counts: its numbers stay, its verdict goes (issue 28 section 2)."""
    if reading.verdict is Verdict.NOT_TESTED or all(a >= b for a, b in zip(reading.n, reading.planned, strict=True)):
        return reading
    return replace(reading, verdict=Verdict.INTERIM)


def read_claims(claims: Claims, runs: StudyRuns) -> tuple[ClaimReading, ...]:
    """Each of the paper's claims at this stage, in the order H1, H1 smoothed, H3, H4.

    A claim gets a verdict only when both its sets are at their planned counts; before, it is an
    interim look (:attr:`Verdict.INTERIM`) with its estimates and intervals (``docs/statistics.md``:
    a verdict at every look would err 0.16 of the time at alpha 0.05 over this study's looks).
    """
    readings = []
    for name, attribute, (first, second), question in QUESTIONS:
        test = getattr(claims, attribute)
        planned = (runs.planned.get(first, 0), runs.planned.get(second, 0))
        family = None if test is None else claims.family_of(test.label)
        if test is None or family is None or min(planned) < 2:
            readings.append(ClaimReading(name=name, question=question, verdict=Verdict.NOT_TESTED, planned=planned))
        elif isinstance(test, EquivalenceTest):
            readings.append(_interim(_equivalence(name, question, test, family, planned)))
        else:
            readings.append(_interim(_superiority(name, question, test, family, planned)))
    return tuple(readings)
