"""``landscape import``: a lineage from another EA (JSON lines, CSV or Parquet) into a new store.

The schema is :mod:`evolve.lineage_file`'s (``docs/import.md``); the store it writes is read by
every command (``runs``, ``lineage``, ``knockout``, ``walks``, ``project``, ``stn``, ...), says it
was imported and from what, and invents no GA config.
"""

from __future__ import annotations

import argparse
import json
from typing import Any

from analyses.cli.args import check_output, problem_spec, synthetic_of
from analyses.cli.problem_spec import HELP, METAVAR
from evolve.importer import import_lineage


def run(args: argparse.Namespace) -> int:
    """Checks every row, then writes the store whole (or nothing)."""
    check_output(args.db, directory=False, flag="--db")
    args.steps, args.physics = None, []  # an imported problem's physics are its own: no flags set them
    problem = synthetic_of(args)
    done = import_lineage(args.file, problem, args.db, fmt=args.format, force=args.force)
    if args.json:
        print(json.dumps(done.to_dict(), indent=2))
        return 0
    runs = ", ".join(f"{run} (generations 0-{last})" for run, last in done.runs.items())
    print(f"imported {done.individuals:,} individuals of {len(done.runs)} run{'s' * (len(done.runs) != 1)} "
          f"from {done.source} ({done.format}, sha256 {done.sha256[:12]}) into {done.store}: runs {runs}; "
          f"{done.crossover_then_mutation:,} children of crossover then mutation")
    print(f"next: landscape runs {done.store}; landscape knockout {done.store} --improvements")
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape import``."""
    p = sub.add_parser("import",
                       description="Import a lineage file (one row per evaluated individual: id, run, generation, "
                                   "parents, operators, genome, fitness, populations; optional crossover_points "
                                   "and mutated_loci) into a new store every command reads. Every row is checked "
                                   "first: a bad one is refused in one line naming its row, id and field, and no "
                                   "store is written. Schema: docs/import.md.")
    p.add_argument("file", metavar="FILE", help="the lineage: .jsonl, .csv or .parquet (Parquet needs pyarrow)")
    p.add_argument("--problem", type=problem_spec, metavar=METAVAR, required=True, help=HELP)
    p.add_argument("--db", required=True, metavar="DB", help="the store to write (it must not exist)")
    p.add_argument("--format", choices=("jsonl", "csv", "parquet"), help="the file's format (default: by extension)")
    p.add_argument("--force", action="store_true", help="replace --db if it is a store")
    p.add_argument("--json", action="store_true", help="print what was imported as JSON")
    p.set_defaults(func=run)
