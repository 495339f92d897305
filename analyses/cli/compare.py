"""``landscape compare``: the main job. Evolve run sets side by side and compare their final bests."""

from __future__ import annotations

import argparse
import json
from typing import Any

from analyses.cli.args import add_ga_arguments, biped_of, non_negative, positive, run_sets
from analyses.cli.bounds import WORKERS_HELP, default_workers, workers
from analyses.cli.evolve import evolve_as_asked
from analyses.cli.settings import add_dry_run
from evolve.lineage import Lineage


def run(args: argparse.Namespace) -> int:
    """Evolves (or resumes) the runs of each run set into one store, then compares them."""
    from analyses.evolution.compare import (  # imported when the command runs: --help stays fast
        compare_runs,
        format_comparison,
    )
    problems = None if args.resume else [biped_of(args, s) for s in args.run_sets or (1, 2)]
    code, runs = evolve_as_asked(args, problems)
    if code or runs is None:
        return code
    with Lineage(args.db) as lin:
        result = compare_runs([lin])
    if args.json:
        print(json.dumps([c.to_dict() for c in result], indent=2, allow_nan=False))
    else:
        print(format_comparison(result))
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape compare``."""
    p = sub.add_parser(
        "compare",
        description="Evolve R runs of each run set (default sets 1 and 2: fixed against variable morphology) "
                    "into one lineage store, then print each run's final best with its halt and gait, the "
                    "median per run set, and a one-sided Mann-Whitney test against the first set.")
    p.add_argument("--run-sets", type=run_sets, help="comma-separated (default 1,2)")
    p.add_argument("--runs", type=positive, help="runs per run set (default 4)")
    add_ga_arguments(p, population=100, generations=40)
    p.add_argument("--seed", type=non_negative, help="experiment seed (default 0)")
    p.add_argument("--workers", type=workers, default=default_workers(), help=WORKERS_HELP)
    p.add_argument("--db", default="compare.db", metavar="FILE", help="the lineage store (default compare.db)")
    p.add_argument("--resume", action="store_true", help="continue an interrupted comparison")
    p.add_argument("--force", action="store_true", help="replace an existing store")
    p.add_argument("--json", action="store_true", help="print JSON")
    add_dry_run(p)
    p.set_defaults(func=run, scheduler=None, dask_workers=None, default_runs=4)
