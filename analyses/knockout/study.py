"""Knockouts over lineage stores: one individual, every improvement of every run, or every mutant.

An *improvement* is a generation whose best individual is fitter than the previous generation's
best (the new best is then always newly born). Each event's child is knocked out against its
first parent (a mutant's only parent), with the edits of :mod:`analyses.knockout`. All the
genomes that the events of one problem need are gathered, cut down to the distinct ones, looked up
in the evaluation cache, and only the missing ones are simulated, on any executor.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from analyses.knockout.edits import Edit, Knockout, apply, decompose, plan, segment_edits
from analyses.output.tables import group_order
from analyses.selection import best_so_far
from evolve.evaluator import Evaluator
from evolve.lineage import Individual, Lineage
from evolve.provenance import fitness_identity
from landscape.errors import InputError
from landscape.genome import GenomeLayout
from landscape.problem import Problem


def improvements(lineage: Lineage, run_set: int | None = None) -> list[int]:
    """Ids of every new best-so-far of every run (of one biped run set, if given), in run and generation order."""
    return [b.id for r in lineage.evaluated_runs() if run_set is None or lineage.run_set(r) == run_set
            for b in best_so_far(lineage, r)[1:]]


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
        run_set: Its run set (for a problem other than the biped, the problem's name).
        run: Its run.
        generation: The generation it was born in.
        individual: Its id.
        origin: ``mutation`` or ``crossover``.
        parent1: The parent knocked against.
        parent2: The other parent of a crossover child.
        knockout: The decomposition.
    """

    store: str
    run_set: int | str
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


def edits_of(child: Individual, parent: Individual, layout: GenomeLayout) -> list[Edit]:
    """A child's edits over its first parent: its logged mutations, or its crossover segments.

    Args:
        child: The child.
        parent: Its first parent.
        layout: The genome layout of their run's problem.

    Raises:
        InputError: If the parent and edits do not rebuild the child's genome.
    """
    if child.origin == "mutation":
        edits = [Edit(kind, (locus,), (old,), (new,), f"locus {locus} ({layout.names[locus]})")
                 for locus, kind, old, new in child.mutations]
    else:
        edits = segment_edits(parent.genome, child.genome, layout)
    if not np.array_equal(apply(parent.genome, edits, (1 << len(edits)) - 1), child.genome):
        raise InputError(f"individual {child.id}: its logged parent and edits do not rebuild its genome; "
                         "the store is inconsistent")
    return edits


@dataclass(frozen=True)
class Child:
    """A child to knock out and what its knockout needs of its store, read once.

    Attributes:
        store: The lineage store.
        child: The child.
        parent: Its first parent, knocked against.
        problem: Its run's problem, rebuilt (one object a run).
        description: Its run's problem as stored (children of equal descriptions share an evaluator).
        current: Whether its run's evaluations were made under today's versions (only then do the
            logged ones stand in for simulations).
        group: Its run set (for a problem other than the biped, the problem's name).
    """

    store: str
    child: Individual
    parent: Individual
    problem: Problem = field(repr=False)
    description: dict[str, Any] = field(repr=False)
    current: bool
    group: int | str

    def edits(self) -> list[Edit]:
        """Its edits over its parent (:func:`edits_of`)."""
        return edits_of(self.child, self.parent, self.problem.layout)


def read_children(lineage: Lineage, ids: Sequence[int]) -> list[Child]:
    """The children and what their knockouts need, read from the store (each run's problem rebuilt once).

    Raises:
        InputError: For an unknown id or an initial individual.
    """
    runs: dict[int, tuple[Problem, dict[str, Any], bool, int | str]] = {}
    now = fitness_identity()
    out = []
    for i in ids:
        child = lineage.individual(i)
        if child.parent1 is None:
            raise InputError(f"individual {i} is from the initial population; it has no parent to knock out against")
        parent = lineage.individual(child.parent1)
        if child.run not in runs:
            runs[child.run] = (lineage.rebuild(child.run), lineage.problem(child.run),
                               fitness_identity(lineage.versions(child.run)) == now, lineage.group(child.run))
        problem, description, current, group = runs[child.run]
        out.append(Child(str(lineage.path), child, parent, problem, description, current, group))
    return out


