"""``landscape compare``: the main job. Evolve run sets side by side and compare their final bests."""

from __future__ import annotations

import argparse
import json
import os
from pathlib import Path
from typing import Any

from analyses.compare import compare_runs, format_comparison
from evolve.lineage import Lineage


def _run_sets(value: str) -> tuple[int, ...]:
    try:
        sets = tuple(int(v) for v in value.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{value!r}: expected run sets like 1,2") from None
    if not sets or any(s not in (1, 2, 3, 4) for s in sets) or len(set(sets)) != len(sets):
        raise argparse.ArgumentTypeError(f"{value!r}: expected distinct run sets from 1-4, like 1,2")
    return sets


def cmd_compare(args: argparse.Namespace) -> int:
    """Evolves (or resumes) the runs of each run set into one store, then compares them."""
    from analyses.cli_evolve import evolve_with_progress, start_runs

    path = Path(args.db)
    con, runs = start_runs(args, args.run_sets)
    try:
        code = evolve_with_progress(con, runs, args, path) if runs else 0
    finally:
        con.close()
    if code:
        return code
    with Lineage(path) as lin:
        result = compare_runs([lin])
    if args.json:
        print(json.dumps([c.to_dict() for c in result], indent=2, allow_nan=False))
    else:
        print(format_comparison(result))
    return 0


def add_compare_command(sub: Any, positive: Any) -> None:
    """Registers ``landscape compare`` on the CLI's subparsers."""
    p = sub.add_parser(
        "compare", help="evolve run sets side by side and compare their final bests (the main job)",
        description="Evolve R runs of each run set (default sets 1 and 2: fixed against variable morphology) "
                    "into one lineage store, then print each run's final best with its halt and gait, the "
                    "median per run set, and a one-sided Mann-Whitney test against the first set.")
    p.add_argument("--run-sets", type=_run_sets, default=(1, 2), help="comma-separated (default 1,2)")
    p.add_argument("--runs", type=positive, default=4, help="runs per run set (default 4)")
    from analyses.cli_evolve import add_ga_arguments

    add_ga_arguments(p, positive, population=100, generations=40)
    p.add_argument("--seed", type=int, default=0, help="experiment seed (default 0)")
    p.add_argument("--workers", type=positive, default=os.cpu_count() or 1,
                   help=f"local worker processes (default {os.cpu_count() or 1}, this machine's cores; "
                        "results do not depend on it)")
    p.add_argument("--db", default="compare.db", metavar="FILE", help="the lineage store (default compare.db)")
    p.add_argument("--resume", action="store_true", help="continue an interrupted comparison")
    p.add_argument("--force", action="store_true", help="replace an existing store")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_compare, scheduler=None, dask_workers=None)
