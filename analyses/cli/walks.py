"""``landscape walks``: random, adaptive or ridge walks, in the full space and with morphology frozen."""

from __future__ import annotations

import argparse
import contextlib
import json
from pathlib import Path
from typing import Any

import numpy as np

from analyses.cli.args import (
    add_cache_argument,
    add_executor_arguments,
    add_physics_arguments,
    biped_of,
    check_cache,
    check_output,
    check_stores,
    non_negative,
    positive_float,
    problem_spec,
    progress,
    run_set,
    synthetic_of,
    where_of,
)
from analyses.cli.bounds import MAX_STARTS, check_memory, count, seed
from analyses.output.tables import plural
from landscape.errors import InputError


def _starts(args: argparse.Namespace) -> tuple[Any, list[tuple[str, np.ndarray]]]:
    """The problem and the walks' starts: random genomes, or individuals of a store."""
    if args.store is None:
        if args.individual or args.final_bests:
            raise InputError("--individual and --final-bests take their genomes from a store: add --store DB")
        problem = synthetic_of(args) if args.problem is not None else biped_of(args, args.run_set or 2)
        if args.start:
            from analyses.output.genomes import read_genome

            starts = []
            for path in args.start:
                genome = read_genome(path)
                try:
                    starts.append((path, problem.layout.validate(genome)))
                except ValueError as exc:
                    raise InputError(f"--start {path}: {exc}") from None
            return problem, starts
        rng = np.random.default_rng(args.seed)
        return problem, [(f"random {r}", problem.layout.random(rng)) for r in range(args.walks or 4)]
    if args.problem is not None or args.steps is not None or args.physics:
        raise InputError("with --store the problem and its physics are the store's: drop --problem, --steps and "
                         "--physics (--run-set then chooses the store's runs of that run set)")
    if args.start:
        raise InputError("--start gives genome files, --store gives stored individuals: use one of them")
    if not args.individual and not args.final_bests:
        raise InputError("--store needs --individual ID (repeatable) or --final-bests")
    from analyses.selection import choose

    check_stores([args.store])
    chosen = choose([args.store], ids=args.individual, final=args.final_bests, run_set=args.run_set)
    return chosen.problem, chosen.genomes


def _check_flags(args: argparse.Namespace) -> None:
    """Flags that mean nothing for the walk asked for are refused, not ignored."""
    if args.share is not None and args.kind != "ridge":
        raise InputError(f"--share is a ridge walk's threshold; a {args.kind} walk has none: drop --share or pass "
                         "--kind ridge")
    if args.patience is not None and args.kind == "random":
        raise InputError("--patience ends an adaptive or ridge walk; a random walk takes every step: drop it or pass "
                         "--kind adaptive or ridge")
    if args.walks is not None and (args.store is not None or args.start):
        raise InputError("--walks counts random starts; with --store or --start the starts are given: drop --walks")


