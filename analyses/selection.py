"""Choosing individuals from stores: by ids, the runs' final bests, their morphological improvements, pairs within runs.

The one home of "pick individuals from stores, of one run set, of one problem, then rebuild it",
so every command that reads stores chooses alike and takes the same ``--run-set`` filter (the main
job's ``compare.db`` holds run sets 1 and 2 side by side). :func:`open_lineage` is a store seen
through that filter: its ``runs()`` and everything built on them (``evaluated_runs``, ``incomplete``)
hold only the chosen run set's runs, so a reader that takes a path can take the filter too.
:func:`choose` gathers individuals over stores and checks they share one problem, and its refusal
names the run sets and the flag that separates them.
"""

from __future__ import annotations

import itertools
import json
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from evolve.lineage import Individual, Lineage
from landscape.errors import InputError
from landscape.problem import Problem


class RunSetLineage(Lineage):
    """A store whose runs are those of one run set (``None``: every run).

    Args:
        path: The store.
        run_set: The paper's run set (1-4) to keep, or ``None``.
    """

    def __init__(self, path: str | Path, run_set: int | None = None) -> None:
        super().__init__(path)
        self.run_set_filter = run_set

    def runs(self) -> pd.DataFrame:
        """The runs of the run set, as :meth:`Lineage.runs` gives them."""
        df = super().runs()
        if self.run_set_filter is None:
            return df
        return df[df["run_set"] == self.run_set_filter].reset_index(drop=True)


def open_lineage(path: str | Path, run_set: int | None = None) -> Lineage:
    """The store, seen through a ``--run-set`` filter (a plain :class:`Lineage` without one)."""
    return Lineage(path) if run_set is None else RunSetLineage(path, run_set)


def held_groups(paths: Sequence[str | Path]) -> list[int | str]:
    """The run sets (or problem names) the stores' runs belong to, in order."""
    held: set[int | str] = set()
    for p in paths:
        with Lineage(p) as lin:
            held |= {lin.group(int(r)) for r in lin.runs()["run"]}
    return sorted(held, key=str)


def check_run_set(paths: Sequence[str | Path], run_set: int | None) -> None:
    """A ``--run-set`` filter matches a run of at least one store.

    Raises:
        InputError: Naming what the stores hold.
    """
    if run_set is None:
        return
    held = held_groups(paths)
    if run_set not in held:
        sets = ", ".join(str(g) for g in held) or "none"
        raise InputError(f"--run-set {run_set} matches no run of {', '.join(map(str, paths))} (they hold: {sets})")


@dataclass(frozen=True)
class Chosen:
    """Individuals chosen from stores, with the one problem they share.

    Attributes:
        problem: Their problem, rebuilt from the first one's run.
        individuals: ``(store, individual)`` in the order chosen.
        pairs: ``(store, A, B)``: the morphological improvements, parent and child (when asked for).
    """

    problem: Problem
    individuals: tuple[tuple[str, Individual], ...]
    pairs: tuple[tuple[str, Individual, Individual], ...] = ()

    @property
    def genomes(self) -> list[tuple[str, Any]]:
        """``(label, genome)`` of each individual: ``run R id I`` (with the store when there are several)."""
        stores = {s for s, _ in self.individuals}
        return [((f"{s} " if len(stores) > 1 else "") + f"run {i.run} id {i.id}", i.genome)
                for s, i in self.individuals]


def final_bests(lin: Lineage, run_set: int | None = None) -> list[Individual]:
    """The final best of each run (of the run set) that holds an evaluated generation."""
    return [lin.best(r) for r in lin.evaluated_runs() if run_set is None or lin.run_set(r) == run_set]


def morphological_steps(lin: Lineage, run_set: int | None = None) -> list[tuple[Individual, Individual, float]]:
    """Every morphological improvement (parent, child, gain) of the runs (of the run set), largest gain first."""
    rows = [row for r in lin.evaluated_runs() if run_set is None or lin.run_set(r) == run_set
            for row in lin.morphological_improvements(r).itertuples()]
    rows.sort(key=lambda r: (-r.gain, r.child))
    return [(lin.individual(int(r.parent)), lin.individual(int(r.child)), float(r.gain)) for r in rows]


def best_so_far(lin: Lineage, run: int) -> list[Individual]:
    """The run's best-so-far genomes: generation 0's best, then each generation's best that beats every earlier one."""
    completed = int(lin.runs().set_index("run").loc[run, "generations_completed"])
    out = [lin.best(run, 0)]
    for g in range(1, completed + 1):
        top = lin.best(run, g)
        if top.fitness > out[-1].fitness:
            out.append(top)
    return out


