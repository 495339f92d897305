"""Where evaluations run: in this process, in a local process pool, or on a Dask cluster.

Every executor maps genomes to evaluations in order, so the GA sees the same results whatever
runs them. Workers build their own problem (and so their own pybullet client) from a
:class:`ProblemSpec`, and before their first evaluation each evaluates a canary genome and must
reproduce the coordinator's fitness to the last bit; a worker that does not is refused.
"""

from __future__ import annotations

import multiprocessing as mp
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from landscape.config import SimConfig
from landscape.evaluation import Evaluation
from landscape.problem import make_problem


@dataclass(frozen=True)
class ProblemSpec:
    """A picklable recipe for a problem: a module-level factory and its arguments.

    Attributes:
        factory: A module-level callable returning the problem (e.g. ``landscape.make_problem``).
        args: Its positional arguments.
        kwargs: Its keyword arguments.
    """

    factory: Callable[..., Any]
    args: tuple[Any, ...] = ()
    kwargs: dict[str, Any] = field(default_factory=dict)

    def build(self) -> Any:
        """Makes the problem."""
        return self.factory(*self.args, **self.kwargs)


def stored_problem_spec(problem: dict[str, Any]) -> ProblemSpec:
    """The recipe of a run's problem from its stored description (run set and full physics)."""
    return ProblemSpec(make_problem, (problem["run_set"], SimConfig.from_dict(problem["config"])))


class CanaryError(RuntimeError):
    """A worker computed a different fitness for the canary genome than the coordinator."""


def canary_genome(length: int) -> np.ndarray:
    """A fixed genome every worker must evaluate to the coordinator's bits."""
    return np.random.default_rng(20011234).uniform(-1.0, 1.0, length)


_WORKER: dict[str, Any] = {}


def _worker_problem(spec: ProblemSpec, expected: str) -> Any:
    """The problem of this worker process, built and canary-checked once per spec."""
    key = repr((spec, expected))
    if _WORKER.get("key") != key:
        problem = spec.build()
        got = problem.evaluate(canary_genome(len(problem.layout))).fitness.hex()
        if got != expected:
            raise CanaryError(
                f"worker computed canary fitness {got}, the coordinator {expected}: this worker's pybullet or "
                "numpy build or CPU features differ from the coordinator's, so its results would not replay; "
                "install the same package versions on every worker"
            )
        _WORKER.update(key=key, problem=problem)
    return _WORKER["problem"]


def _evaluate_chunk(spec: ProblemSpec, expected: str, genomes: list[np.ndarray]) -> list[Evaluation]:
    problem = _worker_problem(spec, expected)
    return [problem.evaluate(g) for g in genomes]


class Executor(Protocol):
    """Maps genomes to evaluations, in order."""

    workers: int

    def map(self, genomes: Sequence[np.ndarray]) -> list[Evaluation]:
        """Evaluates every genome; the result is in the genomes' order."""

    def close(self) -> None:
        """Releases the workers."""


class SerialExecutor:
    """Evaluates in this process."""

    workers = 1

    def __init__(self, spec: ProblemSpec) -> None:
        self.problem = spec.build()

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
        spec: The problem recipe.
        workers: Worker processes.
        chunks_per_worker: Tasks per worker per map; more balances better, fewer costs less.
    """

    def __init__(self, spec: ProblemSpec, workers: int, *, chunks_per_worker: int = 4) -> None:
        if workers < 1:
            raise ValueError(f"workers is {workers}; expected at least 1")
        self.spec = spec
        self.workers = workers
        self.chunks = workers * chunks_per_worker
        problem = spec.build()
        self.expected = problem.evaluate(canary_genome(len(problem.layout))).fitness.hex()
        self._pool = mp.get_context("spawn").Pool(workers)

    def map(self, genomes: Sequence[np.ndarray]) -> list[Evaluation]:
        """Evaluates every genome on the pool."""
        tasks = [(self.spec, self.expected, c) for c in _chunks(genomes, self.chunks)]
        return [e for part in self._pool.starmap(_evaluate_chunk, tasks) for e in part]

    def close(self) -> None:
        """Stops the worker processes."""
        self._pool.close()
        self._pool.join()


class DaskExecutor:
    """A Dask distributed cluster: an existing scheduler, or a local cluster of processes.

    Args:
        spec: The problem recipe.
        scheduler: Address of an existing scheduler (``tcp://host:8786``), or ``None`` for a
            local cluster of ``workers`` single-threaded processes.
        workers: Workers of the local cluster.
    """

    def __init__(self, spec: ProblemSpec, *, scheduler: str | None = None, workers: int = 2) -> None:
        try:
            from dask.distributed import Client, LocalCluster
        except ImportError:
            raise ValueError("Dask is not installed; install it with: pip install 'landscape[dask]'") from None
        self.spec = spec
        problem = spec.build()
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
        futures = [self._client.submit(_evaluate_chunk, self.spec, self.expected, c, pure=False) for c in chunks]
        return [e for part in self._client.gather(futures) for e in part]

    def close(self) -> None:
        """Disconnects, and stops the local cluster if this executor started it."""
        self._client.close()
        if self._cluster is not None:
            self._cluster.close()
