"""The knockout report as a result: the events, their summaries and the Fig. 5 paths, all computed.

:func:`knockout_report` reads what the stores say of themselves (incomplete runs, physics) and
evaluates the paths Fig. 5 draws: the parent, the child and the child with its morphology undone,
of the event most like the paper's (:data:`analyses.knockout.study.FIG5_TIERS`) and of the event
with the largest morphology contribution as the paper measured it, child minus child with
morphology undone, when that is another event. Paths come from the evaluation cache when it holds
them and are simulated (and cached) otherwise. Nothing here writes a file:
:mod:`analyses.knockout.render` writes the report from the result, so it can be written again, or
elsewhere, with no problem and no evaluator.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import numpy as np

from analyses.knockout.edits import apply
from analyses.knockout.study import KnockoutEvent, KnockoutSummary, edits_of, fig5_choice, fig5_focus, summarize
from analyses.output.settings import physics_json
from analyses.output.tables import incomplete_text
from evolve.cache import EvaluationCache
from evolve.evaluator import Evaluator
from evolve.lineage import Individual, Lineage
from landscape.errors import InputError
from landscape.problem import Problem

Selection = Literal["improvements", "mutants", "individual"]

TOP_EVENTS = 5
"""Events listed by the paper's measure of morphology's contribution."""


@dataclass(frozen=True)
class Fig5Path:
    """One agent of Fig. 5: its label, its centre-of-mass path and its fitness.

    Attributes:
        label: ``parent``, ``child`` or ``child, morphology undone``.
        trajectory: ``(steps + 1, 3)``: east, north, up, ul.
        fitness: Its fitness, ul.
    """

    label: str
    trajectory: np.ndarray = field(repr=False, compare=False)
    fitness: float


@dataclass(frozen=True)
class Fig5Paths:
    """What Fig. 5 draws for one event.

    Attributes:
        event: The event.
        paths: Parent, child and (when it edits the body) child with morphology undone; empty for a
            problem without a body, which has no paths.
        title: The figure's title.
        simulated: Genomes simulated to get them (the others came from the cache).
    """

    event: KnockoutEvent
    paths: tuple[Fig5Path, ...]
    title: str
    simulated: int


def fig5_paths(event: KnockoutEvent, cache: EvaluationCache) -> Fig5Paths:
    """The paths of an event's parent, child and child with morphology undone, evaluated with trajectories."""
    with Lineage(event.store) as lin:
        child, parent = lin.individual(event.individual), lin.individual(event.parent1)
        problem = lin.rebuild(child.run)
    return child_paths(event, child, parent, problem, cache)


def child_paths(event: KnockoutEvent, child: Individual, parent: Individual, problem: Problem,
                cache: EvaluationCache) -> Fig5Paths:
    """:func:`fig5_paths` of a child and parent already read, on their run's problem (no store is opened)."""
    edits = edits_of(child, parent, problem.layout)
    control = sum(1 << i for i, e in enumerate(edits) if e.kind == "control")
    genomes = [("parent", parent.genome), ("child", child.genome)]
    if any(e.kind == "morphology" for e in edits):
        genomes.append(("child, morphology undone", apply(parent.genome, edits, control)))
    with Evaluator(problem, cache) as ev:
        results = ev.evaluate([g for _, g in genomes], trajectory=True)
    paths = () if any(e.trajectory is None for e in results) else tuple(
        Fig5Path(label, np.asarray(e.trajectory), e.fitness) for (label, _), e in zip(genomes, results, strict=True))
    return Fig5Paths(event=event, paths=paths, simulated=ev.simulated,
                     title=f"{Path(event.store).name}: individual {event.individual} "
                           f"(run {event.run}, generation {event.generation})")


@dataclass(frozen=True)
class StoreFacts:
    """What a knockout report states of a store besides its events.

    Attributes:
        incomplete: Its incomplete runs, in words.
        physics: Its runs' physics, as sorted JSON texts (distinct).
        synthetic: The names of its runs' problems without physics (distinct, sorted).
    """

    incomplete: tuple[str, ...]
    physics: tuple[str, ...]
    synthetic: tuple[str, ...]