def knock(children: Sequence[Child], evaluator_for: Callable[[Any], Evaluator], *, max_subset_edits: int = 10,
          tol: float = 1e-9) -> list[KnockoutEvent]:
    """Knocks out each child against its parent; genomes are evaluated in one batch per problem.

    Args:
        children: The children (:func:`read_children`).
        evaluator_for: The cached evaluator of a problem (called once per distinct problem).
        max_subset_edits: Children with at most this many edits get every subset evaluated.
        tol: Interactions no larger than this count as none in the labels.

    Raises:
        InputError: For an inconsistent log.
    """
    jobs = []
    for c in children:
        edits = c.edits()
        jobs.append((c, edits, plan(edits, max_subset_edits=max_subset_edits)))
    groups: list[tuple[dict[str, Any], Any, list[int]]] = []  # one per distinct problem description
    for j, (c, _, _) in enumerate(jobs):
        group = next((g for g in groups if g[0] == c.description), None)
        if group is None:
            group = (c.description, c.problem, [])
            groups.append(group)
        group[2].append(j)
    fitness: dict[int, dict[int, float]] = {}
    for _, problem, members in groups:
        ev = evaluator_for(problem)
        same = [jobs[j][0] for j in members if jobs[j][0].current]
        # a logged evaluation stands in for a simulation only under the versions it was made with
        ev.seed([g for c in same for g in (c.child.genome, c.parent.genome)],
                [e for c in same for e in (c.child.evaluation, c.parent.evaluation)])
        wanted = [(j, m) for j in members for m in jobs[j][2]]
        results = ev.evaluate([apply(jobs[j][0].parent.genome, jobs[j][1], m) for j, m in wanted])
        for (j, m), e in zip(wanted, results, strict=True):
            fitness.setdefault(j, {})[m] = e.fitness
    out = []
    for j, (c, edits, _) in enumerate(jobs):
        child, parent = c.child, c.parent
        out.append(KnockoutEvent(store=c.store, run_set=c.group, run=child.run, generation=child.generation,
                                 individual=child.id, origin=child.origin, parent1=parent.id, parent2=child.parent2,
                                 knockout=decompose(edits, fitness[j], tol=tol)))
    return out


def knockout_events(lineage: Lineage, ids: Sequence[int], evaluator_for: Callable[[Any], Evaluator], *,
                    max_subset_edits: int = 10, tol: float = 1e-9) -> list[KnockoutEvent]:
    """Knocks out each child of the store against its parent (:func:`read_children`, then :func:`knock`).

    Raises:
        InputError: For an unknown id, an initial individual, or an inconsistent log.
    """
    return knock(read_children(lineage, ids), evaluator_for, max_subset_edits=max_subset_edits, tol=tol)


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

    run_set: int | str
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
    for s in sorted({e.run_set for e in events}, key=group_order):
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


FIG5_TIERS: tuple[tuple[str, Callable[[Knockout, str], bool]], ...] = (
    ("a mutant with a body edit, at least two control edits and a positive morphology effect",
     lambda k, origin: origin == "mutation" and k.morphology_edits >= 1 and k.control_edits >= 2
     and k.paper_morphology_contribution > 0),
    ("a child with a body edit, at least two control edits and a positive morphology effect",
     lambda k, _: k.morphology_edits >= 1 and k.control_edits >= 2 and k.paper_morphology_contribution > 0),
    ("a child with a body edit, a control edit and a positive morphology effect",
     lambda k, _: k.morphology_edits >= 1 and k.control_edits >= 1 and k.paper_morphology_contribution > 0),
    ("a child with a body edit and a positive morphology effect",
     lambda k, _: k.morphology_edits >= 1 and k.paper_morphology_contribution > 0),
    ("a child with a body edit", lambda k, _: k.morphology_edits >= 1),
    ("any event (none edits the body)", lambda k, _: True),
)
"""What Fig. 5 shows, most like the paper first (its child: eight point mutations, one of the body, and
morphology undone costing 2.3 ul). The morphology effect is the paper's: child minus child with its
morphology undone, the gap the figure draws. The first tier any event meets is the one drawn from."""


def fig5_choice(events: Sequence[KnockoutEvent]) -> tuple[KnockoutEvent, str] | None:
    """The event to draw as Fig. 5 and the tier it was chosen from.

    Of the first tier of :data:`FIG5_TIERS` any event meets, the one with the largest morphology
    effect (child minus morphology undone); ``None`` for no events.
    """
    for text, meets in FIG5_TIERS:
        pool = [e for e in events if meets(e.knockout, e.origin)]
        if pool:
            return max(pool, key=lambda e: e.knockout.paper_morphology_contribution), text
    return None


def fig5_focus(events: Sequence[KnockoutEvent]) -> KnockoutEvent | None:
    """The event to draw as Fig. 5 (:func:`fig5_choice`), ``None`` for no events."""
    choice = fig5_choice(events)
    return None if choice is None else choice[0]
