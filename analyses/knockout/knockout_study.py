"""The knockout study as one object: its settings, its own plan, its run and its result.

``landscape knockout`` is these steps, a renderer (:func:`analyses.knockout.render.write_knockout`)
and a summary (:mod:`analyses.knockout.summary`); a notebook takes the same ones:

    study = KnockoutStudy.read(["runs.db"], KnockoutSettings(selection="mutants"))
    plan = study.plan(Where())
    result = study.run(Where(), report=True)
    write_knockout(result, report="knockout/")

Each store is opened once, by :meth:`KnockoutStudy.read`: everything the plan, the knockouts and
the report need of it (the children and their parents, each run's problem, the fitness unit, the
incomplete runs, the physics) is read then, so that planning, knocking out and reporting open no
store, and a store cannot change between the plan and the run.
"""

from __future__ import annotations

import contextlib
import json
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from analyses.budget.plan import Part, Plan, make_plan
from analyses.knockout.edits import plan as subsets
from analyses.knockout.report import (
    Fig5Paths,
    KnockoutReport,
    Selection,
    StoreFacts,
    child_paths,
    knockout_report,
    store_facts,
)
from analyses.knockout.study import Child, KnockoutEvent, fig5_focus, improvements, knock, mutants, read_children
from analyses.output.progress import progress_bar
from analyses.output.runs_table import reported
from analyses.selection import in_run_set
from evolve.cache import EvaluationCache, cache_path_for
from evolve.evaluator import Evaluator
from evolve.executors import Where
from evolve.lineage import Lineage
from landscape.errors import InputError
from landscape.problem import Problem, Simulated

SELECTIONS = ("improvements", "mutants", "individual")

MOST_SUBSET_EDITS = 16
"""The most edits a child may have for every subset of them to be evaluated (2**16 evaluations a child)."""


@dataclass(frozen=True)
class KnockoutSettings:
    """What a knockout study knocks out; the command's flags take their defaults from these fields.

    Attributes:
        selection: ``improvements`` (every new best-so-far of every run), ``mutants`` (every mutant)
            or ``individual`` (one child, :attr:`individual`).
        individual: The one child (with ``selection="individual"`` only).
        run_set: Only runs of this run set (``None``: every run).
        max_subset_edits: Children with at most this many edits get every subset evaluated.
    """

    selection: Selection = "improvements"
    individual: int | None = None
    run_set: int | None = None
    max_subset_edits: int = 10

    def __post_init__(self) -> None:
        if self.selection not in SELECTIONS:
            raise InputError(f"selection {self.selection!r}: expected one of {', '.join(SELECTIONS)}")
        if (self.individual is not None) != (self.selection == "individual"):
            raise InputError("one child is knocked out by selection='individual' with its id as individual=ID")
        if not 0 <= self.max_subset_edits <= MOST_SUBSET_EDITS:
            raise InputError(f"--max-subset-edits {self.max_subset_edits}: expected 0 to {MOST_SUBSET_EDITS}")

    def ids(self, lineage: Lineage) -> list[int]:
        """The children of the store to knock out, in run and generation order (improvements) or id order."""
        if self.individual is not None:
            return [self.individual]
        return (improvements if self.selection == "improvements" else mutants)(lineage, self.run_set)


@dataclass(frozen=True)
class KnockedStore:
    """What a knockout study read of one store.

    Attributes:
        path: The store.
        children: The children to knock out, with their parents and problems.
        unit: The fitness unit its runs share (``""`` if none or they differ).
        facts: What its report states of it.
    """

    path: str
    children: tuple[Child, ...]
    unit: str
    facts: StoreFacts


def _check(lineage: Lineage, path: str | Path, settings: KnockoutSettings) -> None:
    """The study's refusals of a store (``path``, as given): no individuals, or a child asked for without a parent."""
    if lineage.individuals().empty:
        raise InputError(f"{path} holds no individuals; evolve into it first")
    if settings.individual is not None:
        ind = in_run_set(lineage, lineage.individual(settings.individual), settings.run_set)
        if ind.origin == "initial":
            raise InputError(f"individual {ind.id} of {path} is of the initial population: it has no parent "
                             "to knock out against; pick a mutant or a crossover child (landscape lineage)")


@dataclass(frozen=True)
class CacheUse:
    """What one store's knockouts took from their cache.

    Attributes:
        path: The cache file.
        simulated: Genomes simulated (or evaluated, for a problem without physics) into it.
        from_cache: Genomes found in it.
        verb: ``simulated`` (a physics problem) or ``evaluated``.
    """

    path: str
    simulated: int
    from_cache: int
    verb: str


@dataclass(frozen=True)
class KnockoutResult:
    """Every knocked-out child of the study and what its outputs draw.

    Attributes:
        settings: What was knocked out.
        events: The events, store by store.
        caches: One a store, in order.
        units: The distinct fitness units of the stores (one: the summary states it).
        report: The report, computed (when asked for, and there are events).
        fig5: The Fig. 5 paths of the report's focus (when a figure or a report was asked for).
    """

    settings: KnockoutSettings
    events: tuple[KnockoutEvent, ...]
    caches: tuple[CacheUse, ...]
    units: tuple[str, ...]
    report: KnockoutReport | None = None
    fig5: Fig5Paths | None = None


