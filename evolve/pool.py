"""A local pool of worker processes that survives the death of a worker and stops on Ctrl-C.

Built on :class:`concurrent.futures.ProcessPoolExecutor` (spawned processes, each with its own
pybullet client), which notices a worker that dies (killed, out of memory) and fails the tasks
in flight, where :class:`multiprocessing.pool.Pool` would wait for them forever. Evaluation is
deterministic, so the pool is then replaced and the unfinished tasks are run again: the results
cannot change; a worker that dies while its pool starts is replaced the same way. A pool whose
workers keep dying stops with one line naming the cause.

Workers ignore SIGINT: Ctrl-C reaches the whole process group, and only the coordinator
decides, marks its runs stopped and :meth:`PoolExecutor.terminate` kills the workers at once.
Workers exit on their own when the coordinator dies (even by SIGKILL): no orphan is left.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import signal
import sys
import threading
from collections.abc import Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from evolve.workers import canary_fitness, chunks, evaluate_chunk, start_worker, worker_description
from landscape.evaluation import Evaluation
from landscape.problem import Problem


@contextmanager
def _sigint_held() -> Iterator[None]:
    """SIGINT blocked while worker processes are spawned: a Ctrl-C meanwhile waits, for them and for us.

    A spawned child inherits the signal mask across fork and exec, so a Ctrl-C that reaches the
    process group before a worker's initializer has run stays pending there, and the initializer
    discards it as it ignores SIGINT (:func:`evolve.workers.ignore_interrupts`). Here it stays
    pending too, and reaches the coordinator's handler when the mask is restored. Only blocking is
    relied on: whether an ignored signal stays pending while blocked differs between kernels (a
    CI machine dropped it). The block is this thread's (threads started meanwhile, as the pool's
    manager, inherit it); a Ctrl-C the kernel gives another thread already running is not held.
    """
    blocked = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, blocked)


class WorkersDiedError(RuntimeError):
    """Worker processes kept dying; the message names the likely causes."""


def _likely_cause() -> str:
    """Why workers die: a script of the user's without a main guard, or else killed or out of memory.

    Spawned workers import the coordinator's ``__main__`` again; a script that starts an
    evaluator at its top level then starts one in every worker, and each worker dies of it.
    """
    main = sys.modules.get("__main__")
    script = getattr(main, "__file__", None)
    if script and not getattr(main, "__spec__", None):  # a script run as a file, not `python -m` or the CLI
        return (f"if {Path(script).name} starts workers at its top level, put that code under "
                "'if __name__ == \"__main__\":' (each spawned worker imports the script again); else killed, or "
                "out of memory?")
    return "killed, or out of memory?"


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

    def __init__(self, problem: Problem, workers: int, *, chunks_per_worker: int = 4, replacements: int = 3) -> None:
        if workers < 1:
            raise ValueError(f"workers is {workers}; expected at least 1")
        self.description = worker_description(problem)
        self.workers = workers
        self.chunks = workers * chunks_per_worker
        self.replacements = replacements
        self.replaced = 0
        self.expected = canary_fitness(problem)
        self._pool, _ = self._start(0)

    def _start(self, deaths: int) -> tuple[ProcessPoolExecutor, int]:
        """A new pool whose every worker has started, and the deaths counted so far (this one's included).

        A worker that dies while its pool starts (before it has taken a task) is replaced as one
        that dies on a task is: the pool is started again, the death counting against the same
        ``replacements``.

        Raises:
            WorkersDiedError: If workers died more than ``replacements`` times.
        """
        while True:
            try:
                return self._spawn(), deaths
            except BrokenProcessPool:
                deaths += 1
                if deaths > self.replacements:
                    raise WorkersDiedError(f"worker processes died {deaths} times while starting ({_likely_cause()}); "
                                           "free memory or use fewer --workers") from None
                self.replaced += 1

    def _spawn(self) -> ProcessPoolExecutor:
        """A new pool, every worker started while SIGINT is blocked (spawned children inherit the mask).

        Workers watch this process and exit when it is gone (:func:`evolve.workers.start_worker`).
        A Ctrl-C that arrives meanwhile is held, and raised once the coordinator's handler is back.

        Raises:
            BrokenProcessPool: If a worker died before every worker answered.
        """
        interrupted: list[int] = []
        previous = signal.signal(signal.SIGINT, lambda *_: interrupted.append(1))
        pool = None
        lasting = threading.current_thread() is threading.main_thread()  # the workers' parent thread
        try:
            with _sigint_held():
                pool = ProcessPoolExecutor(self.workers, mp_context=mp.get_context("spawn"), initializer=start_worker,
                                           initargs=(os.getpid(), lasting))
                warm = [pool.submit(int, 0) for _ in range(self.workers)]  # start every worker now
            for f in warm:
                f.result()
        except (BrokenProcessPool, OSError, ValueError) as error:
            # A worker that dies during the submits can break the pool between submit()'s check and
            # its spawn of the next worker, whose queue is then closed: the same death, seen late
            # (as OSError, or as ValueError "bad value(s) in fds_to_keep" from the closed pipe).
            broken = pool is not None and bool(pool._broken)
            if pool is not None:
                _kill(pool)
            if not isinstance(error, BrokenProcessPool) and not broken:
                raise
            raise BrokenProcessPool("a worker died while the pool started") from error
        except BaseException:
            if pool is not None:
                _kill(pool)
            raise
        finally:
            signal.signal(signal.SIGINT, previous)
        if interrupted:
            _kill(pool)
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
        deaths = 0
        while True:
            futures = {self._pool.submit(evaluate_chunk, self.description, self.expected, tasks[i]): i
                       for i in range(len(tasks)) if i not in done}
            try:
                for f in as_completed(futures):
                    done[futures[f]] = f.result()
                return [e for i in range(len(tasks)) for e in done[i]]
            except BrokenProcessPool:
                self.terminate()
                deaths += 1
                if deaths > self.replacements:
                    break
                self.replaced += 1
                self._pool, deaths = self._start(deaths)
        raise WorkersDiedError(f"worker processes died {deaths} times while evaluating one batch ({_likely_cause()}); "
                               "the store keeps every finished generation: free memory or use fewer --workers, then "
                               "pass --resume")

    def close(self) -> None:
        """Stops the workers after their tasks."""
        self._pool.shutdown(wait=True)

    def terminate(self) -> None:
        """Kills the workers now (Ctrl-C, or a broken pool) and waits until they are gone."""
        _kill(self._pool)


def _kill(pool: ProcessPoolExecutor) -> None:
    """Kills a pool's workers now and waits until they are gone (none is left a zombie)."""
    processes = list((pool._processes or {}).values())  # None once the pool broke
    for p in processes:
        if p.is_alive():
            p.kill()
    pool.shutdown(wait=False, cancel_futures=True)
    for p in processes:
        p.join(timeout=5)
