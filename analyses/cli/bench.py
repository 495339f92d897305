"""``landscape bench``: the evaluation loop against bare physics, the GA against its evaluations, solver fidelity."""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

import numpy as np

from analyses.bench.ga import bench_ga, format_ga_bench
from analyses.bench.simulation import bench_simulation
from analyses.cli.args import (
    add_physics_arguments,
    biped_of,
    check_output,
    check_stores,
    command_line,
    cpu_count,
    physics_overrides,
    progress,
    run_set,
    sim_config_of,
)
from analyses.cli.bounds import count, max_workers, seed, workers
from evolve.config import GAConfig
from landscape.biped.config import SimConfig
from landscape.errors import InputError

_EXECUTORS = ("serial", "pool", "dask")


def _executors(value: str) -> tuple[str, ...]:
    names = tuple(v.strip() for v in value.split(",") if v.strip())
    bad = [n for n in names if n not in _EXECUTORS]
    if bad or not names:
        raise argparse.ArgumentTypeError(f"{value!r}: pick from {', '.join(_EXECUTORS)}, comma-separated")
    return names


def _engines(value: str) -> tuple[str, ...]:
    names = tuple(dict.fromkeys(v.strip() for v in value.split(",") if v.strip()))
    bad = [n for n in names if n not in ("pybullet", "mujoco")]
    if bad or not names:
        raise argparse.ArgumentTypeError(f"{value!r}: pick from pybullet, mujoco, comma-separated")
    return names


def _print_simulation(result: Any, seed: int) -> None:
    print(f"{result.problem}: {result.genomes} random genomes (seed {seed}), {result.steps} steps a pass, "
          f"median of {result.repeats} interleaved passes")
    print(f"evaluation loop   {result.loop_steps_per_s:10.0f} steps/s")
    print(f"bare physics step {result.raw_steps_per_s:10.0f} steps/s")
    print(f"ratio             {result.ratio:10.3f}   (raw / loop time; 1.0 = no overhead; "
          f"{result.ratio_min:.3f}-{result.ratio_max:.3f} over passes)")
    print(f"overhead          {result.overhead_us:10.2f} us per step")
    print(f"world build       {result.build_ms:10.2f} ms per evaluation")
    print(f"evaluations       {result.evaluations_per_s:10.1f} per second (world building included)")


def _simulation(args: argparse.Namespace) -> dict[str, Any]:
    if args.engines is None:
        problem = biped_of(args, args.run_set)
        rng = np.random.default_rng(args.seed)
        genomes = [problem.layout.random(rng) for _ in range(args.genomes)]
        with progress(2 * args.genomes * args.repeats, "bench simulation", "eval") as bar:
            result = bench_simulation(problem, genomes, repeats=args.repeats, progress=bar.update)
        if not args.json:
            _print_simulation(result, args.seed)
        return result.to_dict()
    from analyses.bench.simulation import bench_engines
    from landscape.biped.problem import make_problem

    base = sim_config_of(args).to_dict()
    problems = []
    for engine in args.engines:
        try:
            problems.append(make_problem(args.run_set, SimConfig.from_dict(base | {"engine": engine})))
        except ValueError as exc:
            raise InputError(f"--engines {engine}: {exc}") from None
    rng = np.random.default_rng(args.seed)
    genomes = [problems[0].layout.random(rng) for _ in range(args.genomes)]
    n = len(problems)
    with progress(2 * n * args.genomes * args.repeats, "bench simulation", "eval") as bar:
        both = bench_engines(problems, genomes, repeats=args.repeats, progress=bar.update)
    if not args.json:
        for result in both.benches:
            _print_simulation(result, args.seed)
            print()
        first = args.engines[0]
        for engine, loop, raw, whole in zip(args.engines[1:], both.loop_ratio[1:], both.physics_ratio[1:],
                                            both.evaluation_ratio[1:], strict=True):
            print(f"{engine} against {first}, time per step (median over passes of the ratio within each; "
                  f"below 1 is faster): loop {loop:.3f}, bare physics {raw:.3f}, whole evaluations {whole:.3f}")
    return both.to_dict()


def _ga(args: argparse.Namespace) -> dict[str, Any]:
    names = args.executors
    if "dask" in names:
        try:
            import dask.distributed  # noqa: F401
        except ImportError:
            names = tuple(n for n in names if n != "dask")
            print("bench: Dask is not installed (pip install 'landscape[dask]'); measuring without it",
                  file=sys.stderr)
    problem = biped_of(args, args.run_set)
    ga = GAConfig.scaled(args.population, generations=args.generations)
    n_exec = len(set(names) | {"serial"})
    with progress(args.ga_repeats * n_exec, "bench ga", "run") as bar:
        result = bench_ga(problem, ga, workers=args.workers, repeats=args.ga_repeats, seed=args.seed,
                          executors=names, progress=bar.update)
    if not args.json:
        print(format_ga_bench(result))
    return result.to_dict()


