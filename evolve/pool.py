"""A local pool of worker processes that survives the death of a worker and stops on Ctrl-C.

Built on :class:`concurrent.futures.ProcessPoolExecutor` (spawned processes, each with its own
pybullet client), which notices a worker that dies (killed, out of memory) and fails the tasks
in flight, where :class:`multiprocessing.pool.Pool` would wait for them forever. Evaluation is
deterministic, so the pool is then replaced and the unfinished tasks are run again: the results
cannot change. A pool whose workers keep dying stops with one line naming the cause.

Workers ignore SIGINT: Ctrl-C reaches the whole process group, and only the coordinator
decides, marks its runs stopped and :meth:`PoolExecutor.terminate` kills the workers at once.
"""

from __future__ import annotations

import multiprocessing as mp
import signal
from collections.abc import Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from contextlib import contextmanager
from typing import Any

import numpy as np

from evolve.workers import canary_fitness, chunks, evaluate_chunk, ignore_interrupts, worker_description
from landscape.evaluation import Evaluation


@contextmanager
def _sigint_ignored() -> Iterator[None]:
    """SIGINT ignored while worker processes are spawned, so that they inherit the disposition."""
    handler = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, handler)


class WorkersDiedError(RuntimeError):
    """Worker processes kept dying; the message names the likely causes."""


class PoolExecutor:
    """A local pool of worker processes, each with its own pybullet client.

    Args:
        problem: The problem (its workers rebuild it from its description).
        workers: Worker processes.
        chunks_per_worker: Tasks per worker per map; more balances better, fewer costs less.
        replacements: How many times one map may replace a pool whose worker died.

    Attributes:
        replaced: Pools replaced so far after a worker died.
    """

    def __init__(self, problem: Any, workers: int, *, chunks_per_worker: int = 4, replacements: int = 3) -> None:
        if workers < 1:
            raise ValueError(f"workers is {workers}; expected at least 1")
        self.description = worker_description(problem)
        self.workers = workers
        self.chunks = workers * chunks_per_worker
        self.replacements = replacements
        self.replaced = 0
        self.expected = canary_fitness(problem)
        self._pool = self._start()

    def _start(self) -> ProcessPoolExecutor:
        """A new pool, every worker started while SIGINT is ignored (spawned children inherit that).

        A Ctrl-C that arrives meanwhile is held, and raised once the coordinator's handler is back.
        """
        interrupted: list[int] = []
        previous = signal.signal(signal.SIGINT, lambda *_: interrupted.append(1))
        pool = None
        try:
            with _sigint_ignored():
                pool = ProcessPoolExecutor(self.workers, mp_context=mp.get_context("spawn"),
                                           initializer=ignore_interrupts)
                warm = [pool.submit(int, 0) for _ in range(self.workers)]  # start every worker now
            for f in warm:
                f.result()
        except BrokenProcessPool:
            if pool is not None:
                pool.shutdown(wait=False, cancel_futures=True)
            raise WorkersDiedError("a worker process died while starting (killed, or out of memory?); free memory "
                                   "or use fewer --workers") from None
        finally:
            signal.signal(signal.SIGINT, previous)
        if interrupted:
            pool.shutdown(wait=False, cancel_futures=True)
            raise KeyboardInterrupt
        return pool

    @property
    def pids(self) -> list[int]:
        """Process ids of the current workers."""
        return sorted(p.pid for p in (self._pool._processes or {}).values() if p.pid is not None)

    def map(self, genomes: Sequence[np.ndarray]) -> list[Evaluation]:
        """Evaluates every genome on the pool, replacing it if a worker dies.

        Raises:
            WorkersDiedError: If workers died more than ``replacements`` times in this map.
            CanaryError: If a worker does not reproduce the canary fitness.
        """
        tasks = chunks(genomes, self.chunks)
        done: dict[int, list[Evaluation]] = {}
        for attempt in range(self.replacements + 1):
            futures = {self._pool.submit(evaluate_chunk, self.description, self.expected, tasks[i]): i
                       for i in range(len(tasks)) if i not in done}
            try:
                for f in as_completed(futures):
                    done[futures[f]] = f.result()
                return [e for i in range(len(tasks)) for e in done[i]]
            except BrokenProcessPool:
                self.terminate()
                if attempt == self.replacements:
                    break
                self._pool = self._start()
                self.replaced += 1
        raise WorkersDiedError(f"worker processes died {self.replacements + 1} times while evaluating one batch "
                               "(killed, or out of memory?); the store keeps every finished generation: free "
                               "memory or use fewer --workers, then pass --resume")

    def close(self) -> None:
        """Stops the workers after their tasks."""
        self._pool.shutdown(wait=True)

    def terminate(self) -> None:
        """Kills the workers now (Ctrl-C, or a broken pool) and waits until they are gone."""
        processes = list((self._pool._processes or {}).values())  # None once the pool broke
        for p in processes:
            if p.is_alive():
                p.kill()
        self._pool.shutdown(wait=False, cancel_futures=True)
        for p in processes:
            p.join(timeout=5)
