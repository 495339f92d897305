"""Knockouts over lineage stores: one individual, every improvement of every run, or every mutant.

An *improvement* is a generation whose best individual is fitter than the previous generation's
best (the new best is then always newly born). Each event's child is knocked out against its
first parent (a mutant's only parent), with the edits of :mod:`analyses.knockout`. All the
genomes that the events of one problem need are gathered, cut down to the distinct ones, looked up
in the evaluation cache, and only the missing ones are simulated, on any executor.
"""

from __future__ import annotations

import csv
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from analyses.eval_cache import CachedEvaluator
from analyses.knockout import Edit, Knockout, apply, decompose, plan, segment_edits
from evolve.executors import ProblemSpec, stored_problem_spec
from evolve.ga import versions
from evolve.lineage import Individual, Lineage
from evolve.store import StoreError
from landscape.config import SimConfig
from landscape.evaluation import Evaluation, GaitSummary
from landscape.genome import GenomeLayout
from landscape.problem import RUN_SETS, biped_layout


def spec_of_run(lineage: Lineage, run: int) -> ProblemSpec:
    """The recipe of a run's problem, with the physics stored with the run."""
    return stored_problem_spec(lineage.problem(run))


def improvements(lineage: Lineage, run_set: int | None = None) -> list[int]:
    """Ids of every new best-so-far of every run (of one run set, if given), in run and generation order."""
    runs = lineage.runs()
    if run_set is not None:
        runs = runs[runs["run_set"] == run_set]
    out = []
    for row in runs.itertuples():
        if row.generations_completed < 1:
            continue
        best = lineage.best(row.run, 0).fitness
        for g in range(1, row.generations_completed + 1):
            top = lineage.best(row.run, g)
            if top.fitness > best:
                out.append(top.id)
                best = top.fitness
    return out


def mutants(lineage: Lineage, run_set: int | None = None) -> list[int]:
    """Ids of every mutant (of one run set, if given)."""
    ind = lineage.individuals()
    ind = ind[ind["origin"] == "mutation"]
    if run_set is not None:
        runs = lineage.runs()
        ind = ind[ind["run"].isin(runs.loc[runs["run_set"] == run_set, "run"])]
    return [int(i) for i in ind["id"]]


@dataclass(frozen=True)
class KnockoutEvent:
    """One knocked-out child and where it sits in its store.

    Attributes:
        store: The lineage store.
        run_set: Its run set.
        run: Its run.
        generation: The generation it was born in.
        individual: Its id.
        origin: ``mutation`` or ``crossover``.
        parent1: The parent knocked against.
        parent2: The other parent of a crossover child.
        knockout: The decomposition.
    """

    store: str
    run_set: int
    run: int
    generation: int
    individual: int
    origin: str
    parent1: int
    parent2: int | None
    knockout: Knockout

    def to_dict(self) -> dict[str, Any]:
        """Flat JSON: the event's place, then every field of the knockout."""
        k = self.knockout.to_dict()
        head = asdict(self)
        head.pop("knockout")
        return head | k


def layout_of_run(lineage: Lineage, run: int) -> GenomeLayout:
    """The genome layout of a run's problem (without building the problem)."""
    problem = lineage.problem(run)
    if problem.get("run_set") not in RUN_SETS:
        raise StoreError(f"run {run} of {lineage.path} is not a biped run set; knockouts need one of 1-4")
    return biped_layout(RUN_SETS[problem["run_set"]], SimConfig.from_dict(problem["config"]))


def edits_of(lineage: Lineage, child: Individual, parent: Individual) -> list[Edit]:
    """A child's edits over its first parent: its logged mutations, or its crossover segments.

    Raises:
        StoreError: If the parent and edits do not rebuild the child's genome.
    """
    layout = layout_of_run(lineage, child.run)
    if child.origin == "mutation":
        edits = [Edit(kind, (locus,), (old,), (new,), f"locus {locus} ({layout.names[locus]})")
                 for locus, kind, old, new in child.mutations]
    else:
        edits = segment_edits(parent.genome, child.genome, layout)
    if not np.array_equal(apply(parent.genome, edits, (1 << len(edits)) - 1), child.genome):
        raise StoreError(f"individual {child.id}: its logged parent and edits do not rebuild its genome; "
                         "the store is inconsistent")
    return edits


# the columns of the events table (per-edit effects and interaction terms are in the JSON only)
TABLE_COLUMNS = ("store", "run_set", "run", "generation", "individual", "origin", "parent1", "parent2",
                 "parent_fitness", "child_fitness", "gain", "morphology_undone_fitness", "control_undone_fitness",
                 "morphology_part", "control_part", "interaction", "label", "paper_morphology_contribution",
                 "paper_control_contribution", "morphology_edits", "control_edits", "evaluations")