def _candidate(value: str) -> tuple[str, list[str]]:
    name, sep, rest = value.partition(":")
    if not sep or not name.strip() or not rest.strip():
        raise argparse.ArgumentTypeError(f"{value!r}: expected NAME:KEY=VALUE[,KEY=VALUE...], "
                                         "e.g. pgs-40:solver_iterations=40")
    return name.strip(), [item.strip() for item in rest.split(",") if item.strip()]


_BASE_ONLY = ("max_steps", "time_step", "starts", "start_lean")
"""Settings a candidate may not change: the bench compares drives step by step and genomes by their
walker verdict at the base's length, so these belong to the base (``--steps``, ``--physics``)."""


def _rerender(args: argparse.Namespace) -> dict[str, Any]:
    """A saved fidelity report through today's renderer, no physics.

    The README keeps the measurement's command and machine (read from the README beside the
    summary: the summary's provenance never holds ``--machine``), the summary its numbers.
    """
    from analyses.bench.fidelity import format_fidelity_bench
    from analyses.bench.fidelity_report import read_fidelity_report

    measuring = [flag for flag, given in (("--store", args.store), ("--candidate", args.candidate),
                                          ("--machine", args.machine is not None)) if given]
    if measuring:
        raise InputError(f"--from-summary re-renders a saved measurement; {', '.join(measuring)} belong to a new one")
    if args.figure is not None:
        check_output(args.figure, directory=False, flag="--figure")
    if args.report is not None:
        check_output(args.report, directory=True, flag="--report")
    saved = read_fidelity_report(args.from_summary)  # everything read and checked before anything is written
    if not args.json:
        print(format_fidelity_bench(saved.bench))
    if args.figure is not None:
        from analyses.bench.tradeoff import plot_tradeoff

        plot_tradeoff(saved.bench, args.figure)
    if args.report is not None:
        from analyses.bench.fidelity_report import write_fidelity_report

        write_fidelity_report(saved.bench, args.report, command=saved.command, cores=saved.machine)
    return saved.bench.to_dict()


def _fidelity(args: argparse.Namespace) -> dict[str, Any]:
    from analyses.bench.fidelity import Candidate, bench_fidelity, candidates_of, format_fidelity_bench, timed_rows
    from analyses.bench.mix import evolved_genomes, random_genomes
    from analyses.bench.servo import DRIVES

    if args.from_summary is not None:
        return _rerender(args)
    check_stores(args.store)
    if args.figure is not None:
        check_output(args.figure, directory=False, flag="--figure")
    if args.report is not None:
        check_output(args.report, directory=True, flag="--report")
    base = sim_config_of(args)
    candidates = list(candidates_of(base))
    for name, items in args.candidate:  # KEY=VALUE items through the same parser as --physics
        try:
            over = physics_overrides(argparse.Namespace(steps=None, physics=items))
            fixed = sorted(set(over) & set(_BASE_ONLY))
            if fixed:
                raise InputError(f"{', '.join(fixed)} cannot differ between settings; set it for all with --steps "
                                 "or --physics")
            SimConfig(**(base.to_dict() | over))
        except (InputError, ValueError) as exc:
            raise InputError(f"--candidate {name}: {str(exc).removeprefix('--physics ')}") from None
        candidates.append(Candidate(name, over))
    mix = random_genomes(args.random, seed=args.seed) + evolved_genomes(args.store, per_run=args.per_run)
    if not mix:
        raise InputError("the mix is empty: give --random 1 or more, or --store with evolved runs")
    n = len(timed_rows(base, candidates)) * (len(mix) * args.passes + len(DRIVES))
    with progress(n, "bench fidelity", "eval") as bar:
        result = bench_fidelity(base, mix, candidates=candidates, passes=args.passes, progress=bar.update)
    if not args.json:
        from analyses.bench.frontier import frontier_line

        print(format_fidelity_bench(result))
        print(frontier_line(result))
    if args.figure is not None:
        from analyses.bench.tradeoff import plot_tradeoff

        plot_tradeoff(result, args.figure)
    if args.report is not None:
        from analyses.bench.fidelity_report import write_fidelity_report

        write_fidelity_report(result, args.report, command=command_line(),
                              cores=args.machine or f"{cpu_count()} cores, nothing else running")
    return result.to_dict()


