"""``landscape smoothing``: how the spread of the biped's fitness under tiny steps shrinks with K starts."""

from __future__ import annotations

import argparse
import json
from typing import Any

from analyses.cli.args import (
    add_cache_argument,
    add_executor_arguments,
    check_cache,
    check_stores,
    positive_float,
    run_set,
    start_counts,
    where_of,
)
from analyses.cli.bounds import count, seed
from analyses.selection import final_bests, open_lineage
from landscape.errors import InputError


def run(args: argparse.Namespace) -> int:
    """Scores every final best of the stores and its neighbours over each K, and prints the spread."""
    from analyses.walks.smoothing import smoothing_study

    check_stores(args.db, run_set=args.run_set)
    check_cache(args.cache)
    genomes = []
    for path in args.db:
        with open_lineage(path, args.run_set) as lin:
            for best in final_bests(lin):
                genomes.append((f"{path} id {best.id}", lin.rebuild(best.run), best.genome))
    if not genomes:
        raise InputError(f"{', '.join(args.db)}: no run holds an evaluated generation; evolve first")
    study = smoothing_study(genomes, args.starts, sigma=args.sigma, neighbours=args.neighbours, plateau=args.plateau,
                            seed=args.seed, where=where_of(args), cache=args.cache or ":memory:")
    if args.json:
        print(json.dumps(study.to_dict(), indent=2, allow_nan=False))
        return 0
    print(f"{len(genomes)} final bests, {args.neighbours} Gaussian steps of {args.sigma:g} each; spread = median "
          "|f(step) - f(genome)|, median over the genomes [95 % bootstrap interval]")
    print(f"{'K':>3}  {'spread (ul)':>26}  {'spread/fitness':>14}  {'fitness':>8}  {'simulations':>11}")
    for lv in study.levels:
        ci = "" if lv.low is None else f" [{lv.low:.3g}, {lv.high:.3g}]"
        print(f"{lv.k:>3}  {f'{lv.median_spread:.3g}{ci}':>26}  {lv.relative_spread:>14.3g}  {lv.median_fitness:>8.3g}"
              f"  {lv.simulations:>11}")
    if study.plateaued:
        print(f"suggested K: {study.suggested} (the smallest K whose relative spread is within {args.plateau:g} "
              "times the largest K's)")
    else:
        print("suggested K: none yet (the spread may still shrink at the largest K: measure larger K)"
              if study.suggested else "suggested K: none (measure two K or more)")
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape smoothing``."""
    p = sub.add_parser("smoothing", help="how many starts smooth the biped: the spread under tiny steps, against K",
                       description="Score every run's final best and the same Gaussian steps around it over K "
                                   "leaned starts, for each K, and report how the median |change| per step "
                                   "shrinks with K: the measurement that chooses the K of a smoothed landscape "
                                   "(--starts of walks, project, bypass and report-landscape).")
    p.add_argument("db", nargs="+", metavar="DB", help="lineage stores (of any biped run sets)")
    p.add_argument("--run-set", type=run_set, help="only the final bests of runs of this run set")
    p.add_argument("--starts", type=start_counts, default=(1, 3, 5, 9), metavar="K,K,...",
                   help="start counts to compare (default 1,3,5,9)")
    p.add_argument("--sigma", type=positive_float, default=1e-4, help="the Gaussian step a locus (default 1e-4)")
    p.add_argument("--neighbours", type=count("steps", 100_000), default=8, help="steps around each genome "
                   "(default 8)")
    p.add_argument("--plateau", type=positive_float, default=1.25,
                   help="suggest the smallest K whose relative spread is within this factor of the largest K's "
                   "(default 1.25)")
    p.add_argument("--seed", type=seed, default=0, help="seed of the steps (default 0)")
    add_cache_argument(p)
    p.add_argument("--json", action="store_true", help="print JSON")
    add_executor_arguments(p)
    p.set_defaults(func=run)
