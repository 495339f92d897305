"""Same seed and config, same store: serially, on a pool, on Dask, and across a SIGKILL."""

import os
import signal
import subprocess
import sys
import time

import pytest

from evolve import DaskExecutor, PoolExecutor, SerialExecutor
from tests.evolve.helpers import SPEC, dump, evolve_store


def test_serial_pool_and_dask_stores_are_identical(tmp_path):
    evolve_store(tmp_path / "serial.db", SerialExecutor(SPEC))
    pool = PoolExecutor(SPEC, 2)
    try:
        evolve_store(tmp_path / "pool.db", pool)
    finally:
        pool.close()
    pytest.importorskip("dask.distributed")
    dask = DaskExecutor(SPEC, workers=2)
    try:
        evolve_store(tmp_path / "dask.db", dask)
    finally:
        dask.close()
    serial = dump(tmp_path / "serial.db")
    assert serial["individuals"]
    assert dump(tmp_path / "pool.db") == serial
    assert dump(tmp_path / "dask.db") == serial


RUNNER = """
import sys
from evolve import GAConfig, SerialExecutor, create_runs, evolve_run, open_store
from tests.evolve.helpers import SPEC
path, mode = sys.argv[1], sys.argv[2]
ga = GAConfig.scaled(12, generations=8)
con = open_store(path, mode=mode)
problem = SPEC.build()
if mode == "create":
    create_runs(con, 1, run_set=2, seed=3, problem=problem.describe(), ga=ga)
def tick(stats):
    print(stats.generation, flush=True)
evolve_run(con, 0, problem.layout, SerialExecutor(SPEC), on_generation=tick)
"""


def test_sigkill_mid_run_then_resume_equals_an_unbroken_run(tmp_path):
    env = {**os.environ, "PYTHONPATH": os.getcwd()}
    whole = tmp_path / "whole.db"
    subprocess.run([sys.executable, "-c", RUNNER, str(whole), "create"], check=True, env=env, capture_output=True)
    broken = tmp_path / "broken.db"
    proc = subprocess.Popen([sys.executable, "-c", RUNNER, str(broken), "create"], env=env,
                            stdout=subprocess.PIPE, text=True)
    for line in proc.stdout:  # wait until generation 3 is committed, then kill mid-generation
        if line.strip() == "3":
            time.sleep(0.05)
            break
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    killed_at = dump(broken)["runs"][0][7]
    assert 3 <= killed_at < 8
    subprocess.run([sys.executable, "-c", RUNNER, str(broken), "append"], check=True, env=env, capture_output=True)
    assert dump(broken) == dump(whole)
