"""``landscape knockout``: Fig. 5 on any logged child, or over every improvement of every run."""

from __future__ import annotations

import argparse
import sys
from typing import Any

from analyses.cli.args import (
    add_executor_arguments,
    check_cache,
    check_output,
    check_stores,
    command_line,
    print_json,
    run_set,
    where_of,
)
from analyses.cli.bounds import count
from analyses.cli.settings import add_dry_run, add_setting, print_plan, settings_of
from analyses.knockout.knockout_study import MOST_SUBSET_EDITS, KnockoutSettings, KnockoutStudy
from analyses.knockout.summary import cache_lines, knockout_json, knockout_lines, summary_line
from landscape.errors import InputError

__all__ = ["add_command", "run", "summary_line"]

S = KnockoutSettings


def run(args: argparse.Namespace) -> int:
    """Knocks out one child, every improvement, or every mutant of one or more stores."""
    selection = "individual" if args.individual is not None else "improvements" if args.improvements else "mutants"
    settings = settings_of(KnockoutSettings, args, selection=selection)
    if settings.individual is not None and len(args.db) != 1:
        raise InputError("--individual takes one store; pass a single DB")
    check_stores(args.db, run_set=args.run_set)  # every input, before anything is simulated
    study = KnockoutStudy.read(args.db, settings)
    outputs = {"--report": args.report, "--plot": args.plot, "--out": args.out}
    for flag, out in outputs.items():
        if out is not None:
            check_output(out, directory=flag == "--report", flag=flag)
    check_cache(args.cache)
    print_plan(study.plan(where_of(args)))
    if args.dry_run:
        return 0
    result = study.run(where_of(args), cache=args.cache, report=args.report is not None, fig5=args.plot is not None)
    if any(out is not None for out in outputs.values()):
        from analyses.knockout.render import write_knockout  # matplotlib, only when writing

        write_knockout(result, report=args.report, plot=args.plot, out=args.out, command=command_line())
    written = [f"{what} written to {path}" for what, path in (("report", args.report), ("Fig. 5", args.plot),
                                                                ("events", args.out)) if path is not None]
    if args.json:  # the events on stdout, what was cached and written on stderr
        print_json(knockout_json(result))
        print("\n".join(cache_lines(result) + written), file=sys.stderr)
    else:
        print("\n".join(knockout_lines(result) + cache_lines(result) + written))
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape knockout``."""
    p = sub.add_parser(
        "knockout",
        description="Re-evaluate a child with its morphological edits undone, its control edits undone, each "
                    "edit undone and each alone, and every subset of up to --max-subset-edits edits; "
                    "decompose its gain into morphology, control and their interaction. Evaluations are "
                    "cached beside the store.")
    p.add_argument("db", nargs="+", metavar="DB", help="lineage stores (only read); --individual takes one")
    what = p.add_mutually_exclusive_group(required=True)
    add_setting(what, "--individual", S, type=int, metavar="ID", help="one mutant or crossover child")
    what.add_argument("--improvements", action="store_true", help="every new best-so-far of every run")
    what.add_argument("--mutants", action="store_true", help="every mutant")
    add_setting(p, "--run-set", S, type=run_set, help="only runs of this run set")
    add_setting(p, "--max-subset-edits", S, type=count("edits", MOST_SUBSET_EDITS, minimum=0), metavar="N",
                help="evaluate every subset of a child's edits when it has at most N (default {default}; at most "
                     f"{MOST_SUBSET_EDITS}, 2**N evaluations a child)")
    p.add_argument("--plot", metavar="OUT.png", help="Fig. 5: paths of parent, child and child with morphology "
                   "undone (for many events: of the paper's kind, a mutant with both kinds of edit, if any is, the "
                   "one with the largest morphology part)")
    p.add_argument("--out", metavar="TABLE.csv", help="write the events as CSV")
    p.add_argument("--report", metavar="DIR", help="write README.md, fig5.png, events.csv and summary.json")
    p.add_argument("--cache", metavar="FILE", help="the evaluation cache (default: DB's stem + .cache.db)")
    add_dry_run(p)
    add_executor_arguments(p)
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=run)
