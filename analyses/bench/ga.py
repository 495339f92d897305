"""The GA side of ``landscape bench``: what the GA costs beside its evaluations, and parallel speed-up.

One small evolution (same seed, same config) is run again and again into fresh temporary
stores: serially, on a local process pool, and on a Dask local cluster, in turn, so that a
burst of load elsewhere on the machine falls on all of them alike. For each run:

* **wall** is the whole of :func:`evolve.evolve_run`: reading the parents back from the store,
  breeding, evaluating, writing and committing each generation.
* **evaluation** is the time inside the executor's ``map`` (for the pool and Dask this includes
  sending genomes and results between processes).
* **bookkeeping** is wall minus evaluation: the GA and its logging, the cost of keeping the
  complete lineage log.

Executors are started (and their canaries checked) once, before the timed runs; the start-up
time is reported apart, since a real run pays it once. Medians over the repeats are reported,
and each speed-up is the median of per-repeat ratios of serial wall time to parallel wall time.
Every store's content digest is compared with the serial one: the lineages must be identical.
"""

from __future__ import annotations

import tempfile
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from evolve.config import GAConfig
from evolve.executors import DaskExecutor, PoolExecutor, SerialExecutor
from evolve.ga import GenerationStats, evolve_run
from evolve.runs import create_runs
from evolve.store import content_digest, open_store
from landscape.problem import Problem


@dataclass(frozen=True)
class ExecutorBench:
    """One executor's measurement.

    Attributes:
        executor: ``serial``, ``pool`` or ``dask``.
        workers: Its worker processes.
        startup_s: Time to start it and warm every worker (canary included), s.
        wall_s: Median wall time of the evolution, s.
        evaluation_s: Median time inside ``map``, s.
        bookkeeping_share: Median of (wall - evaluation) / wall: the GA and its logging.
        checkpoint_share: Median of checkpoint time / wall: copying each committed generation
            from the ``-wal`` into the ``.db`` file (part of the bookkeeping).
        evaluations_per_s: Evaluations over the median wall time.
        speedup: Median over repeats of serial wall time over this executor's wall time.
        identical: Whether every one of its stores had the serial store's content digest.
    """

    executor: str
    workers: int
    startup_s: float
    wall_s: float
    evaluation_s: float
    bookkeeping_share: float
    checkpoint_share: float
    evaluations_per_s: float
    speedup: float
    identical: bool


@dataclass(frozen=True)
class GABench:
    """The GA benchmark: one evolution, run on each executor.

    Attributes:
        problem: The problem's name.
        population: Population size.
        generations: Generations after the initial one.
        evaluations: Evaluations in one evolution.
        steps: Physics steps in one evolution.
        repeats: Timed evolutions per executor.
        executors: One measurement per executor, serial first.
    """

    problem: str
    population: int
    generations: int
    evaluations: int
    steps: int
    repeats: int
    executors: tuple[ExecutorBench, ...]

    def to_dict(self) -> dict[str, Any]:
        """The fields as a JSON-ready dict."""
        return asdict(self)


def _evolve_once(problem: Problem, ga: GAConfig, executor: Any, directory: Path, seed: int) -> dict[str, Any]:
    path = directory / f"bench-{time.perf_counter_ns()}.db"
    con = open_store(path, mode="create")
    try:
        (run,) = create_runs(con, 1, seed=seed, problem=problem.describe(), ga=ga)
        stats: list[GenerationStats] = []
        clock = time.perf_counter
        t = clock()
        evolve_run(con, run, problem.layout, executor, on_generation=stats.append)
        wall = clock() - t
        (steps,) = con.execute("SELECT SUM(steps) FROM individuals").fetchone()
        digest = content_digest(con)
    finally:
        con.close()
    for suffix in ("", "-wal", "-shm"):
        Path(str(path) + suffix).unlink(missing_ok=True)
    return {"wall": wall, "evaluation": sum(s.seconds for s in stats),
            "checkpoint": sum(s.checkpoint_seconds for s in stats),
            "evaluations": sum(s.evaluations for s in stats), "steps": int(steps), "digest": digest}


