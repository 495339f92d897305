"""``landscape backup``: a consistent single-file copy of a store, even while a run is writing it."""

from __future__ import annotations

import argparse
from typing import Any

from analyses.cli.args import print_json
from evolve.backup import backup
from evolve.lineage import Lineage


def run(args: argparse.Namespace) -> int:
    """Copies the store through SQLite's backup API and says what the copy holds."""
    backup(args.src, args.dst)
    with Lineage(args.dst) as lin:
        runs = lin.runs()
        individuals = len(lin.individuals())
    completed = [int(g) for g in runs["generations_completed"]]
    if args.json:
        print_json({"source": args.src, "copy": args.dst, "runs": len(runs), "individuals": individuals,
                    "generations_completed": completed})
    else:
        print(f"{args.dst}: {len(runs)} runs, {individuals} individuals (generations "
              f"{', '.join(map(str, completed))} completed)")
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape backup``."""
    p = sub.add_parser("backup",
                       description="Copy a lineage store into a new single file through SQLite's backup API: a "
                                   "consistent snapshot of every committed generation, safe while a run is writing "
                                   "the source (copying the .db file by hand may miss what is still in its -wal).")
    p.add_argument("src", metavar="SRC", help="the lineage store")
    p.add_argument("dst", metavar="DST", help="the copy (must not exist)")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=run)
