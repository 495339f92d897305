"""``landscape report-engines STUDY --against OTHER``: each landscape conclusion on two engines, from two studies."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from analyses.cli.args import (
    add_cache_argument,
    add_executor_arguments,
    check_cache,
    check_output,
    command_line,
    positive,
    where_of,
)
from analyses.cli.bounds import MAX_STARTS, count
from analyses.cli.settings import add_dry_run, add_setting, settings_of
from analyses.engines.study import EnginesSettings, EnginesStudy, PartPlan, read_pair
from landscape.errors import InputError

MOST_NEIGHBOURS, MOST_PAIRS = 10_000, 100_000
"""The largest values the flags take (a bound, not a default)."""


def settings(args: argparse.Namespace) -> EnginesSettings:
    """The flags as the study's settings, refusing those that set a part not asked for."""
    for flag, name, part in (("--null-draws", "null_draws", "knockouts"), ("--chaos-starts", "chaos_starts", "chaos"),
                             ("--neighbours", "neighbours", "chaos")):
        if getattr(args, name) is not None and not getattr(args, part):
            raise InputError(f"{flag} is a setting of --{part}: pass --{part} with it")
    for flag, name in (("--bypass-starts", "bypass_starts"), ("--bypass-measure-starts", "bypass_measure_starts")):
        if getattr(args, name) is not None and args.bypass_pairs is None:
            raise InputError(f"{flag} is a setting of --bypass-pairs: pass --bypass-pairs N with it")
    return settings_of(EnginesSettings, args)


def plan_lines(parts: tuple[PartPlan, ...]) -> list[str]:
    """The plan in words, a part an engine, and the total.

    The knockouts' count is a bound (the matched null draws until its children beat the previous
    best); the bypass part's is test-bypass's own estimate, ``about``: the follow search's guard
    profiles and noise steps are not in it (6,829 asked against 6,495 planned on the test's ridge).
    """
    from analyses.output.progress import duration_text

    bound = {"knockouts": "at most ", "bypass": "about "}  # the matched null's draws; the follow search's extras
    lines = [f"{p.part}, {p.engine}: {bound.get(p.part, '')}{p.evaluations:,} evaluations, "
             f"{p.simulations:,} simulations, about {duration_text(p.seconds)} at the study's rate ({p.note})"
             for p in parts]
    total = sum(p.seconds for p in parts)
    return [*lines, f"in all: {sum(p.simulations for p in parts):,} simulations, about {duration_text(total)}; "
                    "H1 and the old rule's walkers read the archives only"]


def summary_lines(result: Any) -> list[str]:
    """One line a conclusion (both engines, and the agreement), then the walkers."""
    from analyses.engines.verdict import interval_text

    lines = [f"{s.engine}: {s.stage}" for s in result.sides]
    for c in result.conclusions:
        cells = "; ".join(f"{r.engine} {interval_text(r) if r.tested else ''} {c.verdict(r)}".replace("  ", " ")
                          for r in c.readings)
        lines.append(f"{c.name}: {cells} -> {c.agreement}")
    for i, rs in enumerate(result.pair.run_sets):
        counts = ", ".join(f"{s.engine} {s.walkers[s.labels[i]][1]}/{s.walkers[s.labels[i]][2]} of "
                           f"{s.walkers[s.labels[i]][0]}" for s in result.sides)
        lines.append(f"run set {rs} real walkers (old rule/slip rule): {counts}")
    return lines


