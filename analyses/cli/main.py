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
    import_lineage,
    knockout,
    lineage,
    lon,
    project,
    replay,
    report,
    report_engines,
    report_evolution,
    report_landscape,
    report_networks,
    report_replication,
    robustness,
    runs,
    smoothing,
    stn,
    study,
    test_bypass,
    walks,
)
from analyses.cli.args import EXIT_USAGE, Parser
from analyses.output.provenance import running
from evolve.pool import WorkersDiedError
from evolve.provenance import versions
from evolve.workers import CanaryError

COMMANDS = (agents, evaluate, evolve, import_lineage, runs, replay, lineage, bench, compare, report_evolution, knockout,
            robustness, smoothing, walks, project, bypass, bypass_power, test_bypass, report_landscape, report_networks,
            lon, stn, study, report_replication, report_engines, report, backup)
"""The command modules; each has ``add_command(subparsers)`` and ``run(args)``."""


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of every command."""
    parser = Parser(prog="landscape", description="Fitness landscapes of the Bongard & Paul (2001) biped.")
    parser.add_argument("--version", action="version", version=version_line(),
                        help="the version, the package versions that decide a fitness, and the numerics floor")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND", parser_class=Parser)
    for command in COMMANDS:
        command.add_command(sub)
    return parser


def version_line() -> str:
    """``landscape 0.1.0 (pybullet 3.2.7, numpy 2.4.6; numerics: x86-64 glibc libm, FMA variants)``."""
    v = versions()
    return (f"landscape {v['landscape']} (pybullet {v['pybullet']}, numpy {v['numpy']}, Python {v['python']} on "
            f"{v['machine']}; numerics: {v['numerics']})")


RESUMABLE = ("evolve", "compare")
"""The commands that write runs a ``--resume`` continues."""


def _after_sqlite_error(command: str, exc: sqlite3.Error) -> str:
    """What to do after an SQLite error: resume, where a command writes runs; otherwise check the file."""
    if command in RESUMABLE:
        return "nothing committed was lost (pass --resume to continue a run)"
    if any(s in str(exc) for s in ("malformed", "not a database", "corrupt")):
        return "a file it read is damaged: restore it from a backup"
    return "run the command again once the cause (a locked file, a full disk) is fixed"


_REMEDIES = (
    ("pass --resume to continue it or --force to replace it", ("--resume", "--force"),
     "move it away or give another path"),
    ("pass --force to make it again", ("--force",), "delete it and make it again with the command that wrote it"),
    ("then pass --resume", ("--resume",), "then run the same command again"),
    ("pass --resume to continue a run", ("--resume",), "run the same command again to continue"),
    ("pass another --db", ("--db",), "give another file"),
)
"""Remedies the lower layers word for the commands that write stores, and their words for a command without
those flags (a message names only flags its command has)."""


def command_flags(parser: argparse.ArgumentParser, argv: Sequence[str]) -> set[str]:
    """The option strings of the (sub)command ``argv`` runs: ``study run``'s, not ``landscape``'s."""
    flags: set[str] = set()
    words = [a for a in argv if not a.startswith("-")]
    current = parser
    while True:
        flags = {o for a in current._actions for o in a.option_strings}
        sub = next((a for a in current._actions if isinstance(a, argparse._SubParsersAction)), None)
        name = next((w for w in words if sub is not None and w in sub.choices), None)
        if sub is None or name is None:
            return flags
        words = words[words.index(name) + 1:]
        current = sub.choices[name]


def remedy(message: str, flags: set[str]) -> str:
    """The message with each remedy that names a flag the command lacks said in that command's terms."""
    for phrase, needs, instead in _REMEDIES:
        if phrase in message and not set(needs) <= flags:
            message = message.replace(phrase, instead)
    return message


def interrupted(args: argparse.Namespace) -> str:
    """What a Ctrl-C lost, and how ``--cache`` keeps it, for a command that has the flag."""
    if not hasattr(args, "cache"):
        return "interrupted; nothing it computed was kept and what it was writing is incomplete: run it again"
    if args.cache is None:
        return ("interrupted; the evaluations done so far were in memory only and are lost, and what it was writing "
                "is incomplete: pass --cache FILE to keep evaluations, so that a rerun does not simulate them again")
    return (f"interrupted; what it was writing is incomplete, but the evaluations done so far are kept in "
            f"{args.cache}: run the same command again and they are read from it, not simulated again")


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
        flags = command_flags(parser, sys.argv[1:] if argv is None else argv)
        print(f"{prog}: error: {remedy(str(exc), flags)}", file=sys.stderr)
        return EXIT_USAGE
    except sqlite3.Error as exc:  # a locked or full disk, a file changed under us: one line, not a traceback
        flags = command_flags(parser, sys.argv[1:] if argv is None else argv)
        print(f"{prog}: error: SQLite: {remedy(f'{exc}; {_after_sqlite_error(args.command, exc)}', flags)}",
              file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print(f"{prog}: {interrupted(args)}", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0
    except OSError as exc:  # what no check foresaw (a full disk, a folder made read-only meanwhile): one line
        where = f" {exc.filename}" if exc.filename else ""
        print(f"{prog}: error: cannot use{where}: {exc.strerror or exc}; fix that path (a folder where a file goes, "
              "permissions, free space) and run again", file=sys.stderr)
        return EXIT_USAGE


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
