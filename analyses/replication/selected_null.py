"""The replication's knockouts against a null that matches selection, tested at run level, set 2 against set 4.

Every body-editing best-so-far improvement of every archived run (the events of
:mod:`analyses.replication.knockouts`) gets the null of :mod:`analyses.knockout.matched_null`:
random children of its parent with edits of the same kinds and sizes, kept only if they beat the
best of the generation before it, as the real child did. Each set is then tested at run level
(:mod:`analyses.knockout.run_level`): the primary test, one a variable-body set, is the Moebius
body part over every body-editing event; body-only and body-plus-control events are reported
apart, with the paper's measure (the Moebius part plus the interaction) and the control part of
the same events as a yardstick, and set 2 against set 4 (the paper's contrast: a benefit of the
body without mass blocks, none with them). Holm's correction runs over the primary tests.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from analyses.knockout.matched_null import Improvement, MatchedNull, NullEvent, NullSettings, matched_null
from analyses.knockout.null_journal import NullJournal, null_key
from analyses.knockout.run_level import RunLevelTest, compare_sets, run_level_test
from analyses.knockout.study import edits_of
from analyses.output.progress import progress_bar
from analyses.replication.collect import StudyRuns
from analyses.replication.knockouts import Knockouts
from analyses.stats import GroupComparison, HolmFamily, holm
from evolve.evaluator import Evaluator
from evolve.lineage import Lineage

NULL_FAMILY = "the knockouts against selected random children (each variable set's Moebius body part)"
TESTS = (("body", "all"), ("body", "body"), ("body", "both"), ("paper", "both"), ("control", "both"))
"""(measure, kind) of each set's tests, the primary first. On body-only events the paper's measure is
the Moebius part (no interaction) and there is no control part, so both are given on the events with both."""


@dataclass(frozen=True)
class SetNull:
    """One set's real improvements beside their selected random children.

    Attributes:
        label: The set.
        null: The matched null of its body-editing events.
        tests: Its run-level tests, in the order of :data:`TESTS` (the primary first).
    """

    label: str
    null: MatchedNull
    tests: tuple[RunLevelTest, ...]

    @property
    def primary(self) -> RunLevelTest:
        """The Moebius body part over every body-editing event."""
        return self.tests[0]


@dataclass(frozen=True)
class KnockoutNull:
    """The knockouts against the matched null, with what they cost.

    Attributes:
        settings: How the null was drawn.
        sets: One a set with body-editing events.
        contrast: Set 2 against set 4 by their runs' real-minus-null body parts (None without both).
        family: Holm's correction over the sets' primary tests (None without one).
        evaluations: Genomes asked for.
        simulated: Of those, simulated this time (the rest from the cache).
        seconds: Wall time.
    """

    settings: NullSettings
    sets: tuple[SetNull, ...]
    contrast: GroupComparison | None
    family: HolmFamily | None
    evaluations: int
    simulated: int
    seconds: float


def _improvements(runs: StudyRuns, knocked: Knockouts, label: str) -> list[tuple[Any, list[Improvement]]]:
    """The body-editing events of a set, grouped by run with each run's problem."""
    by_store = {str(r.path): r for r in runs.of(label)}
    mine = next(s for s in knocked.sets if s.label == label)
    out = []
    for store, run in by_store.items():
        events = [e for e in mine.events if e.store == store and e.knockout.morphology_edits]
        if not events:
            continue
        with Lineage(run.path) as lin:
            problem = lin.rebuild(0)
            imps = []
            for e in events:
                child, parent = lin.individual(e.individual), lin.individual(e.parent1)
                imps.append(Improvement(run=run.path.name, key=(run.seed, e.individual), parent=parent.genome,
                                        edits=tuple(edits_of(child, parent, problem.layout)),
                                        threshold=float(run.best_curve[e.generation - 1]), knockout=e.knockout))
        out.append((problem, imps))
    return out