def _format(rows: list[Any], spread: dict[str, Any]) -> str:
    lines = ["space    start                 steps  evals  ended     start f  best f   r(1)   corr len  H_max  "
             "accept  max dist"]
    for s in rows:
        def num(x: Any, fmt: str) -> str:
            return "n/a" if x is None else format(x, fmt)
        lines.append(f"{s.space:8s} {s.start[:21]:21s} {s.steps:5d} {s.evaluations:6d}  {s.ended:8s} "
                     f"{s.start_fitness:8.3f} {s.best_fitness:8.3f} {num(s.r1, '6.3f'):>6s} "
                     f"{num(s.correlation_length, '9.2f'):>9s} {num(s.h_max, '6.3f'):>6s} {s.acceptance:6.2f} "
                     f"{s.max_distance:9.3f}")
    for space, measures in spread.items():
        lines.append(f"{space}: median over {plural(max(m['walks'] for m in measures.values()), 'walk')} "
                     "[95 % bootstrap interval]")
        for name, m in measures.items():
            if m["median"] is None:
                continue
            ci = "" if m["low"] is None else f" [{m['low']:.4g}, {m['high']:.4g}]"
            lines.append(f"  {name:20s} {m['median']:.4g}{ci}")
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    """Walks from each start in each space; prints one row per walk and the medians per space."""
    from analyses.output.report_folder import ReportFolder
    from analyses.walks.smoothing import smoothed
    from analyses.walks.steps import step_of
    from analyses.walks.study import WalkSettings, run_walks, spread

    if args.budget is not None and args.budget < 2:
        raise InputError(f"--budget {args.budget}: expected at least 2 evaluations a walk (a start and a step)")
    _check_flags(args)
    if args.csv is not None:
        check_output(args.csv, directory=True, flag="--csv")
    check_cache(args.cache)
    workers = args.workers if args.dask_workers is None else args.dask_workers
    settings = WalkSettings(kind=args.kind, step=step_of(args.step), length=args.length,
                            share=0.9 if args.share is None else args.share,
                            patience=args.patience or 50, budget=args.budget or 10_000, seed=args.seed,
                            batch=args.batch or max(1, workers))
    problem, starts = _starts(args)
    problem = smoothed(problem, args.starts)
    spaces = ("full", "control") if args.space == "both" else (args.space,)
    if args.space == "both" and problem.layout.morphology_loci.size == 0:
        spaces = ("full",)
    rows = len(starts) * len(spaces) * (min(args.length, settings.budget) + 1)
    check_memory(f"{plural(len(starts), 'walk')} x {plural(len(spaces), 'space')} x "
                 f"{plural(min(args.length, settings.budget) + 1, 'step')}",
                 rows * (len(problem.layout) + 6) * 8 * 2, "pass fewer --walks or a smaller --length")
    from analyses.budget import advise_walks
    from evolve.cache import EvaluationCache

    advise_walks(problem, starts, settings, spaces, where_of(args),
                 "the walks' starts" + ("" if args.store or args.start else " (random genomes)"))

    with progress(len(starts) * len(spaces), "walks", "walk") as bar, \
            contextlib.closing(EvaluationCache(args.cache or ":memory:")) as cache:
        done = run_walks(problem, starts, settings, spaces=spaces, where=where_of(args), progress=bar.update,
                         cache=cache)
    summaries = [s for s, _ in done]
    by_space = {space: spread([s for s in summaries if s.space == space], seed=args.seed) for space in spaces}
    if args.csv is not None:
        folder = ReportFolder(args.csv)
        for i, (s, walk) in enumerate(done):
            names = [locus.name for locus in problem.layout.loci]
            folder.write_csv(f"walk-{i:03d}-{s.space}.csv", ["index", "tries", "fitness", *names], walk.to_rows())
        cols = list(summaries[0].to_dict())
        folder.write_csv("walks.csv", cols, [[s.to_dict()[c] for c in cols] for s in summaries])
    if args.json:
        print(json.dumps({"problem": problem.describe(), "settings": {
            **{k: getattr(settings, k) for k in ("kind", "length", "share", "patience", "budget", "seed")},
            "step": settings.step.describe()}, "walks": [s.to_dict() for s in summaries], "spread": by_space},
            indent=2, allow_nan=False))
    else:
        print(f"{problem.name}: {plural(len(starts), settings.kind + ' walk')} by {args.step} in "
              f"{' and '.join(spaces)} space{'s' if len(spaces) > 1 else ''}, "
              f"{sum(s.evaluations for s in summaries)} evaluations asked for")
        print(_format(summaries, by_space))
    if args.csv is not None and not args.json:
        print(f"walks written to {Path(args.csv)}/")
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape walks``."""
    p = sub.add_parser("walks", help="random, adaptive or ridge walks, full space against morphology frozen",
                       description="Walk from random genomes of a problem, or from individuals of a store, in the "
                                   "full space and in the control-only space (morphology held at each start's "
                                   "body), and measure each walk: autocorrelation, correlation length, flacco's "
                                   "information content, neutrality, acceptance and distance travelled, with "
                                   "medians and bootstrap intervals over the walks.")
    src = p.add_mutually_exclusive_group()
    src.add_argument("--run-set", type=run_set, help="the biped of this run set (default 2); with --store, only "
                     "the store's runs of this run set")
    src.add_argument("--problem", type=problem_spec, metavar="SPEC",
                     help="a synthetic problem (bypass:n_control=60,n_morphology=3), or your own "
                          "(MODULE:FACTORY[:KEY=VALUE,...], or an installed package's NAME)")
    p.add_argument("--store", metavar="DB", help="start from individuals of this lineage store (its problem)")
    p.add_argument("--individual", type=non_negative, action="append", default=[], metavar="ID",
                   help="a start from --store (repeatable)")
    p.add_argument("--final-bests", action="store_true", help="start from every run's final best in --store (of "
                   "--run-set, if given)")
    p.add_argument("--start", action="append", default=[], metavar="FILE",
                   help="start from this genome file (plain text or JSON numbers; repeatable) instead of random ones")
    p.add_argument("--walks", type=count("walks", 100_000), help="random starts (default 4; without --store)")
    p.add_argument("--kind", choices=("random", "adaptive", "ridge"), default="random",
                   help="the walk (default random)")
    p.add_argument("--step", default="replace:1",
                   help="replace:K (K loci get new uniform genes, the GA's operator) or gaussian:SIGMA "
                        "(default replace:1)")
    p.add_argument("--length", type=count("steps a walk", 1_000_000), default=200, help="steps of a walk "
                   "(default 200)")
    p.add_argument("--space", choices=("full", "control", "both"), default="both",
                   help="full, control (morphology frozen at each start's body) or both (default)")
    p.add_argument("--share", type=positive_float, help="a ridge walk's threshold, as a share of its "
                   "start's fitness (default 0.9)")
    p.add_argument("--patience", type=count("failed tries", 1_000_000),
                   help="failed tries in a row that end an adaptive or ridge walk (default 50)")
    p.add_argument("--budget", type=count("evaluations a walk", 10**9, minimum=None), metavar="EVALS",
                   help="evaluations at most per walk (default 10000)")
    p.add_argument("--seed", type=seed, default=0, help="seed of the random starts and of every step")
    p.add_argument("--batch", type=count("candidates at once", 10_000),
                   help="candidates of an adaptive or ridge walk evaluated at once "
                   "(default: the workers; the walk is the same for any batch)")
    p.add_argument("--starts", type=count("starts", MAX_STARTS), metavar="K",
                   help="score the biped over K leaned starts (a smoothed "
                   "landscape, K times the cost)")
    p.add_argument("--csv", metavar="DIR", help="write each walk (genomes, fitness) and walks.csv into DIR")
    p.add_argument("--json", action="store_true", help="print JSON")
    add_cache_argument(p)
    add_physics_arguments(p)
    add_executor_arguments(p)
    p.set_defaults(func=run)
