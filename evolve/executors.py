"""Where evaluations run: in this process, in a local process pool, or on a Dask cluster.

Every executor maps genomes to evaluations in order, so the GA sees the same results whatever
runs them. The serial executor evaluates the problem it is given; the pool
(:mod:`evolve.pool`) and Dask (:mod:`evolve.dask_cluster`) run :mod:`evolve.workers`, which rebuild
the problem from its description and must reproduce a canary fitness to the bit. :class:`Where`
names an executor (the command line's ``--workers``, ``--scheduler``, ``--dask-workers``) and
starts it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from evolve.dask_cluster import DaskExecutor
from evolve.pool import PoolExecutor
from landscape.evaluation import Evaluation
from landscape.problem import Problem

__all__ = ["DaskExecutor", "Executor", "PoolExecutor", "SerialExecutor", "Where"]


class Executor(Protocol):
    """Maps genomes to evaluations, in order."""

    workers: int

    def map(self, genomes: Sequence[np.ndarray]) -> list[Evaluation]:
        """Evaluates every genome; the result is in the genomes' order."""

    def close(self) -> None:
        """Releases the workers after their tasks."""

    def terminate(self) -> None:
        """Stops the workers now (Ctrl-C): nothing they were doing is waited for."""


class SerialExecutor:
    """Evaluates the problem it is given, in this process."""

    workers = 1

    def __init__(self, problem: Problem) -> None:
        self.problem = problem

    def map(self, genomes: Sequence[np.ndarray]) -> list[Evaluation]:
        """Evaluates every genome here."""
        return [self.problem.evaluate(g) for g in genomes]

    def close(self) -> None:
        """Nothing to release."""

    def terminate(self) -> None:
        """Nothing to stop."""


@dataclass(frozen=True)
class Where:
    """Where evaluations run: the command line's executor flags, as a value.

    Attributes:
        workers: Local worker processes (1: in this process).
        scheduler: Address of a running Dask scheduler (``tcp://host:8786``), or ``None``.
        dask_workers: Workers of a local Dask cluster to start, or ``None``.
    """

    workers: int = 1
    scheduler: str | None = None
    dask_workers: int | None = None

    def start(self, problem: Problem) -> Executor:
        """Starts the executor these settings name, for ``problem``."""
        if self.scheduler is not None:
            return DaskExecutor(problem, scheduler=self.scheduler)
        if self.dask_workers is not None:
            return DaskExecutor(problem, workers=self.dask_workers)
        if self.workers > 1:
            return PoolExecutor(problem, self.workers)
        return SerialExecutor(problem)
