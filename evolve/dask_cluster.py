"""Evaluations on a Dask distributed cluster: an existing scheduler, or a local cluster of processes.

Dask reruns the tasks of a worker that disappears on the workers that remain (and a local
cluster's nanny starts a new one); a new worker is a new process, so it passes the canary check
before its first result counts. A task that keeps killing its workers fails with Dask's
``KilledWorker``, which :meth:`DaskExecutor.map` turns into one line.

A Dask nanny starts its worker with ``MALLOC_TRIM_THRESHOLD_=65536`` (its config
``distributed.nanny.pre-spawn-environ``), which makes glibc hand freed memory back to the system
at once. An evaluation builds and frees a whole world, so under that setting a worker evaluated
random genomes at about half the speed of a plain process (docs/physics.md, section dask). The
local cluster starts its workers without it; workers of an existing scheduler should be started
so too (``MALLOC_TRIM_THRESHOLD_`` unset in the environment of ``dask worker``, or the same config
key emptied).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from evolve.pool import WorkersDiedError
from evolve.workers import canary_fitness, chunks, evaluate_chunk, worker_description
from landscape.errors import InputError
from landscape.evaluation import Evaluation
from landscape.problem import Problem


class DaskExecutor:
    """A Dask distributed cluster: an existing scheduler, or a local cluster of processes.

    Args:
        problem: The problem (its workers rebuild it from its description).
        scheduler: Address of an existing scheduler (``tcp://host:8786``), or ``None`` for a
            local cluster of ``workers`` single-threaded processes.
        workers: Workers of the local cluster.
        chunks_per_worker: Tasks per worker per map; more balances better, fewer costs less. 8,
            not the pool's 4: Dask's scheduler balances by stealing, which needs tasks to steal
            (4 gave 1.65x where 8 gave 1.80x; docs/physics.md, section dask).
    """

    def __init__(self, problem: Problem, *, scheduler: str | None = None, workers: int = 2,
                 chunks_per_worker: int = 8) -> None:
        try:
            from dask.distributed import Client, LocalCluster
        except ImportError:
            raise InputError("Dask is not installed; install it with: pip install 'landscape[dask]'") from None
        self.description = worker_description(problem)
        self.expected = canary_fitness(problem)
        self._cluster = None
        if scheduler is None:
            import dask

            key = "distributed.nanny.pre-spawn-environ"
            environ = {k: v for k, v in dask.config.get(key, {}).items() if k != "MALLOC_TRIM_THRESHOLD_"}
            with dask.config.set({key: environ}):  # each nanny keeps what it read, for its restarts too
                # ":0", not None: the scheduler's HTTP server starts either way, and with None it asks
                # for 8787 and warns when another cluster (another study) already has it
                self._cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                             dashboard_address=":0")
            self._client = Client(self._cluster)
        else:
            self._client = Client(scheduler)
        self.workers = max(1, len(self._client.scheduler_info()["workers"]))
        self.chunks_per_worker = chunks_per_worker

    def map(self, genomes: Sequence[np.ndarray]) -> list[Evaluation]:
        """Evaluates every genome on the cluster.

        Raises:
            WorkersDiedError: If a task killed every worker Dask allowed it (``KilledWorker``).
        """
        from distributed import KilledWorker

        tasks = chunks(genomes, self.workers * self.chunks_per_worker)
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