_PART_FLAGS: dict[str, dict[str, Any]] = {
    "simulation": {"genomes": 40, "repeats": 5, "engines": None},
    "ga": {"population": 100, "generations": 4, "workers": None, "executors": _EXECUTORS, "ga_repeats": 3},
    "fidelity": {"store": [], "random": 6, "per_run": 5, "passes": 2, "figure": None, "report": None,
                 "machine": None, "from_summary": None, "candidate": []},
    "slip": {"store": []},
    "chaos": {"store": [], "neighbours": 8},
    "crash": {"kills": 20, "worker_kills": 4},
}
"""Each part's own flags and their defaults (``None``: none); a flag given to a part not measured is refused,
never ignored."""


def _check_part_flags(args: argparse.Namespace) -> None:
    """Refuses a flag of a part not measured, then gives each flag not given its default.

    Raises:
        InputError: Naming the flag and the parts it belongs to.
    """
    parts = ("simulation", "ga") if args.part == "all" else (args.part,)
    for dest in sorted({d for flags in _PART_FLAGS.values() for d in flags}):
        if getattr(args, dest) is None:
            continue
        owners = [p for p, flags in _PART_FLAGS.items() if dest in flags]
        if not any(p in parts for p in owners):
            flag = "--" + dest.replace("_", "-")
            raise InputError(f"{flag} is a flag of --part {' or '.join(owners)}, not of --part {args.part}: drop it, "
                             f"or give --part {owners[0]}")
    for part in parts:
        for dest, value in _PART_FLAGS[part].items():
            if getattr(args, dest) is None:
                setattr(args, dest, value)
    if getattr(args, "workers", None) is None:
        args.workers = min(2, max_workers())


