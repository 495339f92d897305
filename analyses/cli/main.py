"""The ``landscape`` command line: one module per command, registered here in help order.

Every command has ``--help``. Errors are one line on stderr (``landscape <command>: error:
...``) and a non-zero exit, never a traceback.
"""

from __future__ import annotations

import argparse
import sqlite3
import sys
from collections.abc import Callable, Sequence

from analyses.cli.parser import EXIT_USAGE, Commands, Parser

COMMANDS = (
    ("agents", "agents", "the paper's four agents and a sample of their landscapes"),
    ("evaluate", "evaluate", "evaluate one genome"),
    ("evolve", "evolve", "evolve runs of a run set into a lineage store"),
    ("import", "import_lineage", "a lineage from another EA into a store (docs/import.md)"),
    ("runs", "runs", "the runs of a lineage store"),
    ("replay", "replay", "re-simulate a logged individual (and film it)"),
    ("lineage", "lineage", "the ancestry of a logged individual, step by step"),
    ("bench", "bench", "speed: the loop against bare physics; the GA against its evaluations; solver fidelity"),
    ("compare", "compare", "evolve run sets side by side and compare their final bests (the main job)"),
    ("report-evolution", "report_evolution", "an evolution report: Fig. 2, final bests and gaits, timings"),
    ("knockout", "knockout", "what each mutation, and morphology, contributed to a child (Fig. 5)"),
    ("robustness", "robustness", "each final best's fitness from imperceptibly leaned starts"),
    ("smoothing", "smoothing", "how many starts smooth the biped: the spread under tiny steps, against K"),
    ("walks", "walks", "random, adaptive or ridge walks, full space against morphology frozen"),
    ("project", "project", "lineages in a PCA plane, or fitness on a plane through stored genomes"),
    ("bypass", "bypass", "does freeing the body lower the barrier between two genomes?"),
    ("bypass-power", "bypass_power", "the bypass detectors' power curves on synthetic bypass landscapes"),
    ("test-bypass", "test_bypass", "one bypass verdict a run set: the share of pairs holding a bypass"),
    ("report-landscape", "report_landscape", "a landscape report: walks, a Fig. 6 plane, bypass verdicts"),
    ("report-networks", "report_networks", "a network report: LONs body free against frozen, STNs of runs"),
    ("lon", "lon", "local optima networks, full space against morphology frozen, or of a trace"),
    ("stn", "stn", "search trajectory networks of stored runs, per run set and merged"),
    ("study", "study", "run a study file's runs, archiving each, or say how far it has come"),
    ("report-replication", "report_replication", "the replication report from a study's archives"),
    ("report-engines", "report_engines", "each landscape conclusion on two engines, from two studies' archives"),
    ("report", "report", "one self-contained HTML page of a report folder (or of a folder of them)"),
    ("backup", "backup", "copy a store safely, even while a run is writing it"),
)
"""Each command in help order: its name, its module ``analyses.cli.<module>`` (with ``add_command(subparsers)``
and ``run(args)``), and its line in ``landscape --help``. A module is imported only when its command is parsed."""


def build_parser(*, lazy: bool = False) -> argparse.ArgumentParser:
    """The argument parser of every command; ``lazy``: each command's built only when it is parsed (as ``main``)."""
    parser = Parser(prog="landscape", description="Fitness landscapes of the Bongard & Paul (2001) biped.")
    parser.add_argument("--version", action=_Version,
                        help="the version, the package versions that decide a fitness, and the numerics floor")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND", parser_class=Parser,
                                action=Commands)
    for name, module, help in COMMANDS:
        sub.register(name, module, help)
    if not lazy:
        sub.build_all()
    return parser


def version_line() -> str:
    """``landscape 0.1.0 (pybullet 3.2.7, numpy 2.4.6; numerics: x86-64 glibc libm, FMA variants)``."""
    from evolve.provenance import versions

    v = versions()
    return (f"landscape {v['landscape']} (pybullet {v['pybullet']}, numpy {v['numpy']}, Python {v['python']} on "
            f"{v['machine']}; numerics: {v['numerics']})")


class _Version(argparse._VersionAction):
    """``--version``, its line read only when asked for (the versions import numpy and the engines)."""

    def __call__(self, parser: argparse.ArgumentParser, *args: object) -> None:
        self.version = version_line()
        super().__call__(parser, *args)  # type: ignore[arg-type]


def _actionable() -> tuple[type[Exception], ...]:
    """What a user can act on: ``ValueError`` (``InputError``), and the worker errors of the evolve modules loaded.

    An error's module is loaded before it is raised, so one not loaded raised nothing, and the CLI
    does not load evolve only to learn that.
    """
    errors: list[type[Exception]] = [ValueError]
    for module, name in (("evolve.pool", "WorkersDiedError"), ("evolve.workers", "CanaryError")):
        if module in sys.modules:
            errors.append(getattr(sys.modules[module], name))
    return tuple(errors)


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
    parser = build_parser(lazy=True)
    args = parser.parse_args(argv)
    func: Callable[[argparse.Namespace], int] = args.func
    prog = f"landscape {args.command}"
    from analyses.output.provenance import running

    try:
        with running(sys.argv[1:] if argv is None else argv):
            return func(args)
    except _actionable() as exc:  # InputError, and what a user can act on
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
