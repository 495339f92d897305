"""The evolution commands: ``landscape evolve``, ``landscape runs``, ``landscape replay``."""

from __future__ import annotations

import argparse
import json
import sqlite3
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from analyses.progress import progress_bar
from evolve.config import GAConfig
from evolve.executors import DaskExecutor, PoolExecutor, ProblemSpec, SerialExecutor, stored_problem_spec
from evolve.ga import GenerationStats, create_runs, evolve_run, extend_runs
from evolve.store import StoreError, blob_to_genome, open_store
from landscape.config import SimConfig
from landscape.problem import make_problem


class _RefusedError(ValueError):
    """A command refused before touching the store."""


def _spec_of_run(con: sqlite3.Connection, run: int) -> ProblemSpec:
    (problem_json,) = con.execute("SELECT problem FROM runs WHERE run = ?", (run,)).fetchone()
    return stored_problem_spec(json.loads(problem_json))


def add_executor_arguments(p: argparse.ArgumentParser, positive: Any) -> None:
    """Where evaluations run: ``--workers``, ``--scheduler`` or ``--dask-workers`` (see :func:`executor_for`)."""
    where = p.add_mutually_exclusive_group()
    where.add_argument("--workers", type=positive, default=1, help="local worker processes (default 1)")
    where.add_argument("--scheduler", metavar="ADDR", help="address of a running Dask scheduler")
    where.add_argument("--dask-workers", type=positive, metavar="N", help="start a local Dask cluster of N workers")


def executor_for(args: argparse.Namespace, spec: ProblemSpec) -> Any:
    """The executor the flags of :func:`add_executor_arguments` ask for."""
    if args.scheduler is not None:
        return DaskExecutor(spec, scheduler=args.scheduler)
    if args.dask_workers is not None:
        return DaskExecutor(spec, workers=args.dask_workers)
    if args.workers > 1:
        return PoolExecutor(spec, args.workers)
    return SerialExecutor(spec)


def add_ga_arguments(p: argparse.ArgumentParser, positive: Any, *, population: int, generations: int) -> None:
    """The GA's settings as flags; unset ones keep the paper's proportions (``GAConfig.scaled``)."""
    g = p.add_argument_group("genetic algorithm")
    g.add_argument("--population", type=positive, default=population, help=f"population (default {population})")
    g.add_argument("--generations", type=int, metavar="G",
                   help=f"generations after the initial one (default {generations}); with --resume, "
                        "raises the last generation of every run to G (exact: the longer run is the same run)")
    g.add_argument("--elites", type=positive, help="survivors per generation (default half the population)")
    g.add_argument("--crossover-pairs", type=int, metavar="N", help="one-point crossings per generation "
                   "(default 38/300 of the population); mutants fill the rest")
    g.add_argument("--tournament", type=positive, help="tournament size (default 3)")
    g.add_argument("--mutations", type=float, metavar="MEAN", help="mean point mutations per mutant (default 5)")
    g.add_argument("--steps", type=positive, help="maximum steps per evaluation (default 2000)")
    g.add_argument("--physics", action="append", default=[], metavar="KEY=VALUE",
                   help="override a SimConfig setting, e.g. --physics servo_force=40 (repeatable; stored with "
                        "the run)")
    p.set_defaults(default_generations=generations)


def _physics_value(key: str, text: str, default: Any) -> Any:
    if isinstance(default, bool):
        if text.lower() not in ("true", "false", "1", "0"):
            raise ValueError(f"--physics {key}={text}: expected true or false")
        return text.lower() in ("true", "1")
    try:
        return type(default)(text)
    except ValueError:
        raise ValueError(f"--physics {key}={text}: expected a {type(default).__name__}") from None


def sim_config_from_args(args: argparse.Namespace) -> SimConfig:
    """The physics of the flags: defaults, ``--steps``, then each ``--physics KEY=VALUE``."""
    base = SimConfig().to_dict()
    over: dict[str, Any] = {} if args.steps is None else {"max_steps": args.steps}
    for item in args.physics:
        key, sep, text = item.partition("=")
        if not sep or key not in base:
            raise ValueError(f"--physics {item!r}: expected KEY=VALUE with KEY one of {', '.join(sorted(base))}")
        over[key] = _physics_value(key, text, base[key])
    return SimConfig(**(base | over))


def ga_from_args(args: argparse.Namespace) -> GAConfig:
    """The GA config of the flags of :func:`add_ga_arguments`."""
    over: dict[str, Any] = {"generations": args.default_generations if args.generations is None else args.generations}
    for flag, name in (("elites", "elites"), ("crossover_pairs", "crossover_pairs"), ("tournament", "tournament"),
                       ("mutations", "mutations_mean")):
        if getattr(args, flag) is not None:
            over[name] = getattr(args, flag)
    return GAConfig.scaled(args.population, **over)


