"""``landscape report-landscape``: walks, a Fig. 6 plane and bypass verdicts of stored runs, in one report."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from analyses.cli.args import (
    add_executor_arguments,
    check_cache,
    check_output,
    check_stores,
    command_line,
    positive_float,
    progress,
    run_set,
    start_counts,
    where_of,
)
from analyses.cli.bounds import count, seed
from analyses.cli.settings import add_dry_run, add_setting, print_plan, settings_of
from analyses.output.staging import staged_folder
from analyses.report.landscape_study import LandscapeSettings

S = LandscapeSettings


def run(args: argparse.Namespace) -> int:
    """Writes the landscape report of the stores into ``--out``."""
    check_stores(args.db, run_set=args.run_set)  # before the work's modules load: bad input is refused at once
    check_output(args.out, directory=True)
    check_cache(args.cache)
    from analyses.report.landscape import write_landscape_report
    from analyses.report.landscape_study import LandscapeReportStudy

    study = LandscapeReportStudy(tuple(args.db), settings_of(S, args, batch=max(1, args.workers if args.dask_workers
                                                                               is None else args.dask_workers)),
                                 args.run_set)
    plan = study.plan(where_of(args))
    print_plan(plan)
    if args.dry_run:
        return 0
    # in the plan's evaluations: an analysis counts its planned ones once done, so the rate and ETA weigh a
    # bypass pair (minutes on the biped) above a walk set; "about", as the plan is (the cache answers some)
    with progress(plan.evaluations, "report-landscape", "planned evaluation") as bar:
        running = [0]  # the planned evaluations of the analysis in progress

        def step(name: str, planned: int) -> None:
            bar.update(running[0])
            running[0] = planned
            bar.set_description(name[:100])

        result = study.run(where_of(args), cache=args.cache or ":memory:", progress=step)
        bar.update(running[0])
    with staged_folder(args.out) as out:
        path = write_landscape_report(result, out, command=command_line())
    print(f"landscape report written to {Path(args.out) / path.name}")
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape report-landscape``."""
    p = sub.add_parser("report-landscape",
                       description="For each run set (or problem) of the stores: random walks from random genomes "
                                   "and from the final bests, and ridge walks from the final bests, in the full "
                                   "space and with the body frozen; a Fig. 6 plane through the two fittest final "
                                   "bests and a body axis; bypass verdicts over pairs taken within runs, one an "
                                   "event (the parent and child of each best-so-far improvement that edits the "
                                   "body), with a one-sided Wilcoxon test, its effect and what it could detect; the "
                                   "cost of "
                                   "each, in evaluations and minutes.")
    p.add_argument("db", nargs="+", metavar="DB", help="lineage stores")
    p.add_argument("--out", required=True, metavar="DIR", help="the report's folder")
    p.add_argument("--run-set", type=run_set, help="only the stores' runs of this run set")
    add_setting(p, "--walks", S, type=count("walks", 10_000), help="random starts per group (default {default})")
    add_setting(p, "--length", S, type=count("steps a walk", 100_000), help="steps of each walk (default {default})")
    add_setting(p, "--ridge-sigma", S, type=positive_float, help="ridge walks' Gaussian step (default {default})")
    add_setting(p, "--grid", S, type=count("grid points a side", 1000, minimum=2),
                help="plane grid points from A's side to B's (default {default})")
    add_setting(p, "--budget", S, type=count("evaluations a path", 10**7, minimum=None), metavar="EVALS",
                help="evaluations per path search (default {default})")
    add_setting(p, "--replicates", S, type=count("path searches", 1000),
                help="path searches per space and pair (default {default})")
    add_setting(p, "--improvements", S, type=count("improvements", 1000, minimum=0),
                help="bypass pairs per group: the parent and child of up to this many best-so-far improvements "
                "that edit the body, largest gains first, one pair an event (default {default}; a one-sided "
                "signed-rank test needs 5 nonzero pairs to reach p < 0.05)")
    add_setting(p, "--starts", S, type=start_counts, metavar="K[,K...]", help="the landscapes: 1 is the "
                "single start the GA climbs, K > 1 the biped scored over K leaned starts (K times the cost); "
                "with two or more, the report says which conclusions hold on all (default 1)")
    add_setting(p, "--choose", S, type=start_counts, metavar="K,K,...", help="first measure how the spread of fitness "
                   "under tiny steps around the final bests shrinks over these start counts (how K is chosen)")
    p.add_argument("--cache", metavar="FILE", help="evaluation cache file: run the same report again after a kill "
                   "and nothing already simulated is simulated again (default: in memory)")
    add_setting(p, "--seed", S, type=seed, help="seed of starts, walks and searches (default {default})")
    add_dry_run(p)
    add_executor_arguments(p)
    p.set_defaults(func=run)
