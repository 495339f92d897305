"""``landscape evolve``: the paper's GA into a lineage store, with every individual and mutation.

Also what ``landscape compare`` shares with it: opening a store as ``--resume`` / ``--force`` ask
(:func:`start_runs`) and evolving its runs with a progress bar (:func:`evolve_with_progress`).
"""

from __future__ import annotations

import argparse
import sqlite3
import sys
from pathlib import Path
from typing import Any

from analyses.cli.args import (
    add_executor_arguments,
    add_ga_arguments,
    biped_of,
    ga_of,
    positive,
    problem_spec,
    run_set,
    synthetic_of,
    where_of,
)
from analyses.cli.runs import print_runs
from analyses.output.progress import progress_bar
from evolve.ga import GenerationStats
from evolve.lineage import Lineage
from evolve.runs import create_runs, evolve_runs, generations_left, resume_targets
from evolve.store import open_store
from landscape.errors import InputError


def start_runs(args: argparse.Namespace, problems: list[Any] | None) -> tuple[sqlite3.Connection, list[int]]:
    """Opens the store as ``--resume``/``--force`` ask and returns it with the runs to evolve.

    A new store gets ``--runs`` runs of each problem; a resumed one, its unfinished runs (raised to
    ``--generations`` if given). ``problems`` are built from the flags before the store is touched
    (``None`` when resuming). The store is closed again if anything fails.
    """
    if args.resume and args.force:
        raise InputError("--resume continues a store and --force replaces it; pass one of them")
    ga = None if args.resume else ga_of(args)  # every flag is checked before the store is touched
    con = open_store(Path(args.db), mode="append" if args.resume else "overwrite" if args.force else "create")
    try:
        if args.resume:
            return con, resume_targets(con, args.generations)
        runs: list[int] = []
        for problem in problems or []:
            runs += create_runs(con, args.runs, seed=args.seed, problem=problem.describe(), ga=ga)
        return con, runs
    except BaseException:
        con.close()
        raise


def evolve_with_progress(con: sqlite3.Connection, runs: list[int], args: argparse.Namespace, path: Path) -> int:
    """Evolves runs of a store one after another with a progress bar; returns the exit status.

    On Ctrl-C the running runs are marked stopped (their last committed generation stays) and the
    resume command is printed.
    """
    bar = progress_bar(generations_left(con, runs), "evolve", "gen")
    spent = [0, 0.0]

    def tick(s: GenerationStats) -> None:
        spent[0] += s.evaluations
        spent[1] += s.seconds
        bar.set_postfix_str(f"run {s.run} gen {s.generation} best {s.best:.2f} mean {s.mean:.2f} "
                            f"{spent[0] / max(spent[1], 1e-9):.0f} eval/s")
        bar.update(1)

    try:
        evolve_runs(con, runs, where_of(args).start, on_generation=tick)
    except KeyboardInterrupt:
        bar.close()
        print(f"stopped; continue with: landscape {args.command} --db {path} --resume", file=sys.stderr)
        return 130
    bar.close()
    return 0


def run(args: argparse.Namespace) -> int:
    """Evolves (or resumes) runs of one run set, or of a synthetic problem, into a lineage store."""
    path = Path(args.db)
    problems = None
    if not args.resume:
        problems = [synthetic_of(args) if args.problem is not None else biped_of(args, args.run_set)]
    con, runs = start_runs(args, problems)
    try:
        if not runs:
            print(f"{path}: every run is completed; nothing to resume")
            return 0
        code = evolve_with_progress(con, runs, args, path)
    finally:
        con.close()
    if code:
        return code
    with Lineage(path) as lin:
        print_runs(lin, runs)
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape evolve``."""
    p = sub.add_parser("evolve", help="evolve runs of a run set into a lineage store",
                       description="The paper's GA; every individual and mutation goes to an SQLite store.")
    what = p.add_mutually_exclusive_group()
    what.add_argument("--run-set", type=run_set, default=2, help="1-4 (default 2)")
    what.add_argument("--problem", type=problem_spec, metavar="NAME[:ARGS]",
                      help="a synthetic problem instead of the biped, e.g. bypass:n_control=60,n_morphology=3 "
                           "(bypass, rugged or multilinear; ARGS are its keyword arguments)")
    p.add_argument("--runs", type=positive, default=1, help="independent runs (seeds derived from --seed)")
    add_ga_arguments(p, population=300, generations=299)
    p.add_argument("--seed", type=int, default=0, help="experiment seed (default 0)")
    add_executor_arguments(p)
    p.add_argument("--db", required=True, metavar="FILE", help="the lineage store (SQLite)")
    p.add_argument("--resume", action="store_true", help="continue the unfinished runs of an existing store")
    p.add_argument("--force", action="store_true", help="replace an existing store")
    p.set_defaults(func=run)