def write_events_csv(path: Path, events: Sequence[KnockoutEvent]) -> None:
    """Writes the events as CSV (floats exactly, by ``repr``)."""
    try:
        with path.open("w", newline="") as f:
            w = csv.writer(f)
            w.writerow(TABLE_COLUMNS)
            for e in events:
                d = e.to_dict()
                w.writerow([repr(d[c]) if isinstance(d[c], float) else d[c] for c in TABLE_COLUMNS])
    except OSError as exc:
        raise ValueError(f"cannot write {path}: {exc.strerror}") from None


def _logged(ind: Individual) -> Evaluation:
    return Evaluation(fitness=ind.fitness, steps=ind.steps, halt=ind.halt,
                      gait=None if ind.gait is None else GaitSummary(**ind.gait))


def knockout_events(lineage: Lineage, ids: Sequence[int],
                    evaluator_for: Callable[[ProblemSpec], CachedEvaluator], *,
                    max_subset_edits: int = 10, tol: float = 1e-9) -> list[KnockoutEvent]:
    """Knocks out each child against its parent; genomes are evaluated in one batch per problem.

    Args:
        lineage: The store.
        ids: The children (mutants or crossover children).
        evaluator_for: The cached evaluator of a problem (called once per distinct problem).
        max_subset_edits: Children with at most this many edits get every subset evaluated.
        tol: Interactions no larger than this count as none in the labels.

    Raises:
        StoreError: For an unknown id, an initial individual, or an inconsistent log.
    """
    jobs = []
    for i in ids:
        child = lineage.individual(i)
        if child.parent1 is None:
            raise StoreError(f"individual {i} is from the initial population; it has no parent to knock out against")
        parent = lineage.individual(child.parent1)
        edits = edits_of(lineage, child, parent)
        jobs.append((child, parent, edits, plan(edits, max_subset_edits=max_subset_edits)))
    by_spec: dict[int, tuple[ProblemSpec, list[int]]] = {}
    specs: list[ProblemSpec] = []
    for j, (child, _, _, _) in enumerate(jobs):
        spec = spec_of_run(lineage, child.run)
        k = next((n for n, s in enumerate(specs) if s == spec), None)
        if k is None:
            specs.append(spec)
            k = len(specs) - 1
            by_spec[k] = (spec, [])
        by_spec[k][1].append(j)
    fitness: dict[int, dict[int, float]] = {}
    for spec, members in by_spec.values():
        ev = evaluator_for(spec)
        now = versions()
        same = [j for j in members if all(lineage.versions(jobs[j][0].run).get(k) == now.get(k)
                                          for k in ("pybullet", "numpy"))]
        # a logged evaluation stands in for a simulation only under the versions it was made with
        ev.seed([g for j in same for g in (jobs[j][0].genome, jobs[j][1].genome)],
                [e for j in same for e in (_logged(jobs[j][0]), _logged(jobs[j][1]))])
        wanted = [(j, m) for j in members for m in jobs[j][3]]
        results = ev.evaluate([apply(jobs[j][1].genome, jobs[j][2], m) for j, m in wanted])
        for (j, m), e in zip(wanted, results, strict=True):
            fitness.setdefault(j, {})[m] = e.fitness
    out = []
    for j, (child, parent, edits, _) in enumerate(jobs):
        k = decompose(edits, fitness[j], tol=tol)
        out.append(KnockoutEvent(store=str(lineage.path), run_set=int(lineage.problem(child.run)["run_set"]),
                                 run=child.run, generation=child.generation, individual=child.id,
                                 origin=child.origin, parent1=parent.id, parent2=child.parent2, knockout=k))
    return out


@dataclass(frozen=True)
class KnockoutSummary:
    """The knockouts of one run set.

    Attributes:
        run_set: The run set.
        events: Knocked-out children.
        total_gain: Sum of their gains.
        morphology_share: Sum of morphology parts over the total gain.
        paper_morphology_share: Sum of the paper's morphology contributions (child - morphology
            undone) over the total gain.
        events_with_both: Events with morphological and control edits.
        positive_interaction_share: Share of those with a positive morphology x control interaction.
        labels: Events by sign-epistasis label (events with both kinds only).
    """

    run_set: int
    events: int
    total_gain: float
    morphology_share: float | None
    paper_morphology_share: float | None
    events_with_both: int
    positive_interaction_share: float | None
    labels: dict[str, int]


def summarize(events: Sequence[KnockoutEvent]) -> list[KnockoutSummary]:
    """One summary per run set, in run-set order."""
    out = []
    for s in sorted({e.run_set for e in events}):
        ks = [e.knockout for e in events if e.run_set == s]
        total = float(sum(k.gain for k in ks))
        both = [k for k in ks if k.morphology_edits and k.control_edits]
        labels: dict[str, int] = {}
        for k in both:
            labels[k.label] = labels.get(k.label, 0) + 1
        out.append(KnockoutSummary(
            run_set=s, events=len(ks), total_gain=total,
            morphology_share=float(sum(k.morphology_part for k in ks)) / total if total else None,
            paper_morphology_share=float(sum(k.paper_morphology_contribution for k in ks)) / total if total else None,
            events_with_both=len(both),
            positive_interaction_share=sum(k.interaction > 0 for k in both) / len(both) if both else None,
            labels=labels))
    return out
