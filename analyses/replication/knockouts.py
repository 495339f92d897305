"""Knockouts over every run: each best-so-far improvement decomposed, against random edits of its kind.

The paper's Fig. 5 reads one improvement: undo the child's body edits and see how much of the gain
goes. Over every run, each best-so-far improvement (kept whole in the archives, with its parent
and edits) is decomposed by :func:`analyses.knockout.study.knockout_events`, and each one that edits
the body is matched with a null event: the same parent given random edits of the same kinds and
sizes (each a fresh uniform gene at loci drawn from the same kind, as the GA's mutation draws
them). If evolution's body edits carry more of the improvements than chance edits of the body
would, the real morphology parts exceed their matched nulls (a paired, one-sided Wilcoxon test).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from analyses.knockout.edits import Knockout, apply, decompose, plan
from analyses.knockout.matched_null import null_edits
from analyses.knockout.study import (
    KnockoutEvent,
    KnockoutSummary,
    edits_of,
    improvements,
    knockout_events,
    summarize,
)
from analyses.output.progress import progress_bar
from analyses.replication.collect import StudyRuns
from analyses.stats import PairedComparison, compare_pairs
from evolve.evaluator import Evaluator
from evolve.lineage import Lineage
from landscape.problem import Problem
from landscape.seeds import spawned


@dataclass(frozen=True)
class SetKnockouts:
    """The knockouts of one set's improvements, and the null matched to those that edit the body.

    Attributes:
        label: The set.
        summary: The real events' summary (shares by both measures).
        events: The real events.
        null: One null knockout for each real event with a body edit, in the same order.
        test: Real morphology part above its null (``None`` with fewer than 2 body-editing events).
        paper_test: The same for the paper's measure (child minus child with the body undone).
    """

    label: str
    summary: KnockoutSummary
    events: tuple[KnockoutEvent, ...]
    null: tuple[Knockout, ...]
    test: PairedComparison | None
    paper_test: PairedComparison | None


@dataclass(frozen=True)
class Knockouts:
    """Knockouts over every archived run, with what they cost.

    Attributes:
        sets: One a set with improvements.
        evaluations: Genomes evaluated (cached genomes counted once).
        seconds: Wall time.
        simulated: Of those, the genomes simulated this time (the rest came from the cache, so ``seconds``
            is not what they cost).
    """

    sets: tuple[SetKnockouts, ...]
    evaluations: int
    seconds: float
    simulated: int | None = None


def _null_of(event: KnockoutEvent, lin: Lineage, problem: Problem, ev: Evaluator, rng: np.random.Generator,
             ) -> Knockout:
    parent = lin.individual(event.parent1)
    child = lin.individual(event.individual)
    edits = null_edits(edits_of(child, parent, problem.layout), parent.genome, problem.layout, rng)
    masks = plan(edits)
    results = ev.evaluate([apply(parent.genome, edits, m) for m in masks])
    return decompose(edits, {m: e.fitness for m, e in zip(masks, results, strict=True)})


def knockout_runs(runs: StudyRuns, evaluator_for: Callable[[Any], Evaluator], *, seed: int = 0,
                  progress: bool = False) -> Knockouts:
    """Every improvement of every archived run knocked out, each body-editing one against its null.

    With ``progress``, a line of runs done, rate and ETA on stderr (a bar on a terminal).
    """
    t0 = time.perf_counter()
    bar = progress_bar(len(runs.runs), "knockouts", "run") if progress else None
    evaluated = 0
    simulated_before: dict[int, tuple[Evaluator, int]] = {}  # each evaluator met, with its count at first meeting
    sets = []
    for plan_ in runs.study.sets:
        mine = runs.of(plan_.label)
        events: list[KnockoutEvent] = []
        nulls: list[Knockout] = []
        for run in mine:
            with Lineage(run.path) as lin:
                problem = lin.rebuild(0)
                ev = evaluator_for(problem)
                simulated_before.setdefault(id(ev), (ev, ev.simulated))
                got = knockout_events(lin, improvements(lin), lambda _p, ev=ev: ev)
                rng = spawned(seed, run.seed)
                mine_null = [_null_of(e, lin, problem, ev, rng) for e in got if e.knockout.morphology_edits]
                evaluated += sum(e.knockout.evaluations for e in got) + sum(k.evaluations for k in mine_null)
                events += got
                nulls += mine_null
            if bar is not None:
                bar.set_postfix_str(f"set {plan_.label}, {evaluated:,} genomes asked")
                bar.update(1)
        if not events:
            continue
        (summary,) = summarize([_relabel(e, plan_.label) for e in events])
        body = [e.knockout for e in events if e.knockout.morphology_edits]
        test = paper = None
        if len(body) >= 2:
            test = compare_pairs([k.morphology_part for k in body], [k.morphology_part for k in nulls],
                                 names=(f"set {plan_.label} body edits", "random body edits"), seed=seed)
            paper = compare_pairs([k.paper_morphology_contribution for k in body],
                                  [k.paper_morphology_contribution for k in nulls],
                                  names=(f"set {plan_.label} body edits (paper's measure)", "random body edits"),
                                  seed=seed)
        sets.append(SetKnockouts(plan_.label, summary, tuple(events), tuple(nulls), test, paper))
    simulated = sum(ev.simulated - n for ev, n in simulated_before.values())
    if bar is not None:
        bar.close()
    return Knockouts(sets=tuple(sets), evaluations=evaluated, seconds=time.perf_counter() - t0, simulated=simulated)


def _relabel(event: KnockoutEvent, label: str) -> KnockoutEvent:
    """The event under its study set's label (a transplant run's own group is its problem's name)."""
    return replace(event, run_set=label)
