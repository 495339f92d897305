"""``landscape smoothing``: how the spread of the biped's fitness under tiny steps shrinks with K starts."""

from __future__ import annotations

import argparse
from typing import Any

from analyses.cli.args import (
    add_cache_argument,
    add_executor_arguments,
    check_cache,
    check_stores,
    positive_float,
    print_json,
    run_set,
    start_counts,
    where_of,
)
from analyses.cli.bounds import count, seed
from analyses.cli.settings import add_dry_run, add_setting, print_plan, settings_of
from analyses.walks.smoothing import SmoothingSettings

S = SmoothingSettings
MOST_NEIGHBOURS = 100_000
"""The most steps around a genome the flag takes (a bound, not a default)."""


def run(args: argparse.Namespace) -> int:
    """Scores every final best of the stores and its neighbours over each K, and prints the spread."""
    from analyses.walks.smoothing import final_best_genomes, smoothing_table

    check_stores(args.db, run_set=args.run_set)
    check_cache(args.cache)
    settings = settings_of(SmoothingSettings, args)
    genomes = final_best_genomes(args.db, args.run_set)
    print_plan(settings.plan(genomes, where_of(args)))
    if args.dry_run:
        return 0
    study = settings.run(genomes, where=where_of(args), cache=args.cache or ":memory:")
    if args.json:
        print_json(study.to_dict())
    else:
        print(smoothing_table(study))
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape smoothing``."""
    p = sub.add_parser("smoothing",
                       description="Score every run's final best and the same Gaussian steps around it over K "
                                   "leaned starts, for each K, and report how the median |change| per step "
                                   "shrinks with K: the measurement that chooses the K of a smoothed landscape "
                                   "(--starts of walks, project, bypass and report-landscape).")
    p.add_argument("db", nargs="+", metavar="DB", help="lineage stores (of any biped run sets)")
    p.add_argument("--run-set", type=run_set, help="only the final bests of runs of this run set")
    add_setting(p, "--starts", S, type=start_counts, metavar="K,K,...", help="start counts to compare (default "
                + ",".join(map(str, S.starts)) + ")")
    add_setting(p, "--sigma", S, type=positive_float, help="the Gaussian step a locus (default {default:g})")
    add_setting(p, "--neighbours", S, type=count("steps", MOST_NEIGHBOURS), help="steps around each genome "
                "(default {default})")
    add_setting(p, "--plateau", S, type=positive_float, help="suggest the smallest K whose relative spread is within "
                "this factor of the largest K's (default {default})")
    add_setting(p, "--seed", S, type=seed, help="seed of the steps (default {default})")
    add_cache_argument(p)
    add_dry_run(p)
    p.add_argument("--json", action="store_true", help="print JSON")
    add_executor_arguments(p)
    p.set_defaults(func=run)
