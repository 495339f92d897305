"""Same seed and config, same store: serially, on a pool, on Dask, and across a SIGKILL."""

import os
import signal
import subprocess
import sys
import time

import pytest

from evolve import DaskExecutor, PoolExecutor, SerialExecutor
from tests.evolve.helpers import BIPED, dump, evolve_store


@pytest.fixture(scope="module")
def serial_store(tmp_path_factory):
    path = tmp_path_factory.mktemp("exact") / "serial.db"
    evolve_store(path, SerialExecutor(BIPED))
    return dump(path)


def test_pool_store_equals_serial(tmp_path, serial_store):
    pool = PoolExecutor(BIPED, 2)
    try:
        evolve_store(tmp_path / "pool.db", pool)
    finally:
        pool.close()
    assert serial_store["individuals"]
    assert dump(tmp_path / "pool.db") == serial_store


def test_dask_local_cluster_store_equals_serial(tmp_path, serial_store):
    dask = DaskExecutor(BIPED, workers=2)
    try:
        assert dask.workers == 2
        evolve_store(tmp_path / "dask.db", dask)
    finally:
        dask.close()
    assert dump(tmp_path / "dask.db") == serial_store


RUNNER = """
import sys
from evolve import GAConfig, SerialExecutor, create_runs, evolve_run, open_store
from tests.evolve.helpers import BIPED
path, mode = sys.argv[1], sys.argv[2]
ga = GAConfig.scaled(12, generations=8)
con = open_store(path, mode=mode)
problem = BIPED
if mode == "create":
    create_runs(con, 1, seed=3, problem=problem.describe(), ga=ga)
def tick(stats):
    print(stats.generation, flush=True)
evolve_run(con, 0, problem.layout, SerialExecutor(BIPED), on_generation=tick)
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
    killed_at = dump(broken)["runs"][0][6]
    assert 3 <= killed_at < 8
    subprocess.run([sys.executable, "-c", RUNNER, str(broken), "append"], check=True, env=env, capture_output=True)
    assert dump(broken) == dump(whole)


def test_a_worker_that_misses_the_canary_is_refused():
    from evolve.workers import CanaryError, canary_fitness, canary_genome, evaluate_chunk

    right = canary_fitness(BIPED)
    first = BIPED.evaluate(canary_genome(len(BIPED.layout))).fitness.hex()
    assert evaluate_chunk(BIPED.describe(), right, [canary_genome(63)])[0].fitness.hex() == first
    with pytest.raises(CanaryError, match="differ from the coordinator"):
        evaluate_chunk(BIPED.describe(), right.replace(first, (1.5).hex()), [canary_genome(63)])


def test_a_worker_on_another_numerics_floor_is_refused(monkeypatch):
    import evolve.workers as workers

    right = workers.canary_fitness(BIPED)
    monkeypatch.setattr(workers, "numerics_floor", lambda: "libm 0123456789ab")
    workers._WORKER.clear()
    with pytest.raises(workers.CanaryError, match="numerics floor"):
        workers.evaluate_chunk(BIPED.describe(), right, [workers.canary_genome(63)])


def test_the_canaries_cover_the_body_loci_range_and_differ():
    from evolve.workers import canary_genomes
    from landscape.genome import GENE_HIGH, GENE_LOW

    genomes = canary_genomes(68)
    assert len(genomes) == 4 and len({g.tobytes() for g in genomes}) == 4
    assert genomes[2].min() == GENE_LOW and genomes[2].max() == GENE_HIGH


def test_extending_a_completed_run_equals_a_longer_run(tmp_path, serial_store):
    from dataclasses import replace

    from evolve import open_store
    from evolve.ga import evolve_run
    from evolve.runs import extend_runs
    from tests.evolve.helpers import GA

    short = tmp_path / "short.db"
    evolve_store(short, SerialExecutor(BIPED), ga=replace(GA, generations=2))
    con = open_store(short, mode="append")
    with pytest.raises(ValueError, match="cut it short"):
        extend_runs(con, [0], 1)
    assert extend_runs(con, [0], GA.generations) == [0]
    evolve_run(con, 0, BIPED.layout, SerialExecutor(BIPED))
    assert extend_runs(con, [0], GA.generations) == []
    con.close()
    assert dump(short) == serial_store
