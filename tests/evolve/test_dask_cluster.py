"""A Dask worker that disappears mid-batch changes nothing: its tasks run again, on workers that pass the canary;
a second local cluster starts without a word."""

import os
import signal
import socket
import threading
import warnings

import numpy as np

from evolve.dask_cluster import DaskExecutor
from landscape import FunctionProblem
from tests.evolve.test_pool import LAYOUT, slow_bowl


def test_a_killed_dask_worker_is_replaced_and_the_batch_comes_back_exact():
    problem = FunctionProblem(slow_bowl, LAYOUT, name="slow")
    genomes = [np.random.default_rng(i).uniform(-1, 1, 4) for i in range(120)]
    want = [problem.evaluate(g).fitness.hex() for g in genomes]
    dask = DaskExecutor(problem, workers=2)
    try:
        pids = list(dask._client.run(os.getpid).values())
        threading.Timer(0.3, os.kill, (pids[0], signal.SIGKILL)).start()
        assert [e.fitness.hex() for e in dask.map(genomes)] == want
        after = list(dask._client.run(os.getpid).values())
        assert pids[0] not in after
    finally:
        dask.close()


def test_a_local_cluster_starts_quietly_beside_another_one():
    """Two studies on one machine: the port of Dask's usual dashboard (8787) is taken, and nothing is said."""
    taken = socket.socket()
    try:
        try:
            taken.bind(("", 8787))
            taken.listen()
        except OSError:
            pass  # taken already, which is the case under test
        with warnings.catch_warnings(record=True) as said:
            warnings.simplefilter("always")
            dask = DaskExecutor(FunctionProblem(slow_bowl, LAYOUT, name="slow"), workers=1)
        dask.close()
        assert not [str(w.message) for w in said if "in use" in str(w.message)]
    finally:
        taken.close()
