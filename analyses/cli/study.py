"""``landscape study run|status|digest FILE``: a study that outlives its machine.

``run`` evolves every run the study file names and its archives lack, archiving each as it
completes; it resumes after a stop, a kill or a move to another machine (where the archives came
along and the stores did not), on local workers or a Dask cluster, the same bits on either.
``digest`` records the digests of archives an older version wrote (:mod:`evolve.archive_check`).
Progress (rate and ETA) goes to a bar on a terminal and, always, to ``study.log`` in the work
folder; on a log or a pipe a plain line every minute replaces the bar.
"""

from __future__ import annotations

import argparse
import sys
import time
from datetime import UTC, datetime
from typing import Any

from analyses.cli.args import add_executor_arguments, positive, print_json, where_of
from analyses.evolution.study_text import study_status_dict, study_status_text
from analyses.output.progress import progress_bar
from evolve.archive import ArchiveInfo
from evolve.ga import GenerationStats
from evolve.study import PlannedRun, check_study, record_digests, run_study
from evolve.study_fields import user_modules
from evolve.study_file import StudyFile, check_folders, read_study
from evolve.study_status import format_seconds, study_status

_PLAIN_EVERY = 60.0


def _stage(value: str) -> int:
    if value not in ("1", "2"):
        raise argparse.ArgumentTypeError(f"stage {value!r}: expected 1 (the first runs of every set) or 2 (all)")
    return int(value)


class _Progress:
    """A bar on a terminal, a plain line a minute otherwise, and every generation in the study's log."""

    def __init__(self, study: StudyFile, stage: int | None) -> None:
        status = study_status(study, stage=stage)
        self.total = status.generations_left
        self.bar = progress_bar(self.total, "study", "gen", plain=False)  # its own plain line a minute
        study.work.mkdir(parents=True, exist_ok=True)
        self.log = (study.work / "study.log").open("a")
        self.plain = not sys.stderr.isatty()
        self.start = self.last = time.monotonic()
        self.done = 0

    def line(self, text: str) -> None:
        stamp = datetime.now(UTC).isoformat(timespec="seconds")
        self.log.write(f"{stamp} {text}\n")
        self.log.flush()

    def rate_eta(self) -> str:
        elapsed = time.monotonic() - self.start
        rate = self.done / elapsed if elapsed > 0 else 0.0
        eta = (self.total - self.done) / rate if rate > 0 else None
        return f"{self.done}/{self.total} generations, {rate * 60:.1f} a minute, ETA {format_seconds(eta)}"

    def generation(self, run: PlannedRun, s: GenerationStats) -> None:
        self.done += 1
        self.bar.set_postfix_str(f"set {run.label} seed {run.seed} gen {s.generation} best {s.best:.2f}")
        self.bar.update(1)
        text = f"set {run.label} seed {run.seed} generation {s.generation} best {s.best:.2f}; {self.rate_eta()}"
        self.line(text)
        now = time.monotonic()
        if self.plain and now - self.last >= _PLAIN_EVERY:
            self.last = now
            print(text, file=sys.stderr, flush=True)

    def archived(self, run: PlannedRun, info: ArchiveInfo) -> None:
        text = (f"archived set {run.label} seed {run.seed}: {info.path.name}, {info.bytes / 1024:.0f} KiB, "
                f"{info.individuals} of {info.of_individuals} individuals")
        self.line(text)
        self.bar.write(text, file=sys.stderr) if not self.plain else print(text, file=sys.stderr, flush=True)

    def close(self) -> None:
        self.bar.close()
        self.log.close()


def say_imports(study: StudyFile) -> None:
    """Says, on stderr, which user's modules the runs about to be evolved or checked will import (their code runs).

    Reading the study file imported none of them; a set whose problem is a registered function
    imports that function's module when one of its runs is built.
    """
    for plan in study.sets:
        modules = [m for m in user_modules(plan.problem) if m not in sys.modules]
        if modules:
            print(f"set {plan.label}'s problem imports the user's module{'s' if len(modules) > 1 else ''} "
                  f"{', '.join(repr(m) for m in modules)} when its runs are built (its top-level code runs)",
                  file=sys.stderr)


def _run(args: argparse.Namespace) -> int:
    study = read_study(args.file)
    check_folders(study, write=True)
    say_imports(study)
    check_study(study)  # refused before the log or the work folder is written
    progress = _Progress(study, args.stage)
    progress.line(f"start: {progress.total} generations to evolve, {where_of(args)}")
    try:
        done = run_study(study, where_of(args).start, stage=args.stage, max_runs=args.max_runs,
                         on_generation=progress.generation, on_archived=progress.archived)
    except KeyboardInterrupt:
        progress.line("stopped by Ctrl-C")
        progress.close()
        print(f"stopped; continue with: landscape study run {args.file}", file=sys.stderr)
        return 130
    progress.line(f"end: {len(done)} runs archived")
    progress.close()
    print(f"{len(done)} runs archived this time")
    print(study_status_text(study, args.stage))
    return 0


def _status(args: argparse.Namespace) -> int:
    study = read_study(args.file)
    check_folders(study, write=False)
    if args.json:
        print_json(study_status_dict(study, args.stage))
    else:
        print(study_status_text(study, args.stage))
    return 0


def _digest(args: argparse.Namespace) -> int:
    study = read_study(args.file)
    added = record_digests(study)
    print(f"{study.archive / 'DIGESTS'}: {len(added)} archive{'s' if len(added) != 1 else ''} recorded"
          + (f" ({', '.join(p.name for p in added)})" if 0 < len(added) <= 5 else "")
          + ("" if added else " (every archive had its digest)"))
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape study run`` and ``landscape study status``."""
    p = sub.add_parser("study",
                       description="A study file (TOML) names run sets, seeds, protocol and physics; its runs are "
                                   "evolved into stores in its work folder and archived, compactly, beside it.")
    verbs = p.add_subparsers(dest="verb", required=True, metavar="VERB", parser_class=type(p))
    r = verbs.add_parser("run", help="evolve what the study's archives lack (resumable anywhere)")
    r.add_argument("file", metavar="FILE", help="the study file (TOML)")
    r.add_argument("--stage", type=_stage, help="only the runs of stage 1, or of stages 1 and 2 (default: all)")
    r.add_argument("--max-runs", type=positive, metavar="N", help="stop after archiving N runs (default: all)")
    add_executor_arguments(r)
    r.set_defaults(func=_run)
    s = verbs.add_parser("status", help="what is archived, what is in progress, what is left and how long")
    s.add_argument("file", metavar="FILE", help="the study file (TOML)")
    s.add_argument("--stage", type=_stage, help="count only the runs of stage 1 (default: all)")
    s.add_argument("--json", action="store_true", help="print JSON")
    s.set_defaults(func=_status)
    d = verbs.add_parser("digest", help="record the SHA-256 of each archive without one in DIGESTS (once checked)",
                         description="Archives written before digests existed get theirs in the archive folder's "
                                     "DIGESTS once SQLite finds every page whole and the study its run; readers "
                                     "then refuse any changed byte. No archive is rewritten.")
    d.add_argument("file", metavar="FILE", help="the study file (TOML)")
    d.set_defaults(func=_digest)