def run(args: argparse.Namespace) -> int:
    """Settings, the study (both archives read), its plan, the run, the report, the summary."""
    from analyses.engines.render import write_engines

    s = settings(args)
    check_cache(args.cache)
    if args.null_journal is not None:
        if not s.knockouts:
            raise InputError("--null-journal keeps the knockouts' matched null: pass --knockouts with it")
        from analyses.knockout.null_journal import NullJournal

        NullJournal(args.null_journal)  # a file that is not a null journal is refused before any work
    if args.bypass_journal is not None:
        if s.bypass_pairs is None:
            raise InputError("--bypass-journal keeps the bypass verdicts' pairs: pass --bypass-pairs N with it")
        from analyses.bypass.journal import Journal

        check_output(args.bypass_journal, directory=False, flag="--bypass-journal")
        Journal(args.bypass_journal, flag="--bypass-journal")  # not a bypass journal: refused before any work
    pair = read_pair(args.study, args.against)
    out = Path(args.out) if args.out else pair.studies[0].path.parent
    check_output(out, directory=True)  # before the archives are read
    study = EnginesStudy.read(pair, s)
    where = where_of(args)
    parts = study.plan(where, bypass_journal=args.bypass_journal, null_journal=args.null_journal)
    for line in plan_lines(parts):
        print(f"landscape report-engines: plan: {line}", file=sys.stderr)
    if args.dry_run:
        return 0
    result = study.run(where=where, cache=args.cache or ":memory:", null_journal=args.null_journal,
                       bypass_journal=args.bypass_journal)
    written = write_engines(result, out, command=command_line())
    for line in summary_lines(result):
        print(line)
    print(f"wrote {out}/: {', '.join(p.name for p in written)}")
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape report-engines``."""
    p = sub.add_parser("report-engines",
                       description="Two studies of the same run sets under two engines (matched by run_set; each "
                                   "study's engine from its physics): H1 (set 2 above set 1) with its detectable A12, "
                                   "the real walkers under the old rule and the slip rule, and, when asked for, the "
                                   "knockouts against the selection-matched null, the smoothed chaos and bypass "
                                   "verdicts on the same number of pairs at the validated budget. Each conclusion: "
                                   "its statistic and interval on each engine, a verdict on each, and whether it "
                                   "holds on both, one or neither (no verdict before both studies' planned counts).")
    p.add_argument("study", metavar="STUDY", help="a study file (TOML)")
    p.add_argument("--against", required=True, metavar="OTHER", help="the study of the same run sets under the "
                   "other engine")
    p.add_argument("--out", metavar="DIR", help="the report's folder (default: STUDY's)")
    add_dry_run(p)
    p.add_argument("--knockouts", action="store_true", help="knock out every improvement of the body sets against "
                   "the selection-matched null (costly on the biped: see --dry-run)")
    add_setting(p, "--null-draws", EnginesSettings, type=positive, metavar="N",
                help="with --knockouts, random children kept an event (default {default}, the replication's)")
    p.add_argument("--chaos", action="store_true", help="the final bests under Gaussian and one-gene steps of 1e-4, "
                   "at 1 start and smoothed over --chaos-starts")
    add_setting(p, "--chaos-starts", EnginesSettings, type=count("starts", MAX_STARTS), metavar="K",
                help="with --chaos, the smoothed landscape's starts (default {default})")
    add_setting(p, "--neighbours", EnginesSettings, type=count("neighbours", MOST_NEIGHBOURS), metavar="N",
                help="with --chaos, steps of each kind around each final best (default {default})")
    add_setting(p, "--bypass-pairs", EnginesSettings, type=count("pairs", MOST_PAIRS), metavar="N",
                help="bypass verdicts of the body set on N pairs an engine at most, as many on both, at the "
                     "validated budget (default: not measured)")
    add_setting(p, "--bypass-starts", EnginesSettings, type=count("starts", MAX_STARTS), metavar="K",
                help="with --bypass-pairs, search the paths over K starts (default {default}: on a twin as chaotic "
                     "as today's biped a one-start search found no bypass, docs/bypass.md)")
    add_setting(p, "--bypass-measure-starts", EnginesSettings, type=count("starts", MAX_STARTS), metavar="K",
                help="with --bypass-pairs, profile the paths found over K starts (default {default})")
    p.add_argument("--null-journal", metavar="FILE", help="with --knockouts, append each run's matched null (both "
                   "engines') to FILE as one JSON line once drawn, and read the runs it holds instead of drawing them: "
                   "a report killed or moved to a fresh machine resumes losing at most the run in progress")
    p.add_argument("--bypass-journal", metavar="FILE", help="with --bypass-pairs, append each finished pair (both "
                   "engines') to FILE as one JSON line, and read the pairs it holds instead of searching them "
                   "(test-bypass's --journal)")
    add_cache_argument(p)
    add_executor_arguments(p)
    p.set_defaults(func=run)
