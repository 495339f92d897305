"""``landscape report-networks``: LONs body free against frozen, and STNs of stored runs, in one report."""

from __future__ import annotations

import argparse
from typing import Any

from analyses.cli.args import (
    add_executor_arguments,
    add_physics_arguments,
    biped_of,
    check_output,
    check_stores,
    command_line,
    int_list,
    non_negative,
    positive,
    problem_spec,
    progress,
    run_set,
    start_counts,
    synthetic_of,
    where_of,
)
from landscape.errors import InputError


def run(args: argparse.Namespace) -> int:
    """Samples every LON, builds the STNs of ``--stores``, and writes the report into ``--out``."""
    from analyses.lon.identity import check_precision
    from analyses.lon.sample import LonSettings
    from analyses.report.networks import NetworkSettings, write_network_report
    from analyses.walks.steps import step_of

    check_output(args.out, directory=True)
    if args.cache is not None:
        check_output(args.cache, directory=False, flag="--cache")
    if args.budget < 2:
        raise InputError(f"--budget {args.budget}: expected at least 2 evaluations a run (a start and a step)")
    for p in (args.precision, args.stn_precision, *(args.precisions or ()), *(args.stn_precisions or ()),
              *(() if args.fitness_precision is None else (args.fitness_precision,))):
        check_precision(p)
    if args.stores:
        check_stores(args.stores)
    problem = synthetic_of(args) if args.problem is not None else biped_of(args, args.run_set or 2)
    body = None
    if (args.body_store is None) != (args.body is None):
        raise InputError("--body-store DB and --body ID go together: the stored individual whose body is frozen")
    if args.body is not None:
        from evolve.lineage import Lineage

        check_stores([args.body_store])
        with Lineage(args.body_store) as lin:
            ind = lin.individual(args.body)
        if len(ind.genome) != len(problem.layout):
            raise InputError(f"individual {args.body} has {len(ind.genome)} genes; {problem.name} has "
                             f"{len(problem.layout)}: pick a store of the same run set")
        body = (f"id {ind.id}", ind.genome)
    workers = args.workers if args.dask_workers is None else args.dask_workers
    settings = NetworkSettings(
        lon=LonSettings(runs=args.runs, budget=args.budget, climb=step_of(args.climb), kick=step_of(args.kick),
                        patience=args.patience, seed=args.seed, batch=args.batch or max(1, workers)),
        precision=args.precision, precisions=args.precisions or (0, 1, 2, 3, 4),
        fitness_precision=args.fitness_precision, resamples=args.resamples, starts=args.starts,
        stn_precision=args.stn_precision, stn_precisions=args.stn_precisions or (0, 1, 2),
        stn_grids=args.stn_grids or (10, 20))
    spaces = 3 if body is not None else 2
    with progress(spaces * len(args.starts) * args.runs * args.budget, "networks", "eval") as bar:
        path = write_network_report(problem, args.out, settings=settings, command=command_line(), body=body,
                                    stores=args.stores or (), where=where_of(args), cache=args.cache or ":memory:",
                                    progress=bar.update)
    print(f"network report written to {path}")
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape report-networks``."""
    p = sub.add_parser("report-networks", help="a network report: LONs body free against frozen, STNs of runs",
                       description="LONs sampled on one budget in the full space and with the body frozen (at "
                                   "the midpoints, and at --body's), on each landscape of --starts, with their "
                                   "metrics, bootstrap intervals over runs, differences from the full space and "
                                   "precision sensitivity; STNs of --stores per run set and merged; what it "
                                   "shows about the paper's claim, and the cost.")
    src = p.add_mutually_exclusive_group()
    src.add_argument("--run-set", type=run_set, help="the biped of this run set (default 2)")
    src.add_argument("--problem", type=problem_spec, metavar="NAME[:ARGS]", help="a registered problem")
    p.add_argument("--out", required=True, metavar="DIR", help="the report's folder")
    p.add_argument("--body-store", metavar="DB", help="the store of --body")
    p.add_argument("--body", type=non_negative, metavar="ID", help="also freeze the body at this individual's")
    p.add_argument("--stores", nargs="*", metavar="DB", help="lineage stores for the STNs")
    p.add_argument("--runs", type=positive, default=10, help="LON runs per space (default 10)")
    p.add_argument("--budget", type=int, default=1000, metavar="EVALS", help="evaluations per run (default 1000)")
    p.add_argument("--climb", default="replace:1", help="the local search's move (default replace:1)")
    p.add_argument("--kick", default="replace:6", help="the perturbation (default replace:6)")
    p.add_argument("--patience", type=positive, default=30, help="failed tries that end a climb (default 30)")
    p.add_argument("--precision", type=int, default=2, help="decimals of node identity (default 2)")
    p.add_argument("--precisions", type=int_list("decimals", 0, "0,1,2,3,4"), metavar="P,P,...",
                   help="the precision sensitivity (default 0,1,2,3,4)")
    p.add_argument("--fitness-precision", type=int, metavar="P", help="round fitness to P decimals")
    p.add_argument("--resamples", type=positive, default=200, help="bootstrap resamples (default 200)")
    p.add_argument("--starts", type=start_counts, default=(1,), metavar="K[,K...]",
                   help="landscapes: 1 the single start, K > 1 the biped over K starts (default 1)")
    p.add_argument("--stn-precision", type=int, default=1, help="decimals of the STN's hypercube (default 1)")
    p.add_argument("--stn-precisions", type=int_list("decimals", 0, "0,1,2"), metavar="P,P,...",
                   help="STN sensitivity: hypercubes (default 0,1,2)")
    p.add_argument("--stn-grids", type=int_list("cells", 2, "10,20"), metavar="N,N,...",
                   help="STN sensitivity: PCA grids (default 10,20)")
    p.add_argument("--seed", type=non_negative, default=0, help="seed of the LON samples (default 0)")
    p.add_argument("--batch", type=positive, help="candidates of a climb evaluated at once (default: the workers)")
    p.add_argument("--cache", metavar="FILE", help="evaluation cache file (a rerun simulates nothing again)")
    add_physics_arguments(p)
    add_executor_arguments(p)
    p.set_defaults(func=run)
