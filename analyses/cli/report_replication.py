"""``landscape report-replication FILE``: the replication report, remade from a study's archives at any stage."""

from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from analyses.cli.args import add_executor_arguments, check_output, command_line, positive, where_of
from analyses.knockout.matched_null import NullSettings
from evolve.cache import MEMORY
from evolve.executors import Where
from evolve.study_file import StudyFile, check_folders, read_study
from landscape.errors import InputError


@dataclass(frozen=True)
class Settings:
    """The command's settings, from its flags (see :func:`add_command` for each).

    Attributes:
        file: The study file.
        out: The report's folder (None: the study file's).
        check: Only check the report against the folder's archives.
        plan: Only print what the report would cost (``--dry-run``; with ``null``, the matched null sampled).
        starts: The smoothed re-scoring's starts.
        rescoring: Score the final bests again.
        knockouts: Knock out every improvement.
        null: The matched null (None: not drawn).
        gaits: Film the final bests.
        cache: The evaluation cache (None: in memory).
        where: Where evaluations run.
    """

    file: str
    out: str | None
    check: bool
    plan: bool
    starts: int
    rescoring: bool
    knockouts: bool
    null: NullSettings | None
    gaits: bool
    cache: str | None
    null_journal: str | None
    where: Where

    @classmethod
    def of(cls, args: argparse.Namespace) -> Settings:
        """From the parsed flags, refusing those that do not go together."""
        if args.null_draws and not args.knockouts:
            raise InputError("--null-draws sets the knockouts' matched null: pass --knockouts with it")
        if args.null_journal and not args.null_draws:
            raise InputError("--null-journal keeps the matched null's runs: pass --knockouts --null-draws N with it")
        if args.dry_run and args.check:
            raise InputError("--dry-run and --check each only read: pass one of them")
        return cls(file=args.file, out=args.out, check=args.check, plan=args.dry_run, starts=args.starts,
                   rescoring=not args.no_rescore, knockouts=args.knockouts,
                   null=NullSettings(draws=args.null_draws) if args.null_draws else None, gaits=args.gaits,
                   cache=args.cache, null_journal=args.null_journal, where=where_of(args))


def plan(s: Settings, study: StudyFile) -> list[str]:
    """What the report would cost, counted from the archives (the matched null sampled when asked for)."""
    from analyses.replication.collect import collect
    from analyses.replication.null_cost import null_cost
    from analyses.replication.plan import plan_lines, replication_plan

    runs = collect(study)
    journaled: frozenset[str] = frozenset()
    if s.null_journal is not None:
        from analyses.knockout.null_journal import NullJournal

        journaled = NullJournal(s.null_journal).runs
    sample = None if s.null is None else null_cost(runs, settings=s.null, journaled=journaled)
    lines = plan_lines(replication_plan(runs, starts=s.starts, rescoring=s.rescoring, knockouts=s.knockouts,
                                        gaits=s.gaits, null=s.null, sample=sample, journaled=journaled))
    if s.null_journal is not None:
        lines.append(f"matched null journal {s.null_journal}: {len(journaled)} runs' null, left out of the count above "
                     "for the runs of this study; a line is read, not drawn, when its run's knockouts and the null's "
                     "settings match its key (known only once the knockouts are run)")
    return lines


def run(args: argparse.Namespace) -> int:
    """Reads the archives, scores the final bests again, tests the claims and writes the report."""
    from analyses.replication.manifest import check_report, differences, recorded_set, study_archives
    from analyses.replication.report import write_replication
    from analyses.replication.study_result import replicate

    s = Settings.of(args)
    study = read_study(s.file)
    check_folders(study, write=False)  # an archive folder that is a file would read as no archives
    out = Path(s.out) if s.out else study.path.parent
    if s.plan:  # counts, writes nothing; on stderr, as every command's plan (stdout stays the report's summary)
        for line in plan(s, study):
            print(f"landscape report-replication: plan: {line}", file=sys.stderr)
        return 0
    check_output(out, directory=True)  # before the archives are read and scored again
    if s.null_journal is not None:  # a file that is not a null journal is refused before any work
        from analyses.knockout.null_journal import NullJournal

        NullJournal(s.null_journal)
    if s.check:  # reads the archives' bytes and the report's record; writes nothing
        print(check_report(out / "summary.json", study_archives(study)))
        return 0
    old = recorded_set(out / "summary.json")
    result = replicate(study, where=s.where, cache=s.cache or MEMORY, starts=s.starts, rescoring=s.rescoring,
                       knockouts=s.knockouts, gaits=s.gaits, null=s.null, null_journal=s.null_journal,
                       progress=True)
    written = write_replication(result, out, command=command_line())
    print(f"{result.runs.stage_text}; wrote {out}/: {', '.join(p.name for p in written)}")
    if old is not None and differences(old, result.runs.archives):
        print(f"NOTE: the report it replaced was made from other archives: it "
              f"{'; it '.join(differences(old, result.runs.archives))}")
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape report-replication``."""
    p = sub.add_parser("report-replication",
                       description="Table 2 at this stage of the study, Fig. 2 bands, ECDFs, H1-H4 with A12, Holm "
                                   "and detectable effects, the winner's curse and the bodies, from the archives.")
    p.add_argument("file", metavar="FILE", help="the study file (TOML)")
    p.add_argument("--out", metavar="DIR", help="the report's folder (default: the study file's)")
    p.add_argument("--check", action="store_true", help="only say whether the report in the folder was made from "
                   "exactly the archives the folder holds (names and SHA-256), and fail if not; writes nothing")
    p.add_argument("--dry-run", action="store_true", help="print the plan and stop: the evaluations the report would "
                   "take with these flags, and their time at the study's own rate; writes nothing and simulates "
                   "nothing, except with --null-draws: the matched null's acceptance is then sampled (40 random "
                   "children of 12 events a variable set, about 1,000 evaluations)")
    p.add_argument("--starts", type=positive, default=5, help="leaned starts of the smoothed re-scoring (default 5)")
    p.add_argument("--no-rescore", action="store_true", help="skip scoring the final bests again")
    p.add_argument("--knockouts", action="store_true",
                   help="knock out every best-so-far improvement of every run, against random edits of its kind")
    p.add_argument("--null-draws", type=positive, metavar="N", help="with --knockouts, set every body-editing "
                   "improvement against N random children of its parent kept, like it, for beating the previous best "
                   "(at least 20 advised; costly on the biped: see --dry-run)")
    p.add_argument("--gaits", action="store_true", help="film each set's fittest final best, its fittest real walker "
                   "and its median run as GIFs in the report (about 5-70 s of one core a film)")
    p.add_argument("--null-journal", metavar="FILE", help="with --null-draws, append each run's matched null to FILE "
                   "as one JSON line once drawn, and read the runs it holds instead of drawing them: a report killed "
                   "or moved to a fresh machine resumes losing at most the run in progress (commit FILE as it grows)")
    p.add_argument("--cache", metavar="FILE", help="an evaluation cache for the re-scoring (default: in memory)")
    add_executor_arguments(p)
    p.set_defaults(func=run)