def run(args: argparse.Namespace) -> int:
    """Runs the chosen parts of the benchmark; JSON has one key per part."""
    if args.from_summary is not None and args.part != "fidelity":
        raise InputError("--from-summary re-renders a fidelity report: give --part fidelity")
    if args.engines is not None and args.part not in ("all", "simulation"):
        raise InputError(f"--engines sets the engines of the simulation part, not of --part {args.part}: give --part "
                         "simulation, or drop --engines (--physics engine=... sets the other parts' engine)")
    if args.part in ("slip", "chaos") and (args.physics or args.steps is not None):
        raise InputError(f"--part {args.part} evaluates each stored run under its own physics: drop --physics and "
                         "--steps")
    _check_part_flags(args)
    out: dict[str, Any] = {}
    if args.part in ("all", "simulation"):
        out["simulation"] = _simulation(args)
    if args.part == "all" and not args.json:
        print()
    if args.part in ("all", "ga"):
        out["ga"] = _ga(args)
    if args.part == "fidelity":  # not in "all": minutes of reference physics
        out["fidelity"] = _fidelity(args)
    if args.part == "slip":  # not in "all": a measurement of gaits, not a speed
        from analyses.bench.slip import format_slip_bench, run_slips

        check_stores(args.store)
        if not args.store:
            raise InputError("--part slip probes the final bests of stores: give --store DB (repeatable)")
        with progress(None, "bench slip", "run") as bar:
            slips = run_slips(args.store, progress=bar.update)
        out["slip"] = [{"label": s.label, "source": s.source, "engine": s.engine, "walker": s.walker,
                        "fitness": s.fitness, "loaded": s.slip.loaded,
                        "slip_share": s.slip.share() if s.slip.loaded else None} for s in slips]
        if not args.json:
            print(format_slip_bench(slips))
    if args.part == "chaos":  # not in "all": a measurement of landscapes, not a speed
        from analyses.bench.chaos import bench_chaos, format_chaos

        check_stores(args.store)
        if not args.store:
            raise InputError("--part chaos steps around the final bests of stores: give --store DB (repeatable)")
        with progress(None, "bench chaos", "best") as bar:
            rows = bench_chaos(args.store, neighbours=args.neighbours, sigma=1e-4, seed=args.seed,
                               progress=bar.update)
        out["chaos"] = [r.to_dict() for r in rows]
        if not args.json:
            print(format_chaos(rows, 1e-4))
    if args.part == "crash":  # not in "all": it is an audit of stops, not a speed
        from analyses.bench.crash import crash_test, format_crash_test

        with progress(args.kills + args.worker_kills, "bench crash", "kill") as bar:
            out["crash"] = crash_test(args.kills, worker_kills=args.worker_kills, seed=args.seed, progress=bar.update)
        if not args.json:
            print(format_crash_test(out["crash"]))
    if args.json:
        print(json.dumps(out, indent=2, allow_nan=False))
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape bench``."""
    p = sub.add_parser(
        "bench",
        description="simulation: the evaluation loop against bare stepSimulation calls on the same genomes. "
                    "ga: one small evolution run serially, on a process pool and on Dask, for the share of "
                    "bookkeeping and logging in a run and the speed-up of the workers. crash: SIGKILL a real "
                    "evolve as its store is made, as its pool starts and at random moments, take the store out, "
                    "compare it with an unbroken run, and look for orphan workers.")
    p.add_argument("--part", choices=("all", "simulation", "ga", "fidelity", "slip", "chaos", "crash"), default="all",
                   help="what to measure (default all: simulation and ga; fidelity judges solver settings "
                        "against a converged reference; slip probes the loaded feet of stored final bests "
                        "(--store); chaos steps 1e-4 around them; crash is the SIGKILL audit; the sweep of bad "
                        "input is python -m analyses.cli.badinput)")
    p.add_argument("--run-set", type=run_set, default=2, help="1-4 (default 2)")
    add_physics_arguments(p)
    p.add_argument("--seed", type=seed, default=0, help="seed of the genomes and of the evolution (default 0)")
    p.add_argument("--json", action="store_true", help="print JSON")
    s = p.add_argument_group("simulation")
    s.add_argument("--genomes", type=count("genomes", 100_000), help="random genomes per pass (default 40)")
    s.add_argument("--repeats", type=count("repeats", 10_000),
                   help="interleaved pass pairs; medians are reported")
    s.add_argument("--engines", type=_engines, metavar="E1,E2",
                   help="measure these engines (pybullet, mujoco) on the same genomes, alternated genome by genome, "
                        "with their ratio to the first (default: only --physics's engine)")
    g = p.add_argument_group("ga")
    g.add_argument("--population", type=count("individuals", 100_000),
                   help="population of the evolution (default 100)")
    g.add_argument("--generations", type=count("generations", 100_000, minimum=0),
                   help="generations after the initial one (default 4)")
    g.add_argument("--workers", type=workers,
                   help="workers of the pool and of Dask (default 2; at most the cores, as everywhere)")
    g.add_argument("--executors", type=_executors,
                   help="comma-separated, from serial,pool,dask (default all; serial is always measured)")
    g.add_argument("--ga-repeats", type=count("repeats", 1000),
                   help="timed evolutions per executor (default 3)")
    f = p.add_argument_group("fidelity")
    f.add_argument("--store", action="append", metavar="DB",
                   help="a lineage store whose runs give evolved genomes to the mix (repeatable)")
    f.add_argument("--random", type=count("genomes", 100_000, minimum=0),
                   help="random genomes of each run set (default 6)")
    f.add_argument("--per-run", type=count("generations", 100_000),
                   help="generations of each stored run whose best joins the mix (default 5, spread evenly)")
    f.add_argument("--passes", type=count("passes", 1000), help="timed passes over the mix (default 2)")
    f.add_argument("--figure", metavar="FILE", help="also draw the trade-off curve, speed against fidelity (PNG/SVG)")
    f.add_argument("--report", metavar="DIR", help="also write a report folder: README.md with both tables, the "
                   "trade-off figure, summary.json")
    f.add_argument("--machine", help="what the report says about the machine (speeds depend on it; default "
                   f"'{cpu_count()} cores, nothing else running')")
    f.add_argument("--from-summary", metavar="JSON", help="simulate nothing: re-render a saved report's summary.json "
                   "(with --report, --figure), keeping the command and machine its README states")
    f.add_argument("--candidate", type=_candidate, action="append", metavar="NAME:K=V,...",
                   help="one more setting to judge, e.g. pgs-40:solver_iterations=40 (repeatable)")
    h = p.add_argument_group("chaos")
    h.add_argument("--neighbours", type=count("steps", 10_000),
                   help="Gaussian and one-gene steps of 1e-4 around each final best, of each kind (default 8)")
    c = p.add_argument_group("crash")
    c.add_argument("--kills", type=count("kills", 10_000),
                   help="SIGKILLs in turn within 30 ms of the store's first "
                   "file, within 1 s of the pool's first worker and at random moments, every other one on 2 workers; "
                   "each store taken out (rerun, --resume or --force) and compared with an unbroken run, and the "
                   "killed process's workers checked for orphans (default 20)")
    c.add_argument("--worker-kills", type=count("kills", 10_000, minimum=0),
                   help="2-worker runs whose first worker is killed "
                   "as the pool starts; each must finish on its own, identical (default 4)")
    p.set_defaults(func=run)
