"""``landscape lineage``: an individual's ancestry, step by step, back to the initial population."""

from __future__ import annotations

import argparse
import json
from typing import Any

from analyses.cli.args import check_stores, run_set
from analyses.output.ancestry_table import ancestry_of, format_steps
from analyses.selection import in_run_set, open_lineage


def run(args: argparse.Namespace) -> int:
    """Prints the ancestry of one individual."""
    check_stores([args.db], run_set=args.run_set)
    with open_lineage(args.db, args.run_set) as lin:
        in_run_set(lin, lin.individual(args.individual), args.run_set)
        steps, columns = ancestry_of(args.db, lin, args.individual)
    if args.json:
        print(json.dumps(steps, indent=2))
    else:
        print(format_steps(steps, columns))
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape lineage``."""
    p = sub.add_parser("lineage",
                       description="Follow an individual back to the initial population: each step's operator, "
                                   "parents, crossover point, mutations and fitness.")
    p.add_argument("db", metavar="DB", help="the lineage store")
    p.add_argument("--individual", type=int, required=True, metavar="ID", help="individual id")
    p.add_argument("--run-set", type=run_set, help="refuse the individual unless it is of this run set (a store of "
                   "several, as the main job's compare.db)")
    p.add_argument("--json", action="store_true", help="print JSON (a list of steps, oldest first)")
    p.set_defaults(func=run)
