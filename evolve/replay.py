"""Every logged evaluation of a store simulated again: does this machine give the same bits?

A store is only as good as its replay: a knockout, a walk or a resumed run on another machine
starts from the logged fitnesses and must get them again. :func:`replay_stores` re-simulates
every individual of every run (clones once; no cache, so nothing is taken on trust) under the
run's stored problem and counts those whose fitness, steps, halt and gait come back to the bit.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

from evolve.evaluator import MEMORY, Evaluator
from evolve.executors import Where
from evolve.lineage import Lineage
from evolve.records import gait_to_dict
from landscape.numerics import numerics_floor


@dataclass(frozen=True)
class Mismatch:
    """A logged individual whose replay differs.

    Attributes:
        store: The store's path.
        individual: Its id.
        run: Its run.
        logged: Logged fitness, as hex.
        replayed: Replayed fitness, as hex.
        what: Which fields differ (``fitness``, ``steps``, ``halt``, ``gait``).
    """

    store: str
    individual: int
    run: int
    logged: str
    replayed: str
    what: tuple[str, ...]


@dataclass(frozen=True)
class ReplayCheck:
    """What replaying stores found.

    Attributes:
        stores: The stores, in the order given.
        individuals: Logged individuals compared.
        simulated: Distinct genomes simulated (clones share one simulation).
        identical: Individuals whose evaluation came back to the bit.
        mismatches: The others.
        seconds: Wall time.
        numerics: This machine's numerics floor (:func:`landscape.numerics.numerics_floor`).
    """

    stores: tuple[str, ...]
    individuals: int
    simulated: int
    identical: int
    mismatches: tuple[Mismatch, ...]
    seconds: float
    numerics: str


def replay_stores(paths: Sequence[str | Path], *, where: Where | None = None, run_set: int | None = None,
                  progress: Callable[[int], None] | None = None) -> ReplayCheck:
    """Re-simulates every logged individual of the stores and compares it with its log.

    Args:
        paths: Stores or archives (read only).
        where: The executor; results are the same bits for any.
        run_set: Only the runs of this run set.
        progress: Called with the number of individuals compared after each run.
    """
    t0 = time.perf_counter()
    total = identical = simulated = 0
    mismatches: list[Mismatch] = []
    for path in paths:
        with Lineage(path) as lin:
            for run in lin.evaluated_runs():
                if run_set is not None and lin.run_set(run) != run_set:
                    continue
                problem = lin.rebuild(run)
                logged = [lin.individual(int(i)) for i in lin.individuals(run)["id"]]
                with Evaluator(problem, MEMORY, where=where) as ev:
                    replayed = ev.evaluate([ind.genome for ind in logged])
                    simulated += ev.simulated
                for ind, e in zip(logged, replayed, strict=True):
                    what = tuple(name for name, a, b in (
                        ("fitness", e.fitness.hex(), float(ind.fitness).hex()), ("steps", e.steps, ind.steps),
                        ("halt", e.halt, ind.halt), ("gait", gait_to_dict(e.gait), ind.gait)) if a != b)
                    if what:
                        mismatches.append(Mismatch(str(path), ind.id, run, float(ind.fitness).hex(),
                                                   e.fitness.hex(), what))
                    else:
                        identical += 1
                total += len(logged)
                if progress is not None:
                    progress(total)
    return ReplayCheck(tuple(str(p) for p in paths), total, simulated, identical, tuple(mismatches),
                       time.perf_counter() - t0, numerics_floor())