WITHIN_RUNS = ("body", "consecutive")
"""The kinds of pair taken within runs, one per event (:func:`within_run_pairs`)."""


def within_run_pairs(lin: Lineage, kind: str, run_set: int | None = None) -> list[tuple[Individual, Individual]]:
    """Pairs taken within runs, one per best-so-far improvement, in run and generation order.

    ``body``: the first parent and the child of each new best-so-far whose body differs from that
    parent's (by a mutation, or by a crossover that brought the other parent's body genes): the
    steps across which a bypass, if the body opened one, would show. ``consecutive``: each
    new best-so-far with the one it replaced. Unlike every pair among a few final bests, no two
    pairs are the same event; pairs of one run still share its history.

    Raises:
        InputError: If ``kind`` is not one of :data:`WITHIN_RUNS`.
    """
    if kind not in WITHIN_RUNS:
        raise InputError(f"--within-runs {kind!r}: expected one of {', '.join(WITHIN_RUNS)}")
    pairs: list[tuple[Individual, Individual]] = []
    for r in lin.evaluated_runs():
        if run_set is not None and lin.run_set(r) != run_set:
            continue
        bests = best_so_far(lin, r)
        if kind == "consecutive":
            pairs += list(itertools.pairwise(bests))
            continue
        morph = lin.rebuild(r).layout.morphology_loci
        for b in bests[1:]:
            if b.parent1 is None:
                continue
            parent = lin.individual(int(b.parent1))
            if not np.array_equal(parent.genome[morph], b.genome[morph]):
                pairs.append((parent, b))
    return pairs


def in_run_set(lin: Lineage, ind: Individual, run_set: int | None) -> Individual:
    """The individual, if it is of the ``--run-set`` asked for.

    Raises:
        InputError: If it is of another run set.
    """
    if run_set is not None and lin.run_set(ind.run) != run_set:
        raise InputError(f"individual {ind.id} of {lin.path} is of run set {lin.group(ind.run)}, not --run-set "
                         f"{run_set}; drop --run-set or pick another id")
    return ind


def choose(paths: Sequence[str | Path], *, ids: Sequence[int] = (), final: bool = False, improvements: int = 0,
           run_set: int | None = None, within: str | None = None) -> Chosen:
    """Individuals of the stores: these ids, every run's final best, the N largest morphological improvements.

    Args:
        paths: The stores (ids are looked up in each).
        ids: Individual ids.
        final: Add the final best of every run.
        improvements: Add the parent and child of the N largest morphological improvements of each store.
        run_set: Only runs of this run set (an id of another run set is refused).
        within: Add the pairs of this kind taken within runs (:func:`within_run_pairs`).

    Raises:
        InputError: If nothing is chosen, or the individuals are of different problems (the message
            names the run sets and suggests ``--run-set``).
    """
    check_run_set(paths, run_set)
    picked: list[tuple[str, Individual]] = []
    pairs: list[tuple[str, Individual, Individual]] = []
    descriptions: dict[str, int | str] = {}
    first: tuple[str, int] | None = None
    for path in map(str, paths):
        with Lineage(path) as lin:
            mine = [in_run_set(lin, lin.individual(i), run_set) for i in ids]
            if final:
                mine += final_bests(lin, run_set)
            steps = [(a, b) for a, b, _ in morphological_steps(lin, run_set)[:improvements]] if improvements else []
            steps += within_run_pairs(lin, within, run_set) if within else []
            pairs += [(path, a, b) for a, b in steps]
            for ind in mine + [x for a, b in steps for x in (a, b)]:
                descriptions.setdefault(json.dumps(lin.problem(ind.run), sort_keys=True), lin.group(ind.run))
                if first is None:
                    first = (path, ind.run)
            picked += [(path, i) for i in mine]
    if first is None:
        raise InputError(f"{', '.join(map(str, paths))}: nothing to choose (no run holds an evaluated generation"
                         f"{'' if run_set is None else f' of run set {run_set}'}); evolve first")
    if len(descriptions) > 1:
        groups = sorted({str(g) for g in descriptions.values()})
        hint = ("choose one with --run-set " + " or --run-set ".join(groups)) if len(groups) > 1 else \
            "choose runs of one problem"
        raise InputError(f"the individuals come from runs of different problems ({', '.join(groups)}); {hint}")
    with Lineage(first[0]) as lin:
        problem = lin.rebuild(first[1])
    return Chosen(problem, tuple(picked), tuple(pairs))
