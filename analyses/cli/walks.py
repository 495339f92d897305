"""``landscape walks``: random, adaptive or ridge walks, in the full space and with morphology frozen."""

from __future__ import annotations

import argparse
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
    print_json,
    problem_spec,
    progress,
    run_set,
    synthetic_of,
    where_of,
)
from analyses.cli.bounds import MAX_STARTS, check_memory, count, seed
from analyses.cli.settings import add_dry_run, add_setting, print_plan, settings_of
from analyses.walks.study import KINDS
from analyses.walks.walks_study import SPACE_CHOICES, WalksSettings
from landscape.errors import InputError

S = WalksSettings
MOST_WALKS, MOST_LENGTH, MOST_PATIENCE, MOST_BUDGET, MOST_BATCH = 100_000, 1_000_000, 1_000_000, 10**9, 10_000
"""The largest values the flags take (a bound, not a default)."""


def _starts(args: argparse.Namespace, settings: WalksSettings) -> tuple[Any, tuple[tuple[str, np.ndarray], ...]]:
    """The problem and the walks' starts: random genomes, genome files, or individuals of a store."""
    from analyses.walks.walks_study import given_starts, random_starts

    if args.store is None:
        if args.individual or args.final_bests:
            raise InputError("--individual and --final-bests take their genomes from a store: add --store DB")
        problem = synthetic_of(args) if args.problem is not None else biped_of(args, args.run_set or 2)
        if args.start:
            from analyses.output.genomes import read_genome

            return problem, given_starts(problem, [(path, read_genome(path)) for path in args.start])
        return problem, random_starts(problem, settings.walks, settings.seed)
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
    return chosen.problem, tuple(chosen.genomes)


def _check_flags(args: argparse.Namespace, settings: WalksSettings) -> None:
    """Flags that mean nothing for the walk asked for are refused, not ignored; outputs are checked first."""
    if args.share is not None and settings.kind != "ridge":
        raise InputError(f"--share is a ridge walk's threshold; a {settings.kind} walk has none: drop --share or "
                         "pass --kind ridge")
    if args.patience is not None and settings.kind == "random":
        raise InputError("--patience ends an adaptive or ridge walk; a random walk takes every step: drop it or pass "
                         "--kind adaptive or ridge")
    if args.walks is not None and (args.store is not None or args.start):
        raise InputError("--walks counts random starts; with --store or --start the starts are given: drop --walks")
    if args.csv is not None:
        check_output(args.csv, directory=True, flag="--csv")
    check_cache(args.cache)


def run(args: argparse.Namespace) -> int:
    """Walks from each start in each space; prints one row per walk and the medians per space."""
    from analyses.walks.smoothing import smoothed
    from analyses.walks.walks_study import WalksStudy, walks_summary, write_walks

    settings = settings_of(WalksSettings, args)
    _check_flags(args, settings)
    problem, starts = _starts(args, settings)
    study = WalksStudy(smoothed(problem, args.starts), starts, settings,
                       "the walks' starts" + ("" if args.store or args.start else " (random genomes)"))
    check_memory(*study.memory(), "pass fewer --walks or a smaller --length")
    print_plan(study.plan(where_of(args)))
    if args.dry_run:
        return 0
    with progress(len(starts) * len(study.spaces), "walks", "walk") as bar:
        result = study.run(where_of(args), cache=args.cache, progress=bar.update)
    if args.csv is not None:
        write_walks(result, args.csv)
    if args.json:
        print_json(result.to_dict())
    else:
        print(walks_summary(result, settings.step))
        if args.csv is not None:
            print(f"walks written to {Path(args.csv)}/")
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape walks``."""
    p = sub.add_parser("walks",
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
    add_setting(p, "--walks", S, type=count("walks", MOST_WALKS), help="random starts (default {default}; without "
                "--store)")
    add_setting(p, "--kind", S, choices=KINDS, help="the walk (default {default})")
    add_setting(p, "--step", S, help="replace:K (K loci get new uniform genes, the GA's operator) or gaussian:SIGMA "
                "(default {default})")
    add_setting(p, "--length", S, type=count("steps a walk", MOST_LENGTH), help="steps of a walk (default {default})")
    add_setting(p, "--space", S, choices=SPACE_CHOICES, help="full, control (morphology frozen at each start's "
                "body) or both (default {default})")
    add_setting(p, "--share", S, type=positive_float, help="a ridge walk's threshold, as a share of its start's "
                "fitness (default {default})")
    add_setting(p, "--patience", S, type=count("failed tries", MOST_PATIENCE),
                help="failed tries in a row that end an adaptive or ridge walk (default {default})")
    add_setting(p, "--budget", S, type=count("evaluations a walk", MOST_BUDGET, minimum=None), metavar="EVALS",
                help="evaluations at most per walk (default {default})")
    add_setting(p, "--seed", S, type=seed, help="seed of the random starts and of every step (default {default})")
    add_setting(p, "--batch", S, type=count("candidates at once", MOST_BATCH),
                help="candidates of an adaptive or ridge walk evaluated at once (default: the workers; the walk is "
                "the same for any batch)")
    p.add_argument("--starts", type=count("starts", MAX_STARTS), metavar="K",
                   help="score the biped over K leaned starts (a smoothed "
                   "landscape, K times the cost)")
    p.add_argument("--csv", metavar="DIR", help="write each walk (genomes, fitness) and walks.csv into DIR")
    p.add_argument("--json", action="store_true", help="print JSON")
    add_cache_argument(p)
    add_dry_run(p)
    add_physics_arguments(p)
    add_executor_arguments(p)
    p.set_defaults(func=run)
