"""Where evaluations run: in this process, in a local process pool, or on a Dask cluster.

Every executor maps genomes to evaluations in order, so the GA sees the same results whatever
runs them. The serial executor evaluates the problem it is given; workers rebuild their own
problem (and so their own pybullet client) from its description (:func:`landscape.rebuild`), and
before their first evaluation each evaluates a canary genome and must reproduce the
coordinator's fitness to the last bit; a worker that does not is refused. :class:`Where` names an
executor (the command line's ``--workers``, ``--scheduler``, ``--dask-workers``) and starts it.
"""

from __future__ import annotations

import json
import multiprocessing as mp
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np

from landscape.errors import InputError
from landscape.evaluation import Evaluation
from landscape.registry import normalize, rebuild


def worker_description(problem: Any) -> dict[str, Any]:
    """The description workers rebuild the problem from, checked to name a factory.

    Raises:
        InputError: If the problem cannot be rebuilt in another process.
    """
    description = problem.describe()
    if normalize(description).get("factory") is None:
        raise InputError(f"problem {problem.name!r} cannot run on worker processes: it cannot be rebuilt from its "
                         "description; register its function with @landscape.register_function, or use one worker")
    return description


class CanaryError(RuntimeError):
    """A worker computed a different fitness for the canary genome than the coordinator."""


def canary_genome(length: int) -> np.ndarray:
    """A fixed genome every worker must evaluate to the coordinator's bits."""
    return np.random.default_rng(20011234).uniform(-1.0, 1.0, length)


_WORKER: dict[str, Any] = {}


def _worker_problem(description: dict[str, Any], expected: str) -> Any:
    """The problem of this worker process, rebuilt and canary-checked once per description."""
    key = json.dumps([description, expected], sort_keys=True)
    if _WORKER.get("key") != key:
        problem = rebuild(description)
        got = problem.evaluate(canary_genome(len(problem.layout))).fitness.hex()
        if got != expected:
            raise CanaryError(
                f"worker computed canary fitness {got}, the coordinator {expected}: this worker's pybullet or "
                "numpy build or CPU features differ from the coordinator's, so its results would not replay; "
                "install the same package versions on every worker"
            )
        _WORKER.update(key=key, problem=problem)
    return _WORKER["problem"]


def _evaluate_chunk(description: dict[str, Any], expected: str, genomes: list[np.ndarray]) -> list[Evaluation]:
    problem = _worker_problem(description, expected)
    return [problem.evaluate(g) for g in genomes]


class Executor(Protocol):
    """Maps genomes to evaluations, in order."""

    workers: int

    def map(self, genomes: Sequence[np.ndarray]) -> list[Evaluation]:
        """Evaluates every genome; the result is in the genomes' order."""

    def close(self) -> None:
        """Releases the workers."""


class SerialExecutor:
    """Evaluates the problem it is given, in this process."""

    workers = 1

    def __init__(self, problem: Any) -> None:
        self.problem = problem

    def map(self, genomes: Sequence[np.ndarray]) -> list[Evaluation]:
        """Evaluates every genome here."""
        return [self.problem.evaluate(g) for g in genomes]

    def close(self) -> None:
        """Nothing to release."""


def _chunks(genomes: Sequence[np.ndarray], n: int) -> list[list[np.ndarray]]:
    size = max(1, -(-len(genomes) // n))
    return [list(genomes[i:i + size]) for i in range(0, len(genomes), size)]


class PoolExecutor:
    """A local pool of worker processes, each with its own pybullet client.

    Args:
        problem: The problem (its workers rebuild it from its description).
        workers: Worker processes.
        chunks_per_worker: Tasks per worker per map; more balances better, fewer costs less.
    """

    def __init__(self, problem: Any, workers: int, *, chunks_per_worker: int = 4) -> None:
        if workers < 1:
            raise ValueError(f"workers is {workers}; expected at least 1")
        self.description = worker_description(problem)
        self.workers = workers
        self.chunks = workers * chunks_per_worker
        self.expected = problem.evaluate(canary_genome(len(problem.layout))).fitness.hex()
        self._pool = mp.get_context("spawn").Pool(workers)

    def map(self, genomes: Sequence[np.ndarray]) -> list[Evaluation]:
        """Evaluates every genome on the pool."""
        tasks = [(self.description, self.expected, c) for c in _chunks(genomes, self.chunks)]
        return [e for part in self._pool.starmap(_evaluate_chunk, tasks) for e in part]

    def close(self) -> None:
        """Stops the worker processes."""
        self._pool.close()
        self._pool.join()


class DaskExecutor:
    """A Dask distributed cluster: an existing scheduler, or a local cluster of processes.

    Args:
        problem: The problem (its workers rebuild it from its description).
        scheduler: Address of an existing scheduler (``tcp://host:8786``), or ``None`` for a
            local cluster of ``workers`` single-threaded processes.
        workers: Workers of the local cluster.
    """

    def __init__(self, problem: Any, *, scheduler: str | None = None, workers: int = 2) -> None:
        try:
            from dask.distributed import Client, LocalCluster
        except ImportError:
            raise InputError("Dask is not installed; install it with: pip install 'landscape[dask]'") from None
        self.description = worker_description(problem)
        self.expected = problem.evaluate(canary_genome(len(problem.layout))).fitness.hex()
        self._cluster = None
        if scheduler is None:
            self._cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                         dashboard_address=None)
            self._client = Client(self._cluster)
        else:
            self._client = Client(scheduler)
        self.workers = max(1, len(self._client.scheduler_info()["workers"]))

    def map(self, genomes: Sequence[np.ndarray]) -> list[Evaluation]:
        """Evaluates every genome on the cluster."""
        chunks = _chunks(genomes, self.workers * 4)
        futures = [self._client.submit(_evaluate_chunk, self.description, self.expected, c, pure=False) for c in chunks]
        return [e for part in self._client.gather(futures) for e in part]

    def close(self) -> None:
        """Disconnects, and stops the local cluster if this executor started it."""
        self._client.close()
        if self._cluster is not None:
            self._cluster.close()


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

    def start(self, problem: Any) -> Executor:
        """Starts the executor these settings name, for ``problem``."""
        if self.scheduler is not None:
            return DaskExecutor(problem, scheduler=self.scheduler)
        if self.dask_workers is not None:
            return DaskExecutor(problem, workers=self.dask_workers)
        if self.workers > 1:
            return PoolExecutor(problem, self.workers)
        return SerialExecutor(problem)
