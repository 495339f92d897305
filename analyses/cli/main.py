"""The ``landscape`` command line: one module per command, registered here in help order.

Every command has ``--help``. Errors are one line on stderr (``landscape <command>: error:
...``) and a non-zero exit, never a traceback.
"""

from __future__ import annotations

import argparse
import sqlite3
import sys
from collections.abc import Callable, Sequence

from analyses.cli import (
    agents,
    backup,
    bench,
    bypass,
    bypass_power,
    compare,
    evaluate,
    evolve,
    knockout,
    lineage,
    lon,
    project,
    replay,
    report,
    report_evolution,
    report_landscape,
    report_networks,
    report_replication,
    robustness,
    runs,
    smoothing,
    stn,
    study,
    walks,
)
from analyses.cli.args import EXIT_USAGE, Parser
from analyses.output.provenance import running
from evolve.pool import WorkersDiedError
from evolve.workers import CanaryError

COMMANDS = (agents, evaluate, evolve, runs, replay, lineage, bench, compare, report_evolution, knockout, robustness,
            smoothing, walks, project, bypass, bypass_power, report_landscape, report_networks, lon, stn,
            study, report_replication, report, backup)
"""The command modules; each has ``add_command(subparsers)`` and ``run(args)``."""


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of every command."""
    parser = Parser(prog="landscape", description="Fitness landscapes of the Bongard & Paul (2001) biped.")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND", parser_class=Parser)
    for command in COMMANDS:
        command.add_command(sub)
    return parser


RESUMABLE = ("evolve", "compare")
"""The commands that write runs a ``--resume`` continues."""


def _after_sqlite_error(command: str, exc: sqlite3.Error) -> str:
    """What to do after an SQLite error: resume, where a command writes runs; otherwise check the file."""
    if command in RESUMABLE:
        return "nothing committed was lost (pass --resume to continue a run)"
    if any(s in str(exc) for s in ("malformed", "not a database", "corrupt")):
        return "a file it read is damaged: restore it from a backup"
    return "run the command again once the cause (a locked file, a full disk) is fixed"


def main(argv: Sequence[str] | None = None) -> int:
    """Runs the command line; returns the exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    func: Callable[[argparse.Namespace], int] = args.func
    prog = f"landscape {args.command}"
    try:
        with running(sys.argv[1:] if argv is None else argv):
            return func(args)
    except (ValueError, WorkersDiedError, CanaryError) as exc:  # InputError, and what a user can act on
        print(f"{prog}: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except sqlite3.Error as exc:  # a locked or full disk, a file changed under us: one line, not a traceback
        print(f"{prog}: error: SQLite: {exc}; {_after_sqlite_error(args.command, exc)}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print(f"{prog}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