def store_facts(lineage: Lineage) -> StoreFacts:
    """The facts of an open store."""
    store = str(lineage.path)
    physics: set[str] = set()
    synthetic: set[str] = set()
    for r in lineage.runs()["run"]:
        text = physics_json(lineage.physics(r))
        if text:
            physics.add(text)
        else:
            synthetic.add(str(lineage.problem(r)["name"]))
    return StoreFacts(tuple(incomplete_text(store, *x) for x in lineage.incomplete()), tuple(sorted(physics)),
                      tuple(sorted(synthetic)))


def _read_facts(store: str) -> StoreFacts:
    with Lineage(store) as lin:
        return store_facts(lin)


@dataclass(frozen=True)
class KnockoutReport:
    """Everything the knockout report states.

    Attributes:
        events: The knocked-out events.
        selection: What they are: every improvement, every mutant, or one chosen child.
        summaries: One per run set (:func:`analyses.knockout.study.summarize`).
        focus: The event drawn as Fig. 5.
        tier: The kind of :data:`~analyses.knockout.study.FIG5_TIERS` it was chosen from; ``None``
            when it was asked for and is not the rule's choice.
        fig5: Its paths.
        top: The events of the largest paper-style morphology contributions, largest first.
        paper_style: The first of them's paths, when it is another event than the focus.
        incomplete: What each store (in path order) says of its incomplete runs.
        physics: The stores' physics, as sorted JSON texts.
        synthetic: The names of the problems without physics, sorted.
    """

    events: tuple[KnockoutEvent, ...]
    selection: Selection
    summaries: tuple[KnockoutSummary, ...]
    focus: KnockoutEvent
    tier: str | None
    fig5: Fig5Paths
    top: tuple[KnockoutEvent, ...]
    paper_style: Fig5Paths | None
    incomplete: tuple[str, ...]
    physics: tuple[str, ...]
    synthetic: tuple[str, ...]


def knockout_report(events: Sequence[KnockoutEvent], cache: EvaluationCache, *, selection: Selection = "improvements",
                    focus: KnockoutEvent | None = None, paths: Callable[[KnockoutEvent], Fig5Paths] | None = None,
                    facts: Mapping[str, StoreFacts] | None = None) -> KnockoutReport:
    """The report of the events: the stores read and the Fig. 5 paths evaluated (or taken from ``cache``).

    Args:
        events: The knocked-out events.
        cache: The evaluation cache (trajectories are taken from it, or simulated into it).
        selection: What the events are.
        focus: The event to draw as Fig. 5 (default :func:`analyses.knockout.study.fig5_focus`).
        paths: An event's Fig. 5 paths (default :func:`fig5_paths` through ``cache``, which opens its store).
        facts: Each store's facts, already read (default: each store with events is read).

    Raises:
        InputError: For no events.
    """
    focus = focus if focus is not None else fig5_focus(events)
    if focus is None:
        raise InputError("no events to report (no run improved, or no mutant matched)")
    paths_of = paths or (lambda e: fig5_paths(e, cache))
    fig5 = paths_of(focus)
    incomplete: list[str] = []
    physics: set[str] = set()
    synthetic: set[str] = set()
    for store in sorted({e.store for e in events}):
        f = facts[store] if facts is not None else _read_facts(store)
        incomplete += f.incomplete
        physics.update(f.physics)
        synthetic.update(f.synthetic)
    top = tuple(sorted(events, key=lambda e: e.knockout.paper_morphology_contribution, reverse=True)[:TOP_EVENTS])
    choice = fig5_choice(events)
    return KnockoutReport(
        events=tuple(events), selection=selection, summaries=tuple(summarize(events)), focus=focus,
        tier=choice[1] if choice is not None and choice[0] is focus else None, fig5=fig5, top=top,
        paper_style=paths_of(top[0]) if top[0] is not focus else None,
        incomplete=tuple(incomplete), physics=tuple(sorted(physics)), synthetic=tuple(sorted(synthetic)))