class _Evaluators:
    """One cached evaluator per problem of a store, with one progress bar over all; all close together."""

    def __init__(self, where: Where, cache: EvaluationCache) -> None:
        self.where, self.cache = where, cache
        self.evaluators: list[Evaluator] = []
        self.bar = progress_bar(None, "knockout", "genome")

    def __call__(self, problem: Problem) -> Evaluator:
        ev = Evaluator(problem, self.cache, where=self.where, progress=self.bar.update, announce=self._grow)
        self.evaluators.append(ev)
        return ev

    def _grow(self, n: int) -> None:
        self.bar.total = (self.bar.total or 0) + n
        self.bar.refresh()

    def use(self) -> CacheUse:
        """What the evaluators took from the cache."""
        verb = "simulated" if any(isinstance(e.problem, Simulated) for e in self.evaluators) else "evaluated"
        return CacheUse(str(self.cache.path), sum(e.simulated for e in self.evaluators),
                        sum(e.from_cache for e in self.evaluators), verb)

    def close(self, *, now: bool = False) -> None:
        self.bar.close()
        for ev in self.evaluators:
            ev.close(now=now)


@dataclass(frozen=True)
class KnockoutStudy:
    """Knockouts of the children the settings select, over one or more stores, each read once.

    Attributes:
        stores: What was read of each store, in order.
        settings: What is knocked out.
    """

    stores: tuple[KnockedStore, ...]
    settings: KnockoutSettings = KnockoutSettings()

    @classmethod
    def read(cls, paths: Sequence[str | Path], settings: KnockoutSettings = KnockoutSettings()) -> KnockoutStudy:
        """Opens each store once: every store's refusals first, then what the study needs of each.

        Raises:
            InputError: A store without individuals, a child asked for that is of the initial
                population or of another run set, an unknown id.
        """
        if settings.individual is not None and len(paths) != 1:
            raise InputError("an individual is knocked out of one store; give a single store")
        with contextlib.ExitStack() as stack:
            lineages = [stack.enter_context(Lineage(p)) for p in paths]
            for lin, p in zip(lineages, paths, strict=True):
                _check(lin, p, settings)
            return cls(tuple(KnockedStore(str(lin.path), tuple(read_children(lin, settings.ids(lin))),
                                          reported(lin)[0], store_facts(lin)) for lin in lineages), settings)

    def plan(self, where: Where) -> Plan:
        """Every subset's evaluation of every child (parent and child included), timed on the stored children.

        Raises:
            InputError: For a child its logged parent and edits do not rebuild.
        """
        parts = []
        for store in self.stores:
            runs: dict[int, list[Child]] = {}
            for c in store.children:
                runs.setdefault(c.child.run, []).append(c)
            problems: dict[str, list] = {}  # one part a problem: its runs' counts and children, in run order
            for children in runs.values():
                part = problems.setdefault(json.dumps(children[0].description, sort_keys=True),
                                           [children[0].problem, 0, []])
                part[1] += sum(len(subsets(c.edits(), max_subset_edits=self.settings.max_subset_edits))
                               for c in children)
                part[2] += [c.child.genome for c in children]
            parts += [Part(problem, n, genomes) for problem, n, genomes in problems.values()]
        return make_plan("knockout", parts, where, bound="at most", timed_on="the stored children")

    def run(self, where: Where, *, cache: str | Path | None = None, report: bool = False,
            fig5: bool = False) -> KnockoutResult:
        """The knockouts, store by store, and (``report``, ``fig5``) the report and Fig. 5's paths.

        Args:
            where: Where the knockouts' evaluations run (Fig. 5's paths run here).
            cache: The evaluation cache of every store (default: each store's, beside it).
            report: Compute the report.
            fig5: Evaluate Fig. 5's paths.

        Raises:
            InputError: For a report or a figure of no events.
        """
        with contextlib.ExitStack() as stack:
            caches: dict[Path, EvaluationCache] = {}

            def cache_of(store: str) -> EvaluationCache:
                path = Path(cache) if cache else cache_path_for(store)
                if path not in caches:
                    caches[path] = stack.enter_context(contextlib.closing(EvaluationCache(path)))
                return caches[path]

            events: list[KnockoutEvent] = []
            uses = []
            for store in self.stores:
                evaluators = _Evaluators(where, cache_of(store.path))
                try:
                    events += knock(store.children, evaluators, max_subset_edits=self.settings.max_subset_edits)
                except BaseException:  # Ctrl-C or an error: the workers stop now, not after their tasks
                    evaluators.close(now=True)
                    raise
                evaluators.close()
                uses.append(evaluators.use())
            units = tuple(dict.fromkeys(s.unit for s in self.stores))
            if not report and not fig5:
                return KnockoutResult(self.settings, tuple(events), tuple(uses), units)
            focus = fig5_focus(events)
            if focus is None:
                raise InputError("no events to plot or report (no run improved, or no mutant matched); nothing written")
            shared = cache_of(focus.store)  # everything evaluated first; the files are written from the results
            knocked = {(s.path, c.child.id): c for s in self.stores for c in s.children}

            def paths(e: KnockoutEvent) -> Fig5Paths:
                c = knocked[e.store, e.individual]
                return child_paths(e, c.child, c.parent, c.problem, shared)

            done = None if not report else knockout_report(
                events, shared, focus=focus, selection=self.settings.selection, paths=paths,
                facts={s.path: s.facts for s in self.stores})
            return KnockoutResult(self.settings, tuple(events), tuple(uses), units, done,
                                  paths(focus) if done is None else done.fig5)
