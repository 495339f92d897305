"""What runs in a worker process: the problem rebuilt from its description, checked by a canary.

Before its first evaluation each worker names its numerics floor (:mod:`landscape.numerics`)
and evaluates a handful of canary genomes (two random, one of every gene at its low end
alternating with its high end, another random: bodies across each body locus's range, and for
run sets with blocks, two-part segments), and must reproduce the coordinator's floor and
fitnesses to the last bit; a worker that does not is refused (:class:`CanaryError`).
A replacement worker (after one died) is a new process and is checked again. A worker exits
on its own when its coordinator is gone (:func:`start_worker`).
"""

from __future__ import annotations

import ctypes
import json
import os
import signal
import sys
import threading
import time
from collections.abc import Sequence
from typing import Any

import numpy as np

from landscape.errors import InputError
from landscape.evaluation import Evaluation
from landscape.genome import GENE_HIGH, GENE_LOW
from landscape.numerics import numerics_floor
from landscape.problem import Problem
from landscape.registry import normalize, rebuild


def worker_description(problem: Problem) -> dict[str, Any]:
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
    """The first canary genome (the one canary of older versions)."""
    return np.random.default_rng(20011234).uniform(-1.0, 1.0, length)


def canary_genomes(length: int) -> list[np.ndarray]:
    """The fixed genomes every worker must evaluate to the coordinator's bits."""
    ends = np.where(np.arange(length) % 2 == 0, GENE_LOW, GENE_HIGH).astype(np.float64)
    return [canary_genome(length), np.random.default_rng(20011235).uniform(-1.0, 1.0, length), ends,
            np.random.default_rng(20011236).uniform(-1.0, 1.0, length)]


def canary_fitness(problem: Problem) -> str:
    """The floor and the canaries' fitnesses under ``problem``, as text (what every worker must reproduce)."""
    fitnesses = " ".join(problem.evaluate(g).fitness.hex() for g in canary_genomes(len(problem.layout)))
    return f"{numerics_floor()}: {fitnesses}"


_WORKER: dict[str, Any] = {}


def _worker_problem(description: dict[str, Any], expected: str) -> Any:
    """The problem of this worker process, rebuilt and canary-checked once per description."""
    key = json.dumps([description, expected], sort_keys=True)
    if _WORKER.get("key") != key:
        problem = rebuild(description)
        got = canary_fitness(problem)
        if got != expected:
            raise CanaryError(
                f"worker computed canary {got!r}, the coordinator {expected!r}: this worker's pybullet or numpy "
                "build or numerics floor (its C library's FMA variants) differ from the coordinator's, so its results "
                "would not replay; install the same package versions on every worker, on CPUs of the same floor"
            )
        _WORKER.update(key=key, problem=problem)
    return _WORKER["problem"]


def evaluate_chunk(description: dict[str, Any], expected: str, genomes: list[np.ndarray]) -> list[Evaluation]:
    """A worker's task: evaluate genomes of the described problem, in order."""
    problem = _worker_problem(description, expected)
    return [problem.evaluate(g) for g in genomes]


def ignore_interrupts() -> None:
    """A worker ignores Ctrl-C: the coordinator alone decides to stop, and stops the workers.

    The worker was spawned with SIGINT blocked (:func:`evolve.pool._sigint_held`); ignoring it
    discards a Ctrl-C pending since then, and only then is it unblocked.
    """
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})


PARENT_POLL_S = 0.5
"""How often a worker looks whether its coordinator is still there."""


def start_worker(parent: int, parent_thread_lasts: bool) -> None:
    """A pool worker's initializer: it ignores Ctrl-C, and exits as soon as its coordinator is gone.

    A coordinator killed by SIGKILL cannot stop its workers, and they would wait for tasks forever
    (each holding its pybullet client). On Linux the kernel kills the worker when its parent
    goes (``PR_SET_PDEATHSIG``), but only when the pool was started from the coordinator's main
    thread (``parent_thread_lasts``): the signal follows the thread that spawned the worker, not
    the process. Everywhere, a thread polls the parent's process id (a worker whose parent died
    is adopted by another process) every :data:`PARENT_POLL_S`.

    Args:
        parent: The coordinator's process id.
        parent_thread_lasts: Whether the thread that spawns this worker lives as long as the coordinator.
    """
    ignore_interrupts()
    if parent_thread_lasts and sys.platform.startswith("linux"):
        _kill_me_with_my_parent()
    if os.getppid() != parent:  # gone before the watch was set up
        os._exit(1)
    threading.Thread(target=_watch_parent, args=(parent,), daemon=True, name="watch-coordinator").start()


def _kill_me_with_my_parent() -> None:
    """Asks Linux to SIGKILL this process when the thread that spawned it ends (``prctl``)."""
    pr_set_pdeathsig = 1
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(pr_set_pdeathsig, signal.SIGKILL, 0, 0, 0)
    except (OSError, AttributeError):  # no prctl here: the watching thread still stops the worker
        pass


def _watch_parent(parent: int) -> None:
    while True:
        time.sleep(PARENT_POLL_S)
        if os.getppid() != parent:
            os._exit(1)


def chunks(genomes: Sequence[np.ndarray], n: int) -> list[list[np.ndarray]]:
    """The genomes cut into at most ``n`` consecutive tasks of nearly equal size."""
    size = max(1, -(-len(genomes) // n))
    return [list(genomes[i:i + size]) for i in range(0, len(genomes), size)]
