"""Evaluations on a Dask distributed cluster: an existing scheduler, or a local cluster of processes.

Dask reruns the tasks of a worker that disappears on the workers that remain (and a local
cluster's nanny starts a new one); a new worker is a new process, so it passes the canary check
before its first result counts. A task that keeps killing its workers fails with Dask's
``KilledWorker``, which :meth:`DaskExecutor.map` turns into one line.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from evolve.pool import WorkersDiedError
from evolve.workers import canary_fitness, chunks, evaluate_chunk, worker_description
from landscape.errors import InputError
from landscape.evaluation import Evaluation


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
        self.expected = canary_fitness(problem)
        self._cluster = None
        if scheduler is None:
            self._cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                         dashboard_address=None)
            self._client = Client(self._cluster)
        else:
            self._client = Client(scheduler)
        self.workers = max(1, len(self._client.scheduler_info()["workers"]))

    def map(self, genomes: Sequence[np.ndarray]) -> list[Evaluation]:
        """Evaluates every genome on the cluster.

        Raises:
            WorkersDiedError: If a task killed every worker Dask allowed it (``KilledWorker``).
        """
        from distributed import KilledWorker

        tasks = chunks(genomes, self.workers * 4)
        futures = [self._client.submit(evaluate_chunk, self.description, self.expected, c, pure=False) for c in tasks]
        try:
            return [e for part in self._client.gather(futures) for e in part]
        except KilledWorker as exc:
            raise WorkersDiedError(f"Dask workers kept dying on one task ({exc}); killed, or out of memory? The "
                                   "store keeps every finished generation: pass --resume") from None

    def close(self) -> None:
        """Disconnects, and stops the local cluster if this executor started it."""
        self._client.close()
        if self._cluster is not None:
            self._cluster.close()

    def terminate(self) -> None:
        """Stops at once (Ctrl-C): the same as :meth:`close`, which does not wait for tasks."""
        self.close()
