"""``landscape runs``: the runs of a store, each with its final best, halt and gait."""

from __future__ import annotations

import argparse
import json
from typing import Any

from analyses.cli.args import check_stores, run_set
from analyses.output.runs_table import reported, run_rows, runs_table
from analyses.output.tables import incomplete_text
from analyses.selection import open_lineage

__all__ = ["add_command", "reported", "run"]  # reported: still read from here by cli/knockout.py


def run(args: argparse.Namespace) -> int:
    """Lists the runs of a store, and says what to do about those that have not completed."""
    check_stores([args.db], run_set=args.run_set)
    with open_lineage(args.db, args.run_set) as lin:
        if args.json:
            print(json.dumps(run_rows(lin), indent=2))
        else:
            print(runs_table(lin))
            for run_, status, generation in lin.incomplete():
                print(incomplete_text(args.db, run_, status, generation))
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape runs``."""
    p = sub.add_parser("runs", description="List the runs of a store.")
    p.add_argument("db", metavar="DB", help="the lineage store")
    p.add_argument("--run-set", type=run_set, help="only runs of this run set")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=run)
