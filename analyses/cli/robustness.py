"""``landscape robustness``: how much of each final best's fitness survives a leaned start."""

from __future__ import annotations

import argparse
import json
from typing import Any

from analyses.cli.args import check_stores, lean, run_set
from analyses.evolution.robustness import LEANS, final_best_robustness, format_robustness, start_robustness
from analyses.selection import in_run_set, open_lineage
from landscape.errors import InputError


def run(args: argparse.Namespace) -> int:
    """Re-evaluates final bests (or one individual) from leaned starts."""
    leans = tuple(args.lean) if args.lean else LEANS
    if args.individual is not None and len(args.db) != 1:
        raise InputError("--individual needs exactly one store")
    check_stores(args.db, run_set=args.run_set)
    rows = []
    for path in args.db:
        with open_lineage(path, args.run_set) as lin:
            if args.individual is not None:
                in_run_set(lin, lin.individual(args.individual), args.run_set)
                rows.append(start_robustness(lin, args.individual, leans))
            else:
                rows.extend(final_best_robustness(lin, leans))
    if not rows:
        raise InputError(f"{', '.join(args.db)}: no run holds an evaluated generation; evolve first")
    if args.json:
        print(json.dumps([r.to_dict() for r in rows], indent=2, allow_nan=False))
    else:
        print(format_robustness(rows))
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape robustness``."""
    p = sub.add_parser("robustness",
                       description="Re-evaluate each run's final best (or one individual) from starts leaned by "
                                   "tiny angles, under the run's stored physics, and report the median distance "
                                   "it keeps. A best that keeps little is a lucky trajectory of a chaotic gait.")
    p.add_argument("db", nargs="+", metavar="DB", help="lineage stores")
    p.add_argument("--individual", type=int, metavar="ID", help="one individual instead of the final bests")
    p.add_argument("--run-set", type=run_set, help="only runs of this run set")
    p.add_argument("--lean", type=lean, action="append", metavar="RAD",
                   help=f"a start lean in radians (repeatable; default {', '.join(f'{x:g}' for x in LEANS)})")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=run)
