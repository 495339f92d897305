"""``landscape report-evolution``: Fig. 2, final bests, walkers and timings of lineage stores."""

from __future__ import annotations

import argparse
import contextlib
import json
from typing import Any

from analyses.cli.args import check_output, check_stores, command_line, run_set
from analyses.output.staging import staged_folder
from analyses.output.tables import group_name, runs_text
from landscape.errors import InputError

ARCHIVE_STATS = ("generation", "best", "mean", "real_walkers")
"""The per-generation columns an archive keeps in place of the individuals it pruned (the report reads them)."""


def check_archive_stats(paths: list[str]) -> None:
    """Every archive among the stores keeps its per-generation statistics, which the report reads.

    Raises:
        InputError: Naming the archive and the table or columns it lacks.
    """
    from evolve.store import is_archive, open_store

    for path in paths:
        with contextlib.closing(open_store(path, mode="read")) as con:
            if not is_archive(con):
                continue
            cols = {r[1] for r in con.execute("PRAGMA table_info(generation_stats)")}
        missing = [c for c in ARCHIVE_STATS if c not in cols]
        if missing:
            what = "its generation_stats table" if not cols else f"the columns {', '.join(missing)} of generation_stats"
            raise InputError(f"{path} is an archive without {what} (damaged, or written by something else); an "
                             "archive's report reads them in place of the individuals it pruned: restore it from "
                             "git or a backup")


def run(args: argparse.Namespace) -> int:
    """Writes the evolution report of the stores into a directory."""
    from analyses.evolution.render import write_report  # matplotlib loads only when a report is made
    from analyses.evolution.report import evolution_report

    check_stores(args.db, run_set=args.run_set)
    check_archive_stats(args.db)
    from evolve.importer import imported_from

    for path in args.db:
        source = imported_from(path)
        if source is not None:
            raise InputError(f"{path} is a lineage imported from {source['file']}: it has no GA config or evaluation "
                             "time of this toolkit's to report; read it with runs, lineage, knockout, walks, project "
                             "or stn")
    check_output(args.out, directory=True)
    command = command_line() if args.record_command else None
    report = evolution_report(args.db, run_set=args.run_set)  # everything computed; then only written
    with staged_folder(args.out) as out:
        summary = write_report(report, out, title=args.title, command=command)
    if args.json:
        print(json.dumps(summary, indent=2, allow_nan=False))
    else:
        for c in summary["run_sets"]:
            print(f"{group_name(c['run_set'])}: {runs_text(len(c['runs']))}, median final best "
                  f"{c['median_best']:.2f} ul, best {c['best']:.2f} ul, real walkers {c['walkers']}")
        print(f"wrote {args.out}/README.md, fitness.png, summary.json")
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape report-evolution``."""
    p = sub.add_parser("report-evolution", help="an evolution report: Fig. 2, final bests and gaits, timings",
                       description="Write README.md, fitness.png (the paper's Fig. 2) and summary.json for one or "
                                   "more lineage stores.")
    p.add_argument("db", nargs="+", metavar="DB", help="lineage stores")
    p.add_argument("--out", required=True, metavar="DIR", help="the report's directory (created if missing)")
    p.add_argument("--title", default="Evolution report", help="the report's title")
    p.add_argument("--run-set", type=run_set, help="only the stores' runs of this run set")
    p.add_argument("--no-command", dest="record_command", action="store_false",
                   help="do not write the generating command into the report")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.set_defaults(func=run)