def _start(name: str, problem: Problem, workers: int) -> Any:
    if name == "serial":
        return SerialExecutor(problem)
    if name == "pool":
        return PoolExecutor(problem, workers)
    return DaskExecutor(problem, workers=workers)


def bench_ga(
    problem: Problem,
    ga: GAConfig,
    *,
    workers: int = 2,
    repeats: int = 3,
    seed: int = 0,
    executors: tuple[str, ...] = ("serial", "pool", "dask"),
    progress: Callable[[int], None] | None = None,
) -> GABench:
    """Runs the same evolution on each executor and measures bookkeeping and speed-up.

    Args:
        problem: The problem (the pool's and Dask's workers rebuild it from its description).
        ga: The GA configuration of the evolution.
        workers: Workers of the pool and of the Dask cluster.
        repeats: Timed evolutions per executor (interleaved across executors).
        seed: The evolution's seed.
        executors: Which executors to measure; ``serial`` is always measured first.
        progress: Called with 1 after each timed evolution.

    Returns:
        The measurement.
    """
    names = ("serial", *[n for n in executors if n != "serial"])
    started: dict[str, Any] = {}
    startup: dict[str, float] = {}
    rng = np.random.default_rng(seed)
    warm = [problem.layout.random(rng) for _ in range(8 * workers)]
    results: dict[str, list[dict[str, Any]]] = {n: [] for n in names}
    try:
        for n in names:
            t = time.perf_counter()
            started[n] = _start(n, problem, workers)
            started[n].map(warm)
            startup[n] = time.perf_counter() - t
        with tempfile.TemporaryDirectory(prefix="landscape-bench-") as tmp:
            for _ in range(repeats):
                for n in names:
                    results[n].append(_evolve_once(problem, ga, started[n], Path(tmp), seed))
                    if progress is not None:
                        progress(1)
    finally:
        for ex in started.values():
            ex.close()
    serial = results["serial"]
    rows = []
    for n in names:
        rs = results[n]
        wall = float(np.median([r["wall"] for r in rs]))
        rows.append(ExecutorBench(
            executor=n,
            workers=1 if n == "serial" else started[n].workers,
            startup_s=startup[n],
            wall_s=wall,
            evaluation_s=float(np.median([r["evaluation"] for r in rs])),
            bookkeeping_share=float(np.median([(r["wall"] - r["evaluation"]) / r["wall"] for r in rs])),
            checkpoint_share=float(np.median([r["checkpoint"] / r["wall"] for r in rs])),
            evaluations_per_s=rs[0]["evaluations"] / wall,
            speedup=float(np.median([s["wall"] / r["wall"] for s, r in zip(serial, rs, strict=True)])),
            identical=all(r["digest"] == serial[0]["digest"] for r in rs),
        ))
    return GABench(problem=problem.name, population=ga.population, generations=ga.generations,
                   evaluations=serial[0]["evaluations"], steps=serial[0]["steps"], repeats=repeats,
                   executors=tuple(rows))


def format_ga_bench(b: GABench) -> str:
    """The measurement as a table."""
    lines = [f"{b.problem}: one evolution of population {b.population}, {b.generations} generations "
             f"({b.evaluations} evaluations, {b.steps} steps), median of {b.repeats} interleaved repeats",
             f"{'executor':<9} {'workers':>7} {'startup s':>9} {'wall s':>8} {'eval s':>8} {'bookkeeping':>11} "
             f"{'checkpoint':>10} {'evals/s':>8} {'speed-up':>8}  identical"]
    for r in b.executors:
        lines.append(f"{r.executor:<9} {r.workers:>7} {r.startup_s:>9.2f} {r.wall_s:>8.2f} {r.evaluation_s:>8.2f} "
                     f"{r.bookkeeping_share:>10.2%} {r.checkpoint_share:>10.3%} {r.evaluations_per_s:>8.1f} "
                     f"{r.speedup:>7.2f}x  "
                     f"{'yes' if r.identical else 'NO'}")
    return "\n".join(lines)
