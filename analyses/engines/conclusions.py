"""Each conclusion's reading on one engine, from what that engine's study measured.

* **H1**: set 2 above set 1 on the final bests, one-sided exact Mann-Whitney, A12 with its interval
  (:func:`analyses.stats.compare_groups`, as :mod:`analyses.replication.claims` tests it), and the
  A12 detectable with power 0.8 at the counts read and at the planned ones
  (:func:`analyses.stats.power.detectable_a12`). Each conclusion is tested at ``alpha`` alone: the
  report asks each of two engines, it claims no family, and a part left out does not move another
  part's verdict (the replication's own H1 is Holm-adjusted over its three claims; see its report).
* **Knockouts**: the Moebius body part of every body-editing improvement against its selection-matched
  null, run means, two-sided Wilcoxon (the replication's primary); it holds when it rejects with the
  body edits above the null (r_rb > 0).
* **Chaos**: smoothing over K starts tempers the chaos (:mod:`analyses.engines.chaos`).
* **Bypass**: some pairs hold a bypass: more bypass verdicts than the detector's false rate gives
  (:class:`analyses.bypass.share.ShareBound`), on the same number of pairs on both engines.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from analyses.bypass.run_set_test import RunSetVerdict
from analyses.engines.chaos import StudyChaos
from analyses.engines.verdict import EngineReading, not_tested
from analyses.replication.collect import StudyRuns
from analyses.replication.selected_null import KnockoutNull
from analyses.stats import compare_groups, detectable_a12
from analyses.stats.paired import PairedComparison

H1_QUESTION = ("H1: does a variable body (set 2) evolve fitter final bests than a fixed one (set 1)? One-sided "
               "exact Mann-Whitney, A12 of set 2 over set 1")
KNOCKOUT_QUESTION = ("Knockouts: do the body edits of set 2's improvements carry more than those of random children "
                     "of the same parent kept for beating the previous best? Moebius body part, run means, "
                     "two-sided Wilcoxon, r_rb")
CHAOS_QUESTION = ("Smoothed chaos: does scoring over K starts temper the chaos of the final bests (single-start "
                  "spread under Gaussian steps of 1e-4 above the smoothed one)? One-sided Wilcoxon over the bests, "
                  "r_rb")
BYPASS_QUESTION = ("Bypass: do some of set 2's pairs (parent and child of body-editing improvements) hold a bypass "
                   "(more bypass verdicts than the detector's false rate gives)? One-sided binomial; the share of "
                   "verdicts, at most the share bounded at joint 95 %")


def _counts(runs: StudyRuns, labels: tuple[str, ...]) -> dict[str, tuple[Any, ...]]:
    """The sets read, their runs and their planned runs, as a reading's fields."""
    return {"sets": labels, "n": tuple(len(runs.of(x)) for x in labels),
            "planned": tuple(runs.planned[x] for x in labels)}


def h1_reading(engine: str, runs: StudyRuns, labels: tuple[str, str] | None, *, alpha: float = 0.05,
               seed: int = 0) -> EngineReading:
    """H1 on one study (``labels``: its sets of run sets 2 and 1; None when the studies do not share both)."""
    if labels is None:
        return not_tested(engine, "A12", "the studies do not share run sets 1 and 2")
    counts = _counts(runs, labels)
    n, planned = counts["n"], counts["planned"]
    if min(n) < 2:
        return not_tested(engine, "A12", "sets 1 and 2 need 2 archived runs each", **counts)
    t = compare_groups(runs.fitness(labels[0]), runs.fitness(labels[1]), names=("set 2", "set 1"), alpha=alpha,
                       seed=seed)
    later = detectable_a12(*planned, alpha=alpha)
    other = ("; its interval lies wholly the other way (set 2 below set 1)" if t.a12.method != "degenerate"
             and t.a12.high < 0.5 else "")
    now = "none" if t.detectable is None else f"{t.detectable:.2f}"
    note = (f"medians {t.medians[0]:.2f} and {t.medians[1]:.2f} ul; detectable A12 (power 0.8, "
            f"alpha {alpha:g}): {now} at these counts, "
            + ("none" if later is None else f"{later:.2f}") + f" at the planned {planned[0]}/{planned[1]}{other}")
    return EngineReading(engine=engine, statistic="A12", estimate=t.a12.estimate, low=t.a12.low, high=t.a12.high,
                         p=t.p, **counts, holds=bool(t.rejected), note=note)