def knockout_null(runs: StudyRuns, knocked: Knockouts, evaluator_for: Callable[[Any], Evaluator],
                  settings: NullSettings | None = None, journal: NullJournal | None = None,
                  progress: bool = False) -> KnockoutNull:
    """The matched null of every body-editing improvement, each set's run-level tests, and set 2 against set 4.

    With a ``journal``, a run's null it holds is read, not drawn, and each run drawn is appended to it.
    With ``progress``, a line of runs done, rate and ETA on stderr (a bar on a terminal).
    """
    settings = settings or NullSettings()
    t0 = time.perf_counter()
    met: dict[int, tuple[Evaluator, int]] = {}
    sets, evaluations = [], 0
    labels = {s.label for s in knocked.sets}
    groups = {plan.label: _improvements(runs, knocked, plan.label) for plan in runs.study.sets if plan.label in labels}
    held: dict[tuple[str, int], tuple[str, MatchedNull | None]] = {}  # each run's journal key and the null it holds
    for label, grouped in groups.items():
        for i, (problem, imps) in enumerate(grouped):
            key = null_key(problem, imps, settings) if journal is not None else ""
            held[label, i] = key, journal.get(key, settings) if journal is not None else None
    drawn = sum(null is None for _, null in held.values())
    if progress and journal is not None and drawn < len(held):
        print(f"matched null: {len(held) - drawn} of {len(held)} runs read from {journal.path}", file=sys.stderr)
    bar = progress_bar(drawn, "matched null", "run") if progress else None  # the runs to draw: a true rate and ETA
    asked = 0  # genomes asked by the runs drawn here
    for plan in runs.study.sets:
        if plan.label not in groups:
            continue
        grouped = groups[plan.label]
        events: list[NullEvent] = []
        spent = 0
        for i, (problem, imps) in enumerate(grouped):
            ev = evaluator_for(problem)
            met.setdefault(id(ev), (ev, ev.simulated))
            key, null = held[plan.label, i]
            if null is None:
                null = matched_null(imps, problem.layout, lambda gs, ev=ev: [x.fitness for x in ev.evaluate(gs)],
                                    settings)
                if journal is not None:
                    journal.add(key, imps[0].run, null)
                asked += null.evaluations
                if bar is not None:
                    bar.set_postfix_str(f"set {plan.label}, {asked:,} genomes asked")
                    bar.update(1)
            events += null.events
            spent += null.evaluations
        evaluations += spent
        if not events:
            continue
        whole = MatchedNull(settings=settings, events=tuple(events), evaluations=spent)
        name = f"set {plan.label}"
        tests = tuple(run_level_test(events, m, k, name=name, seed=settings.seed) for m, k in TESTS)
        sets.append(SetNull(plan.label, whole, tests))
    if bar is not None:
        bar.close()
    by = {s.label: s for s in sets}
    contrast = (compare_sets(by["2"].null.events, by["4"].null.events, ("set 2", "set 4"), seed=settings.seed)
                if "2" in by and "4" in by else None)
    primaries = [s.primary.test for s in sets if s.primary.test is not None]
    family = holm({t.label: t.p for t in primaries}, family=NULL_FAMILY) if primaries else None
    simulated = sum(ev.simulated - n for ev, n in met.values())
    return KnockoutNull(settings=settings, sets=tuple(sets), contrast=contrast, family=family,
                        evaluations=evaluations, simulated=simulated, seconds=time.perf_counter() - t0)


def _fmt(x: float | None) -> str:
    return "-" if x is None else f"{x:+.2f}"


def _spread(t: RunLevelTest) -> str:
    if not t.draw_r_rb:
        return "-"
    r, p = np.array(t.draw_r_rb), np.array(t.draw_p)
    return (f"r_rb {r.min():.2f} to {r.max():.2f} (median {np.median(r):.2f}), p {p.min():.2g} to {p.max():.2g} "
            f"over {len(r)} single draws")


def _reading(t: RunLevelTest, family: HolmFamily | None, *, verdict: bool) -> str:
    """What the primary test shows, worded by the direction of the real and null parts."""
    if t.test is None:
        return f"too few runs ({t.runs}) to test"
    harm = t.median_real is not None and t.median_real < 0
    above = t.test.r_rb.estimate > 0
    kind = ("less harmful to the parent than" if harm and above else "more harmful than" if harm else
            "more helpful than" if above else "less helpful than")
    effect = (f"r_rb = {t.test.r_rb.estimate:.2f} [{t.test.r_rb.low:.2f}, {t.test.r_rb.high:.2f}], p = "
              f"{t.test.p:.2g}" + (f", Holm p = {family.adjusted_p(t.label):.2g}" if family is not None else "")
              + f" over {t.runs} runs ({t.events} events)")
    if not verdict:
        return f"body edits {kind} selected random ones by the estimate (interim, no verdict): {effect}"
    shown = family.is_rejected(t.label) if family is not None else t.test.rejected
    if shown:
        return f"**shown**: the body edits are {kind} those of random children selected as they were: {effect}"
    return f"**not shown** that the body edits differ from those of random children selected as they were: {effect}"


