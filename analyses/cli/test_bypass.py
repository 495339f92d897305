"""``landscape test-bypass``: one bypass verdict a run set, from stores or a study's archives."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from analyses.bypass.run_set_plan import BypassTestSettings
from analyses.bypass.validated import SIMULATED_SMOOTHING, VALIDATED_REPLICATES
from analyses.cli.args import (
    add_cache_argument,
    add_executor_arguments,
    check_cache,
    check_output,
    check_stores,
    command_line,
    positive_float,
    progress,
    run_sets,
    where_of,
)
from analyses.cli.bounds import MAX_STARTS, count, seed

DEFAULTS = BypassTestSettings()


def _rate(value: str) -> tuple[int, int]:
    try:
        right, tried = (int(v) for v in value.split("/"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{value!r}: expected RIGHT/TRIED, e.g. 18/20") from None
    return right, tried


def _share(value: str) -> float:
    try:
        x = float(value)
    except ValueError:
        x = float("nan")
    if not 0 < x < 1:
        raise argparse.ArgumentTypeError(f"{value!r}: expected a number strictly between 0 and 1")
    return x


_MOST_BUDGET = 10_000_000


def _budget(value: str) -> int | tuple[tuple[int, int], ...]:
    """``EVALS`` for every run set, or ``SET=EVALS,...`` by run set (a biped run set's number)."""
    if "=" not in value:
        return count("evaluations a path", _MOST_BUDGET)(value)
    out = []
    for part in value.split(","):
        key, _, n = part.partition("=")
        try:
            pair = int(key), int(n)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{part!r}: expected SET=EVALS, a run set's number and whole "
                                             "evaluations a path, as 2=1460,4=2961") from None
        if not 1 <= pair[1] <= _MOST_BUDGET or pair[0] in dict(out):
            raise argparse.ArgumentTypeError(f"{part!r}: expected 1 to {_MOST_BUDGET:,} evaluations a path, each run "
                                             "set once")
        out.append(pair)
    return tuple(out)


def settings_of(args: argparse.Namespace) -> BypassTestSettings:
    """The flags as the study's settings (checked there, once)."""
    budget, budgets = (None, args.budget) if isinstance(args.budget, tuple) else (args.budget, ())
    return BypassTestSettings(improvements=args.improvements, finals=args.final_pairs, budget=budget, budgets=budgets,
                              replicates=args.replicates, search=args.search, starts=args.starts,
                              measure_starts=args.measure_starts, quantile=args.quantile, confidence=args.confidence,
                              alpha=args.alpha, false_rate=args.false_rate, detection=args.detection,
                              minutes=args.minutes, seed=args.seed)


