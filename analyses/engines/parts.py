"""The parts of the engine report that simulate, one study at a time: walkers, knockouts, chaos, bypasses.

Each reuses the replication's or the bench's own code, on the study's runs of the shared run sets
only (:func:`restrict`): the slip rule (:func:`analyses.replication.scale.slip_walkers`), the
knockouts against the selection-matched null (:func:`analyses.replication.knockouts.knockout_runs`,
:func:`analyses.replication.selected_null.knockout_null`), the chaos (:mod:`analyses.engines.chaos`)
and the run-set bypass test (:mod:`analyses.bypass.run_set_test`). Evaluations go through one
shared cache, so a second run of the command simulates nothing it already did.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

from analyses.bypass.journal import Journal
from analyses.bypass.run_set_plan import BypassTestPlan, BypassTestSettings, plan_bypass_test
from analyses.bypass.run_set_test import RunSetVerdict, journaled, run_bypass_test
from analyses.knockout.matched_null import NullSettings
from analyses.knockout.null_journal import NullJournal
from analyses.output.progress import progress_bar
from analyses.replication.collect import StudyRuns
from analyses.replication.knockouts import Knockouts, knockout_runs
from analyses.replication.scale import slip_walkers
from analyses.replication.selected_null import KnockoutNull, knockout_null
from evolve.cache import EvaluationCache
from evolve.evaluator import Evaluators
from evolve.executors import Where
from landscape.errors import InputError
from landscape.registry import rebuild


def restrict(runs: StudyRuns, labels: Sequence[str]) -> StudyRuns:
    """The study's runs of these sets only (the others are not the other engine's to answer)."""
    return replace(runs, runs=tuple(r for r in runs.runs if r.label in labels))


def has_body(runs: StudyRuns, label: str) -> bool:
    """Whether the set evolves the body (a run set with morphological loci)."""
    mine = runs.of(label)
    return bool(mine) and rebuild(mine[0].problem).layout.morphology_loci.size > 0


def walker_counts(runs: StudyRuns, labels: Sequence[str]) -> dict[str, tuple[int, int, int]]:
    """Per set: (runs, real walkers under the old rule, those that also pass the slip rule); 2 simulations a walker."""
    mine = restrict(runs, labels)
    slips = slip_walkers(mine)
    return {x: (len(mine.of(x)), sum(r.walker for r in mine.of(x)), slips.get(x, 0)) for x in labels}


def knockouts(runs: StudyRuns, labels: Sequence[str], null: NullSettings, cache: EvaluationCache,
              where: Where | None, journal: str | Path | None = None) -> tuple[Knockouts, KnockoutNull]:
    """Every improvement of the body sets knocked out, and its selection-matched null (the replication's code).

    With ``journal``, each run's null is read from that null journal or appended to it.
    """
    mine = restrict(runs, [x for x in labels if has_body(runs, x)])
    with Evaluators(cache, where=where) as evaluator_for:
        knocked = knockout_runs(mine, evaluator_for)
        return knocked, knockout_null(mine, knocked, evaluator_for, null,
                                      NullJournal(journal) if journal is not None else None, progress=True)


def bypass_plans(runs: tuple[StudyRuns, StudyRuns], labels: tuple[str, str], pairs: int, where: Where | None, *,
                 starts: int = 1, measure_starts: int | None = None, alpha: float = 0.05
                 ) -> tuple[BypassTestPlan, BypassTestPlan] | None:
    """Each study's bypass plan for one body set, at the validated budget, cut to the same number of pairs.

    Pairs are parent and child of body-editing best-so-far improvements (what a bypass is about), taken run by
    run in turns, as ``test-bypass`` takes them; ``None`` when either study has none.
    """
    settings = BypassTestSettings(improvements=pairs, finals=0, starts=starts, measure_starts=measure_starts,
                                  alpha=alpha)
    plans = []
    for got, label in zip(runs, labels, strict=True):
        stores = [str(r.path) for r in got.of(label)]
        if not stores:
            return None
        try:
            plans.append(plan_bypass_test(stores, settings, where=where, timed=False))
        except InputError as exc:  # "no pair to test" is an answer here ("not tested"), not an error
            if "no pair to test" in str(exc):
                return None
            raise
    m = min(len(p.run_sets[0].pairs) for p in plans)
    if m == 0:
        return None
    first, second = (replace(p, run_sets=(replace(p.run_sets[0], pairs=p.run_sets[0].pairs[:m]),)) for p in plans)
    return first, second


def bypass_evaluations(plan: BypassTestPlan) -> int:
    """Evaluations the plan's pairs take (search and profile, every replicate)."""
    return sum(len(p.pairs) * sum(p.per_pair) for p in plan.run_sets)


def bypass_verdict(plan: BypassTestPlan, cache: EvaluationCache, where: Where | None,
                   journal: Journal | None = None, *, progress: bool = False) -> RunSetVerdict:
    """The run set's verdict on the plan's pairs (``test-bypass``'s own; each pair read from ``journal`` or added).

    The engine report draws no pair, so a journal line serves without its figure's paths: a copy of
    ``test-bypass``'s journal gives its pairs to the pybullet side unsearched (docs/engine-robustness.md).
    With ``progress``, a line of pairs done, rate and ETA on stderr (a bar on a terminal): a pair
    on the smoothed biped takes a quarter of an hour.
    """
    bar = None
    if progress:
        held = journaled(plan, journal, figures=False) if journal is not None else 0
        name = plan.run_sets[0].run_set.name
        bar = progress_bar(sum(len(p.pairs) for p in plan.run_sets), f"bypass ({name})", "pair", initial=held)

    def step(what: str, finished: int) -> None:
        if bar is not None:
            bar.set_description(what[:100])
            bar.update(finished)

    try:
        (verdict,) = run_bypass_test(plan, where=where, cache=cache, journal=journal, figures=False,
                                     progress=step).verdicts
    finally:
        if bar is not None:
            bar.close()
    return verdict


def describe_pairs(plan: BypassTestPlan) -> dict[str, Any]:
    """The plan's budget, replicates, detection rate and pairs, for the report."""
    p = plan.run_sets[0]
    return {"budget": p.budget, "replicates": plan.settings.replicates, "search": plan.settings.search,
            "rate": None if p.rate is None else list(p.rate), "pairs": len(p.pairs)}