def resume_runs(con: sqlite3.Connection, args: argparse.Namespace) -> list[int]:
    """The runs a ``--resume`` continues, after raising their last generation if ``--generations`` asks."""
    if args.generations is not None:
        return extend_runs(con, [r for (r,) in con.execute("SELECT run FROM runs ORDER BY run")], args.generations)
    return [r for (r,) in con.execute("SELECT run FROM runs WHERE status != 'completed' ORDER BY run")]


def evolve_with_progress(con: sqlite3.Connection, runs: list[int], args: argparse.Namespace, path: Path) -> int:
    """Evolves runs of a store one after another with a progress bar; returns the exit status.

    One executor serves consecutive runs of the same problem. On Ctrl-C the running runs are
    marked stopped (their last committed generation stays) and the resume command is printed.
    """
    total = 0
    for r in runs:
        (ga_json, done) = con.execute("SELECT ga, generations_completed FROM runs WHERE run = ?", (r,)).fetchone()
        total += GAConfig(**json.loads(ga_json)).generations - done
    bar = progress_bar(total, "evolve", "gen")
    spent = [0, 0.0]

    def tick(s: GenerationStats) -> None:
        spent[0] += s.evaluations
        spent[1] += s.seconds
        bar.set_postfix_str(f"run {s.run} gen {s.generation} best {s.best:.2f} mean {s.mean:.2f} "
                            f"{spent[0] / max(spent[1], 1e-9):.0f} eval/s")
        bar.update(1)

    executor: Any = None
    current: ProblemSpec | None = None
    try:
        for r in runs:
            spec = _spec_of_run(con, r)
            if executor is None or spec != current:
                if executor is not None:
                    executor.close()
                executor, current = executor_for(args, spec), spec
            evolve_run(con, r, spec.build().layout, executor, on_generation=tick)
    except KeyboardInterrupt:
        with con:
            con.execute("UPDATE runs SET status = 'stopped' WHERE status = 'running'")
        bar.close()
        print(f"stopped; continue with: landscape {args.command} --db {path} --resume", file=sys.stderr)
        return 130
    finally:
        if executor is not None:
            executor.close()
    bar.close()
    return 0


def start_runs(args: argparse.Namespace, run_sets: Sequence[int]) -> tuple[sqlite3.Connection, list[int]]:
    """Opens the store as ``--resume``/``--force`` ask and returns it with the runs to evolve.

    A new store gets ``--runs`` runs of each run set; a resumed one, its unfinished runs
    (raised to ``--generations`` if given). The store is closed again if anything fails.
    """
    if args.resume and args.force:
        raise _RefusedError("--resume continues a store and --force replaces it; pass one of them")
    if not args.resume:  # everything the flags say is checked before the store is touched
        config = sim_config_from_args(args)
        ga = ga_from_args(args)
        problems = [make_problem(s, config) for s in run_sets]
    con = open_store(Path(args.db), mode="append" if args.resume else "overwrite" if args.force else "create")
    try:
        if args.resume:
            return con, resume_runs(con, args)
        runs: list[int] = []
        for s, problem in zip(run_sets, problems, strict=True):
            runs += create_runs(con, args.runs, run_set=s, seed=args.seed, problem=problem.describe(), ga=ga)
        return con, runs
    except BaseException:
        con.close()
        raise


def cmd_evolve(args: argparse.Namespace) -> int:
    """Evolves (or resumes) runs of one run set into a lineage store."""
    path = Path(args.db)
    con, runs = start_runs(args, [args.run_set])
    try:
        if not runs:
            print(f"{path}: every run is completed; nothing to resume")
            return 0
        code = evolve_with_progress(con, runs, args, path)
        if code:
            return code
        _print_runs(con, runs)
    finally:
        con.close()
    return 0


def _run_rows(con: sqlite3.Connection, runs: list[int] | None = None) -> list[dict[str, Any]]:
    out = []
    for run, run_set, seed, status, done, seconds in con.execute(
            "SELECT run, run_set, seed, status, generations_completed, seconds FROM runs ORDER BY run"):
        if runs is not None and run not in runs:
            continue
        best = con.execute(
            "SELECT i.id, i.fitness, i.steps, i.halt, i.gait FROM populations p JOIN individuals i "
            "ON i.id = p.individual WHERE p.run = ? AND p.generation = ? AND p.rank = 0", (run, done)).fetchone()
        row: dict[str, Any] = {"run": run, "run_set": run_set, "seed": seed, "status": status,
                               "generations_completed": done, "seconds": seconds,
                               "best_individual": None, "best_fitness": None}
        if best is not None:
            gait = json.loads(best[4]) if best[4] else None
            row.update(best_individual=best[0], best_fitness=best[1], best_steps=best[2], best_halt=best[3],
                       best_alternating_touchdowns=None if gait is None else gait["alternating_touchdowns"],
                       best_steps_upright=None if gait is None else gait["steps_upright"])
        out.append(row)
    return out