def _detectable(test: PairedComparison, alpha: float, unit: str) -> str:
    """The smallest r_rb the test detects with power 0.8 at its pairs and ``alpha``, for beside a non-rejection."""
    d = test.detectable_at(alpha)
    return (f"; detectable |r_rb| (power {test.power:g}, alpha {alpha:g}): " +
            (f"none at {test.nonzero} {unit}" if d is None else f"{abs(d):.2f} at these {test.nonzero} {unit}"))


def knockout_reading(engine: str, runs: StudyRuns, label: str | None, null: KnockoutNull | None, *,
                     alpha: float = 0.05) -> EngineReading:
    """The matched-null knockout test of the body set ``label`` (None: not asked for, or no body set)."""
    if label is None:
        return not_tested(engine, "r_rb", "the studies share no set that evolves the body")
    counts = _counts(runs, (label,))
    if null is None:
        return not_tested(engine, "r_rb", "not asked for (--knockouts)", **counts)
    mine = next((s for s in null.sets if s.label == label), None)
    if mine is None or mine.primary.test is None:
        return not_tested(engine, "r_rb", f"fewer than 2 runs of set {label} with a body-editing improvement that "
                          "kept a random child", **counts)
    t, test = mine.primary, mine.primary.test
    rejected = test.p <= alpha
    direction = "" if not rejected or test.r_rb.estimate > 0 else "; rejected the other way (body edits below)"
    note = (f"{t.events} events over {t.runs} runs, {mine.null.short} kept fewer than {null.settings.draws} random "
            f"children; median body part real {t.median_real:+.2f}, selected random {t.median_null:+.2f} ul"
            f"{direction}{'' if rejected else _detectable(test, alpha, 'runs')}")
    return EngineReading(engine=engine, statistic="r_rb", estimate=test.r_rb.estimate, low=test.r_rb.low,
                         high=test.r_rb.high, p=test.p, **counts,
                         holds=bool(rejected and test.r_rb.estimate > 0), note=note)


def chaos_reading(engine: str, runs: StudyRuns, labels: tuple[str, ...], chaos: StudyChaos | None, *,
                  alpha: float = 0.05) -> EngineReading:
    """Smoothing tempers the chaos, over the final bests of ``labels``."""
    counts = _counts(runs, labels)
    if chaos is None:
        return not_tested(engine, "r_rb", "not asked for (--chaos)", **counts)
    if chaos.test is None:
        return not_tested(engine, "r_rb", "fewer than 2 final bests", **counts)
    t = chaos.test
    raw = np.median([b.gaussian[0] for b in chaos.bests])
    smooth = np.median([b.gaussian[1] for b in chaos.bests])
    rejected = t.p <= alpha
    note = (f"{len(chaos.bests)} final bests; median Gaussian spread {raw:.3f} ul at 1 start, {smooth:.3f} at "
            f"{chaos.settings.starts}{'' if rejected else _detectable(t, alpha, 'final bests')}")
    return EngineReading(engine=engine, statistic="r_rb", estimate=t.r_rb.estimate, low=t.r_rb.low,
                         high=t.r_rb.high, p=t.p, **counts, holds=bool(rejected), note=note)


def bypass_reading(engine: str, runs: StudyRuns, label: str | None, verdict: RunSetVerdict | None, why: str
                   ) -> EngineReading:
    """The share of bypass verdicts of the body set ``label`` (``why``: why there is no verdict)."""
    if label is None:
        return not_tested(engine, "share of bypass verdicts", "the studies share no set that evolves the body")
    counts = _counts(runs, (label,))
    if verdict is None:
        return not_tested(engine, "share of bypass verdicts", why, **counts)
    b = verdict.bound
    upper = "no bound (no detection rate measured)" if b.share_upper is None else (
        f"at most {b.share_upper:.2f} of such pairs hold one (joint {b.confidence:.0%})")
    note = (f"{b.bypasses} of {b.pairs} pairs at {verdict.plan.budget:,} evaluations a path; {upper}; detectable "
            + ("share: none" if b.detectable is None else f"share {b.detectable:.2f}"))
    return EngineReading(engine=engine, statistic="share of bypass verdicts", estimate=b.bypasses / b.pairs,
                         low=None, high=b.share_upper, p=b.p_some, **counts, holds=bool(b.shown),
                         note=note)
