"""``landscape report-replication FILE``: the replication report, remade from a study's archives at any stage."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from analyses.cli.args import add_executor_arguments, check_output, command_line, positive, where_of
from analyses.cli.study import check_folders
from analyses.knockout.matched_null import NullSettings
from analyses.replication.manifest import check_report, differences, recorded_set, study_archives
from analyses.replication.report import write_replication
from analyses.replication.study_result import replicate
from evolve.cache import MEMORY
from evolve.study_file import read_study
from landscape.errors import InputError


def run(args: argparse.Namespace) -> int:
    """Reads the archives, scores the final bests again, tests the claims and writes the report."""
    study = read_study(args.file)
    check_folders(study, write=False)  # an archive folder that is a file would read as no archives
    out = Path(args.out) if args.out else study.path.parent
    check_output(out, directory=True)  # before the archives are read and scored again
    if args.check:  # reads the archives' bytes and the report's record; writes nothing
        print(check_report(out / "summary.json", study_archives(study)))
        return 0
    if args.null_draws and not args.knockouts:
        raise InputError("--null-draws sets the knockouts' matched null: pass --knockouts with it")
    old = recorded_set(out / "summary.json")
    result = replicate(study, where=where_of(args), cache=args.cache or MEMORY, starts=args.starts,
                       rescoring=not args.no_rescore, knockouts=args.knockouts, gaits=args.gaits,
                       null=NullSettings(draws=args.null_draws) if args.null_draws else None)
    written = write_replication(result, out, command=command_line())
    print(f"{result.runs.stage_text}; wrote {out}/: {', '.join(p.name for p in written)}")
    if old is not None and differences(old, result.runs.archives):
        print(f"NOTE: the report it replaced was made from other archives: it "
              f"{'; it '.join(differences(old, result.runs.archives))}")
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape report-replication``."""
    p = sub.add_parser("report-replication", help="the replication report from a study's archives",
                       description="Table 2 at this stage of the study, Fig. 2 bands, ECDFs, H1-H4 with A12, Holm "
                                   "and detectable effects, the winner's curse and the bodies, from the archives.")
    p.add_argument("file", metavar="FILE", help="the study file (TOML)")
    p.add_argument("--out", metavar="DIR", help="the report's folder (default: the study file's)")
    p.add_argument("--check", action="store_true", help="only say whether the report in the folder was made from "
                   "exactly the archives the folder holds (names and SHA-256), and fail if not; writes nothing")
    p.add_argument("--starts", type=positive, default=5, help="leaned starts of the smoothed re-scoring (default 5)")
    p.add_argument("--no-rescore", action="store_true", help="skip scoring the final bests again")
    p.add_argument("--knockouts", action="store_true",
                   help="knock out every best-so-far improvement of every run, against random edits of its kind")
    p.add_argument("--null-draws", type=positive, metavar="N", help="with --knockouts, set every body-editing "
                   "improvement against N random children of its parent kept, like it, for beating the previous best "
                   "(at least 20 advised; costly on the biped: about 100 tries a kept child)")
    p.add_argument("--gaits", action="store_true", help="film each set's fittest final best as a GIF in the report "
                   "(about 10-70 s of one core a film)")
    p.add_argument("--cache", metavar="FILE", help="an evaluation cache for the re-scoring (default: in memory)")
    add_executor_arguments(p)
    p.set_defaults(func=run)