def null_headline(result: KnockoutNull, *, verdict: bool) -> list[str]:
    """The headline lines of the report's first section: one a variable-body set, then set 2 against set 4."""
    lines = []
    for s in result.sets:
        t = s.primary
        y = s.tests[-1]  # the yardstick: the control part of the events with both kinds
        yardstick = ("" if y.test is None else
                     f" The yardstick beside it, the control edits of the events with both kinds against the random "
                     f"children's: r_rb = {y.test.r_rb.estimate:.2f}, p = {y.test.p:.2g} over {y.runs} runs.")
        lines.append(f"- **Knockouts, set {s.label}** (against random children of the same parent that, like the "
                     f"real ones, beat the previous best; up to {result.settings.draws} kept an event): "
                     f"{_reading(t, result.family, verdict=verdict)}. Median Moebius body part: real "
                     f"{_fmt(t.median_real)} ul, selected random {_fmt(t.median_null)} ul.{yardstick}")
    c = result.contrast
    if c is not None:
        lines.append(f"- **Knockouts, set 2 against set 4** (the paper: a benefit of the body without mass blocks, "
                     f"none with them; two-sided, outside the family): A12 = {c.a12.estimate:.2f} [{c.a12.low:.2f}, "
                     f"{c.a12.high:.2f}], p = {c.p:.2g} over the runs' real-minus-random body parts.")
    return lines


def null_section(result: KnockoutNull) -> list[str]:
    """The report's section on the matched null: every test by set, kind and measure, with its spread."""
    lines = ["## Knockouts against selected random children", "",
             "Each body-editing improvement's parent given random edits of the same kinds and sizes (distinct "
             "loci of each kind, fresh uniform genes), kept only if the child beats the best of the generation "
             f"before the real one, as the real child did: up to {result.settings.draws} kept of at most "
             f"{result.settings.max_tries} tried an event ({sum(s.null.short for s in result.sets)} of "
             f"{sum(len(s.null.events) for s in result.sets)} events kept fewer). Tests are at run level: each "
             "run's events averaged, real and random apart, "
             "then a two-sided Wilcoxon signed-rank over runs; the spread is the same test with one draw an event "
             "in place of the mean. The paper's measure (child minus child with its body edits undone) is the "
             "Moebius body part plus the morphology x control interaction; on body-only events they are equal. "
             "The control part of the same events is the yardstick: selection favours every kind of edit it "
             f"keeps. {result.evaluations:,} genomes evaluated ({result.simulated:,} simulated), "
             f"{result.seconds / 60:.0f} min.", "",
             "| set | measure | events | runs | median real (ul) | median selected random (ul) | mean percentile "
             "of the real among its random | run-level r_rb [95 %] | p | spread over single draws |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    names = {("body", "all"): "Moebius body part, every body-editing event (primary)",
             ("body", "body"): "Moebius body part, body edits only", ("body", "both"): "Moebius body part, "
             "body and control edits", ("paper", "both"): "paper's measure, body and control edits",
             ("control", "both"): "control part (yardstick), body and control edits"}
    for s in result.sets:
        for t in s.tests:
            r = t.test
            lines.append(f"| {s.label} | {names[(t.measure, t.kind)]} | {t.events} | {t.runs} | {_fmt(t.median_real)} "
                         f"| {_fmt(t.median_null)} | {'-' if t.mean_percentile is None else f'{t.mean_percentile:.2f}'}"
                         f" | {'-' if r is None else f'{r.r_rb.estimate:.2f} [{r.r_rb.low:.2f}, {r.r_rb.high:.2f}]'}"
                         f" | {'-' if r is None else f'{r.p:.2g}'} | {_spread(t)} |")
    return [*lines, ""]