def _print_runs(con: sqlite3.Connection, runs: list[int] | None = None) -> None:
    rows = _run_rows(con, runs)
    print("run  set  seed  status     gens  best id   best     steps  halt             alt  upright")
    for r in rows:
        if r["best_individual"] is None:
            print(f"{r['run']:<4} {r['run_set']:<4} {r['seed']:<5} {r['status']:<10} {r['generations_completed']:<5}")
            continue
        print(f"{r['run']:<4} {r['run_set']:<4} {r['seed']:<5} {r['status']:<10} {r['generations_completed']:<5} "
              f"{r['best_individual']:<9} {r['best_fitness']:<8.3f} {r['best_steps']:<6} {r['best_halt']:<16} "
              f"{r['best_alternating_touchdowns']!s:<4} {r['best_steps_upright']}")


def cmd_runs(args: argparse.Namespace) -> int:
    """Lists the runs of a store."""
    con = open_store(args.db, mode="read")
    try:
        if args.json:
            print(json.dumps(_run_rows(con), indent=2))
        else:
            _print_runs(con)
    finally:
        con.close()
    return 0


def cmd_replay(args: argparse.Namespace) -> int:
    """Re-simulates one logged individual and compares with its logged fitness."""
    from analyses.cli import _write_trajectory

    con = open_store(args.db, mode="read")
    try:
        row = con.execute("SELECT run, genome, fitness, steps, halt FROM individuals WHERE id = ?",
                          (args.individual,)).fetchone()
        if row is None:
            (n,) = con.execute("SELECT COUNT(*) FROM individuals").fetchone()
            raise _RefusedError(f"no individual {args.individual} in {args.db} (ids run from 0 to {n - 1})")
        run, blob, logged, steps, halt = row
        problem = _spec_of_run(con, run).build()
    finally:
        con.close()
    t = time.perf_counter()
    e = problem.evaluate(blob_to_genome(blob), trajectory=args.trajectory is not None)
    seconds = time.perf_counter() - t
    if args.trajectory is not None:
        _write_trajectory(Path(args.trajectory), e.trajectory)
    match = e.fitness == logged and e.steps == steps and e.halt == halt
    out = {"individual": args.individual, "run": run, "logged_fitness": logged, "replayed_fitness": e.fitness,
           "logged_steps": steps, "replayed_steps": e.steps, "logged_halt": halt, "replayed_halt": e.halt,
           "match": match, "seconds": seconds}
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        verdict = "identical" if match else "DIFFERENT"
        print(f"individual {args.individual} (run {run}): logged {logged!r}, replayed {e.fitness!r}: {verdict}")
    return 0 if match else 1


def add_commands(sub: Any, positive: Any, run_set: Any) -> None:
    """Registers the evolution commands on the CLI's subparsers."""
    p = sub.add_parser("evolve", help="evolve runs of a run set into a lineage store",
                       description="The paper's GA; every individual and mutation goes to an SQLite store.")
    p.add_argument("--run-set", type=run_set, default=2, help="1-4 (default 2)")
    p.add_argument("--runs", type=positive, default=1, help="independent runs (seeds derived from --seed)")
    add_ga_arguments(p, positive, population=300, generations=299)
    p.add_argument("--seed", type=int, default=0, help="experiment seed (default 0)")
    add_executor_arguments(p, positive)
    p.add_argument("--db", required=True, metavar="FILE", help="the lineage store (SQLite)")
    p.add_argument("--resume", action="store_true", help="continue the unfinished runs of an existing store")
    p.add_argument("--force", action="store_true", help="replace an existing store")
    p.set_defaults(func=cmd_evolve)

    p = sub.add_parser("runs", help="the runs of a lineage store", description="List the runs of a store.")
    p.add_argument("db", metavar="DB", help="the lineage store")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_runs)

    p = sub.add_parser("replay", help="re-simulate a logged individual",
                       description="Re-simulate one individual with its run's stored physics and compare.")
    p.add_argument("db", metavar="DB", help="the lineage store")
    p.add_argument("--individual", type=int, required=True, metavar="ID", help="individual id")
    p.add_argument("--trajectory", metavar="OUT.csv", help="write the centre of mass path (ul) as CSV")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_replay)


__all__ = ["StoreError", "add_commands"]
