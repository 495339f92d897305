"""``landscape report-evolution``: Fig. 2, final bests, walkers and timings of lineage stores."""

from __future__ import annotations

import argparse
import json
from typing import Any

from analyses.cli.args import check_output, check_stores, command_line, run_set
from analyses.output.staging import staged_folder
from analyses.output.tables import group_name, runs_text


def run(args: argparse.Namespace) -> int:
    """Writes the evolution report of the stores into a directory."""
    check_stores(args.db, run_set=args.run_set)  # before the work's modules load: a wrong path is refused at once
    from analyses.evolution.report import check_reportable, evolution_report

    check_reportable(args.db)
    check_output(args.out, directory=True)
    from analyses.evolution.render import write_report  # matplotlib loads only when a report is made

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
    p = sub.add_parser("report-evolution",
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
