"""The pool survives a worker that dies, stops one that keeps dying in one line, and its workers ignore Ctrl-C."""

import os
import signal
import threading
import time

import numpy as np
import pytest

from evolve.pool import PoolExecutor, WorkersDiedError
from landscape import FunctionProblem, GenomeLayout, Locus, register_function

LAYOUT = GenomeLayout(tuple(Locus(f"x{i}", "control", -1.0, 1.0) for i in range(4)))


@register_function
def slow_bowl(g):
    """A bowl that takes 20 ms an evaluation: long enough to kill a worker in the middle of a batch."""
    time.sleep(0.02)
    return float(-g @ g)


@register_function
def deadly(g):
    """Kills the worker that evaluates it (a worker that runs out of memory, say)."""
    if np.all(g == 1.0):  # never the canary genome
        os.kill(os.getpid(), signal.SIGKILL)
    return 0.0


def _genomes(n):
    return [np.random.default_rng(i).uniform(-1, 1, 4) for i in range(n)]


def test_a_killed_worker_is_replaced_and_the_batch_comes_back_exact():
    problem = FunctionProblem(slow_bowl, LAYOUT, name="slow")
    genomes = _genomes(120)
    want = [problem.evaluate(g).fitness.hex() for g in genomes]
    pool = PoolExecutor(problem, 2)
    try:
        victim = pool.pids[0]
        threading.Timer(0.3, os.kill, (victim, signal.SIGKILL)).start()  # mid-batch: the batch takes ~1.2 s
        got = [e.fitness.hex() for e in pool.map(genomes)]
        assert pool.replaced == 1 and victim not in pool.pids and len(pool.pids) == 2
        assert got == want
        assert [e.fitness.hex() for e in pool.map(genomes[:10])] == want[:10]  # the new pool works on
    finally:
        pool.close()


def test_workers_that_keep_dying_stop_the_batch_in_one_line():
    problem = FunctionProblem(deadly, LAYOUT, name="deadly")
    pool = PoolExecutor(problem, 2, replacements=1)
    try:
        with pytest.raises(WorkersDiedError, match=r"died 2 times .* \(killed, or out of memory\?\)"):
            pool.map([np.ones(4)])
        assert pool.replaced == 1
    finally:
        pool.terminate()


def test_workers_ignore_sigint_and_terminate_leaves_none_behind():
    problem = FunctionProblem(slow_bowl, LAYOUT, name="slow")
    pool = PoolExecutor(problem, 2)
    pids = pool.pids
    for pid in pids:
        os.kill(pid, signal.SIGINT)
    assert [e.fitness for e in pool.map(_genomes(4))] == [problem.evaluate(g).fitness for g in _genomes(4)]
    pool.terminate()
    for pid in pids:
        with pytest.raises(ProcessLookupError):
            os.kill(pid, 0)