def run(args: argparse.Namespace) -> int:
    """Settings, the study's plan, run, the renderer, the summary."""
    check_stores(args.db)  # before the work's modules load: a wrong path is refused at once
    if args.out is not None:
        check_output(args.out, directory=True)
    check_cache(args.cache)
    from analyses.bypass.journal import Journal
    from analyses.bypass.run_set_plan import plan_bypass_test
    from analyses.bypass.run_set_report import plan_lines, summary_lines, write_bypass_test
    from analyses.bypass.run_set_test import journaled, run_bypass_test
    from analyses.output.staging import staged_folder

    journal = None
    if args.journal is not None:
        out = Path(args.out) if args.out is not None else None
        inside_out = out is not None and Path(args.journal).parent == out and not out.exists()
        if not inside_out:  # a journal in the --out folder still to be made is checked with that folder
            check_output(args.journal, directory=False, flag="--journal")
        journal = Journal(args.journal)
    settings = settings_of(args)
    plan = plan_bypass_test(args.db, settings, run_sets=args.run_sets or (), where=where_of(args))
    for line in plan_lines(plan):
        print(line if line.startswith("landscape ") else f"landscape test-bypass: {line}", file=sys.stderr)
    done, planned = journaled(plan, journal) if journal is not None else 0, sum(len(p.pairs) for p in plan.run_sets)
    if journal is not None:
        print(f"landscape test-bypass: journal {args.journal}: {done} of the {planned} pairs done (read, not searched)",
              file=sys.stderr)
    if args.dry_run:
        return 0
    with progress(planned, "test-bypass", "pair", initial=done) as bar:  # the pairs read count, outside the rate
        def step(what: str, finished: int) -> None:
            bar.set_description(what[:100])
            bar.update(finished)

        result = run_bypass_test(plan, stores=args.db, where=where_of(args), cache=args.cache or ":memory:",
                                 progress=step, journal=journal)
    if args.out is not None:
        with staged_folder(args.out) as out:
            write_bypass_test(result, out, command=command_line())
    for line in summary_lines(result):
        print(line)
    if args.out is not None:
        print(f"report written to {Path(args.out) / 'README.md'}")
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape test-bypass``."""
    d = DEFAULTS
    p = sub.add_parser("test-bypass",
                       description="For each run set of the stores (or a study's .lineage archives, read only): the "
                                   "bypass detector on its pairs (parent and child of body-editing best-so-far "
                                   "improvements, final bests of different runs), then one verdict: the share of "
                                   "pairs that hold a bypass with its one-sided bound at a joint confidence, the "
                                   "test that some do and the share it could detect, the paired frozen-minus-free "
                                   "effect with its interval, and the first run set against the second (set 2 "
                                   "against set 4). docs/test-bypass.md says how each is computed.")
    p.add_argument("db", nargs="+", metavar="STORE", help="lineage stores or .lineage archives")
    p.add_argument("--run-sets", type=run_sets, metavar="N[,N...]", help="only these run sets (default: every one "
                   "the stores hold)")
    p.add_argument("--improvements", type=count("improvements", 100_000, minimum=0), default=d.improvements,
                   help=f"most body-editing improvements a run set, run by run in turns (default {d.improvements})")
    p.add_argument("--final-pairs", type=count("pairs of final bests", 100_000, minimum=0), default=d.finals,
                   help=f"most pairs of final bests of different runs a run set (default {d.finals})")
    p.add_argument("--budget", type=_budget, metavar="EVALS",
                   help="evaluations a path search, or SET=EVALS,... a run set (default: the budget the power curve "
                   "validated for each run set's body and smoothing, else the one it measured best at; "
                   "docs/bypass.md)")
    p.add_argument("--replicates", type=count("replicates", 1_000),
                   help="path searches a space and pair (default: the power curve's for the search, "
                        + ", ".join(f"{n} {k}" for k, n in VALIDATED_REPLICATES.items()) + ")")
    p.add_argument("--search", choices=("body", "follow", "random"), default=d.search,
                   help=f"the detector's free search (default {d.search}; landscape bypass --help)")
    k, m = SIMULATED_SMOOTHING
    p.add_argument("--starts", type=count("starts", MAX_STARTS), metavar="K",
                   help="search the stores' problem scored over K starts (a smoothed landscape, K times the cost; "
                   f"default {k} for a simulated problem such as the biped, whose single start hides bypasses, 1 "
                   "for any other, the store's own)")
    p.add_argument("--measure-starts", type=count("starts", MAX_STARTS), metavar="K",
                   help=f"profile the paths found on the problem scored over K starts (default {m} for a simulated "
                   "problem, else as searched; searching stays on --starts)")
    p.add_argument("--quantile", type=float, default=d.quantile, help="the profile's low point: 0 its minimum "
                   "(default), or a low quantile below 0.5 for a chaotic fitness")
    p.add_argument("--confidence", type=_share, default=d.confidence,
                   help=f"the joint confidence of the share's bound (default {d.confidence:g})")
    p.add_argument("--alpha", type=_share, default=d.alpha, help=f"level of every test (default {d.alpha:g})")
    p.add_argument("--false-rate", type=_share, default=d.false_rate, help="the false-bypass rate the test that "
                   f"some pairs hold a bypass is against (default {d.false_rate:g}, the validated maximum)")
    p.add_argument("--detection", type=_rate, metavar="RIGHT/TRIED", help="the detection rate to bound the share "
                   "with (default: the power curve's for the body and budget, docs/bypass.md)")
    p.add_argument("--minutes", type=positive_float, help="the time available: as many pairs in each run set as fit "
                   "in it by the plan's timing")
    p.add_argument("--seed", type=seed, default=d.seed, help=f"seed of the first search (default {d.seed})")
    p.add_argument("--out", metavar="DIR", help="write README, pairs.csv, replicates.csv, summary.json and figures")
    p.add_argument("--dry-run", action="store_true", help="print the plan (pairs, budgets, evaluations, time) and stop")
    p.add_argument("--journal", metavar="FILE", help="append each finished pair to FILE (JSON lines, small enough to "
                   "commit), and read the pairs it holds instead of searching them: a test stopped, killed or moved "
                   "to a fresh machine resumes, losing at most the pair in progress, to the same bits")
    add_cache_argument(p)
    add_executor_arguments(p)
    p.set_defaults(func=run)
