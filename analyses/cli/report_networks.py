"""``landscape report-networks``: LONs body free against frozen, and STNs of stored runs, in one report."""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from analyses.cli.args import (
    add_executor_arguments,
    add_physics_arguments,
    biped_of,
    check_cache,
    check_output,
    check_stores,
    command_line,
    int_list,
    non_negative,
    problem_spec,
    progress,
    run_set,
    start_counts,
    synthetic_of,
    where_of,
)
from analyses.cli.bounds import MAX_SEED
from analyses.cli.lon import add_sampling_arguments, identity_settings, sampling_settings
from analyses.cli.problem_spec import problem_of_store
from analyses.cli.settings import add_dry_run, add_setting, print_plan, settings_of
from analyses.output.progress import open_ended
from analyses.output.staging import staged_folder
from analyses.report.networks import NetworkSettings
from landscape.errors import InputError

N = NetworkSettings


def run(args: argparse.Namespace) -> int:
    """Samples every LON, builds the STNs of ``--stores``, then writes the report into ``--out``."""
    check_output(args.out, directory=True)  # before the work's modules load: bad input is refused at once
    check_cache(args.cache)
    from analyses.report.networks import NetworkReportStudy
    from analyses.report.networks_render import write_network_report

    for flag, value, most in (("--runs", args.runs, 10_000), ("--budget", args.budget, 10**8),
                              ("--resamples", args.resamples, 100_000), ("--seed", args.seed, MAX_SEED)):
        if value > most:
            raise InputError(f"{flag} {value:,} is above the {most:,} allowed; pass at most {most:,}")
    lon = sampling_settings(args)
    identities, basin = identity_settings(args)
    settings = settings_of(NetworkSettings, args, lon=lon, identity=identities[0],
                           **({} if basin is None else {"basin": basin}))
    if len(identities) > 1:
        raise InputError("report-networks takes one --identity, rounded or basin (lon gives both side by side)")
    if args.stores:
        check_stores(args.stores)
        from analyses.stn.study import trajectories_of

        trajectories_of(args.stores)  # stores of problems that share no frame: refused before the plan and the sample
    if args.problem is None and args.run_set is None and args.stores:  # the LONs of the stores' own problem
        if args.steps is not None or args.physics:
            raise InputError("the LONs are of --stores' problem, with its physics: drop --steps and --physics, or "
                             "name the problem with --run-set or --problem")
        problems = {json.dumps(problem_of_store(db).describe(), sort_keys=True) for db in args.stores}
        if len(problems) > 1:
            raise InputError("--stores hold runs of different problems: name the LONs' problem with --run-set or "
                             "--problem")
        problem = problem_of_store(args.stores[0])
    else:
        problem = synthetic_of(args) if args.problem is not None else biped_of(args, args.run_set or 2)
    body = None
    if (args.body_store is None) != (args.body is None):
        raise InputError("--body-store DB and --body ID go together: the stored individual whose body is frozen")
    if args.body is not None:
        from analyses.selection import in_run_set
        from evolve.lineage import Lineage

        check_stores([args.body_store])
        with Lineage(args.body_store) as lin:
            own = args.problem is not None or (args.run_set is None and bool(args.stores))
            ind = in_run_set(lin, lin.individual(args.body), None if own else args.run_set or 2)
        if len(ind.genome) != len(problem.layout):
            raise InputError(f"individual {args.body} has {len(ind.genome)} genes; {problem.name} has "
                             f"{len(problem.layout)}: pick a store of the same run set")
        body = (f"id {ind.id}", ind.genome)
    study = NetworkReportStudy(problem, settings, body, tuple(args.stores or ()))
    print_plan(study.plan(where_of(args)))
    if args.dry_run:
        return 0
    with progress(len(study.spaces) * len(settings.starts) * lon.runs * lon.budget, "networks", "eval") as bar:
        report = study.run(where_of(args), cache=args.cache or ":memory:",
                           progress=open_ended(bar, "networks (basin segments on)"))
    with staged_folder(args.out) as out:
        path = write_network_report(report, out, command=command_line())
    print(f"network report written to {Path(args.out) / path.name}")
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape report-networks``."""
    p = sub.add_parser("report-networks",
                       description="LONs sampled on one budget in the full space and with the body frozen (at "
                                   "the midpoints, and at --body's), on each landscape of --starts, with their "
                                   "metrics, bootstrap intervals over runs, differences from the full space and "
                                   "precision sensitivity; STNs of --stores per run set and merged; what it "
                                   "shows about the paper's claim, and the cost.")
    src = p.add_mutually_exclusive_group()
    src.add_argument("--run-set", type=run_set, help="the biped of this run set (default 2)")
    src.add_argument("--problem", type=problem_spec, metavar="SPEC", help="a synthetic problem (bypass), or your "
                     "own (MODULE:FACTORY[:KEY=VALUE,...], or an installed package's NAME)")
    p.add_argument("--out", required=True, metavar="DIR", help="the report's folder")
    p.add_argument("--body-store", metavar="DB", help="the store of --body")
    p.add_argument("--body", type=non_negative, metavar="ID", help="also freeze the body at this individual's")
    p.add_argument("--stores", nargs="*", metavar="DB", help="lineage stores for the STNs")
    add_sampling_arguments(p)
    add_setting(p, "--starts", N, type=start_counts, metavar="K[,K...]",
                help="landscapes: 1 the single start, K > 1 the biped over K starts (default 1)")
    add_setting(p, "--stn-precision", N, type=int, help="decimals of the STN's hypercube (default {default})")
    add_setting(p, "--stn-precisions", N, type=int_list("decimals", 0, "0,1,2"), metavar="P,P,...",
                help="STN sensitivity: hypercubes (default 0,1,2)")
    add_setting(p, "--stn-grids", N, type=int_list("cells", 2, "10,20"), metavar="N,N,...",
                help="STN sensitivity: PCA grids (default 10,20)")
    add_physics_arguments(p)
    add_dry_run(p)
    add_executor_arguments(p)
    p.set_defaults(func=run)
