"""A Dask worker that disappears mid-batch changes nothing: its tasks run again, on workers that pass the canary."""

import os
import signal
import threading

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
