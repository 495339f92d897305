"""``landscape lon``: sample local optima networks in the full and the control-only space, or read a trace."""

from __future__ import annotations

import argparse
from typing import Any

from analyses.cli.args import (
    add_executor_arguments,
    add_physics_arguments,
    biped_of,
    check_output,
    check_stores,
    int_list,
    non_negative,
    positive,
    print_json,
    problem_spec,
    progress,
    run_set,
    synthetic_of,
    where_of,
)
from landscape.errors import InputError

SPACES = ("full", "control", "body")


def _spaces(args: argparse.Namespace) -> dict[str, Any]:
    """The problems to sample: full, control (body at the midpoints), body (frozen at a stored genome's)."""
    from analyses.walks.smoothing import smoothed
    from landscape.subspace import freeze_morphology

    problem = synthetic_of(args) if args.problem is not None else biped_of(args, args.run_set or 2)
    problem = smoothed(problem, args.starts)
    wanted = args.space or ("full", "control")
    unknown = [s for s in wanted if s not in SPACES]
    if unknown:
        raise InputError(f"--space {unknown[0]!r}: expected full, control or body")
    if problem.layout.morphology_loci.size == 0 and set(wanted) - {"full"}:
        raise InputError(f"{problem.name} has no morphological locus, so no control-only space; use --space full")
    out: dict[str, Any] = {}
    for space in wanted:
        if space == "full":
            out["full"] = problem
        elif space == "control":
            out["control"] = freeze_morphology(problem)
        else:
            if args.store is None or args.body is None:
                raise InputError("--space body freezes the body at a stored individual's: add --store DB --body ID")
            from evolve.lineage import Lineage

            check_stores([args.store])
            with Lineage(args.store) as lin:
                ind = lin.individual(args.body)
                if len(ind.genome) != len(problem.layout):
                    raise InputError(f"individual {args.body} of {args.store} has {len(ind.genome)} genes; "
                                     f"{problem.name} has {len(problem.layout)}: pick the store's run set")
            out[f"body-{args.body}"] = freeze_morphology(problem, ind.genome)
    return out


def _from_trace(args: argparse.Namespace) -> dict[str, Any]:
    from analyses.lon.figure import plot_network, write_graphml
    from analyses.lon.metrics import lon_metrics, networks
    from analyses.lon.trace import read_trace
    from analyses.output.report_folder import ReportFolder

    trace = read_trace(args.trace)
    maximize = not args.minimize
    try:
        nets = networks(trace, maximize=maximize)
    except ValueError as e:
        raise InputError(f"{args.trace}: {e}") from None
    metrics = lon_metrics(trace, maximize=maximize)
    summary = {"trace": args.trace, "maximize": maximize, "transitions": len(trace), "metrics": metrics.to_dict()}
    if args.out is not None:
        folder = ReportFolder(args.out)
        write_graphml(nets.lon, folder.file("lon.graphml"))
        write_graphml(nets.mlon, folder.file("mlon.graphml"))
        write_graphml(nets.cmlon, folder.file("cmlon.graphml"))
        plot_network(nets.cmlon, folder.file("cmlon.png"), maximize=maximize,
                     title=f"{args.trace}: CMLON of {metrics.optima} optima, {metrics.funnels} funnels")
        folder.write_json("summary.json", summary)
    return summary


def add_sampling_arguments(p: argparse.ArgumentParser, *, precision: int) -> None:
    """The flags of a LON sample and its node identity, shared by ``lon`` and ``report-networks``."""
    p.add_argument("--runs", type=positive, default=10, help="runs per space (default 10)")
    p.add_argument("--budget", type=int, default=1000, metavar="EVALS", help="evaluations per run (default 1000)")
    p.add_argument("--climb", default="replace:1", help="the local search's move (default replace:1)")
    p.add_argument("--kick", default="replace:6",
                   help="the perturbation: replace:K, gaussian:SIGMA or uniform:SHARE (default replace:6)")
    p.add_argument("--patience", type=positive, default=30, help="failed tries that end a climb (default 30)")
    p.add_argument("--precision", type=int, default=precision, help=f"decimals of node identity (default {precision})")
    p.add_argument("--precisions", type=int_list("decimals", 0, "0,1,2,3,4"), metavar="P,P,...",
                   help="also give the metrics at these precisions (the sensitivity)")
    p.add_argument("--fitness-precision", type=int, metavar="P", help="round fitness to P decimals")
    p.add_argument("--resamples", type=positive, default=200, help="bootstrap resamples of the runs (default 200)")
    p.add_argument("--seed", type=non_negative, default=0, help="seed of the sample (default 0)")
    p.add_argument("--batch", type=positive, help="candidates of a climb evaluated at once (default: the workers)")
    p.add_argument("--cache", metavar="FILE", help="evaluation cache file (a rerun simulates nothing again)")


def sampling_settings(args: argparse.Namespace, *more_precisions: int) -> Any:
    """The :class:`LonSettings` of the flags, after checking the budget and every precision.

    Raises:
        InputError: On a budget under 2 or a precision out of range.
    """
    from analyses.lon.identity import check_precision
    from analyses.lon.sample import LonSettings
    from analyses.walks.steps import step_of

    if args.budget < 2:
        raise InputError(f"--budget {args.budget}: expected at least 2 evaluations a run (a start and a step)")
    for p in (args.precision, *more_precisions, *(args.precisions or ()),
              *(() if args.fitness_precision is None else (args.fitness_precision,))):
        check_precision(p)
    workers = args.workers if args.dask_workers is None else args.dask_workers
    return LonSettings(runs=args.runs, budget=args.budget, climb=step_of(args.climb), kick=step_of(args.kick),
                       patience=args.patience, seed=args.seed, batch=args.batch or max(1, workers))


def _sample(args: argparse.Namespace) -> dict[str, Any]:
    from analyses.lon.study import lon_study
    from analyses.output.report_folder import ReportFolder

    if args.out is None:
        raise InputError("sampling writes traces, graphs and figures: add --out DIR")
    settings = sampling_settings(args)
    spaces = _spaces(args)
    folder = ReportFolder(args.out)
    with progress(len(spaces) * args.runs * args.budget, "lon", "eval") as bar:
        results = lon_study(spaces, settings, folder, precision=args.precision, precisions=args.precisions or (),
                            fitness_precision=args.fitness_precision, resamples=args.resamples, where=where_of(args),
                            cache=args.cache or ":memory:", progress=bar.update)
    summary = {"settings": {"runs": args.runs, "budget": args.budget, "climb": args.climb, "kick": args.kick,
                            "patience": args.patience, "seed": args.seed, "precision": args.precision,
                            "fitness_precision": args.fitness_precision, "starts": args.starts},
               "spaces": [r.to_dict() for r in results]}
    folder.write_json("summary.json", summary)
    return summary


def _format(summary: dict[str, Any]) -> str:
    if "trace" in summary:
        m = summary["metrics"]
        return f"{summary['trace']}: " + ", ".join(f"{k} {v:.4g}" if isinstance(v, float) else f"{k} {v}"
                                                 for k, v in m.items())
    names = ["optima", "edges", "funnels", "global_sinks", "local_funnels", "global_funnel_proportion",
             "sink_strength", "neutral_share", "success", "sink_fitness", "best"]
    lines = [f"{'metric':26s}" + "".join(f"{r['space'][:28]:>30s}" for r in summary["spaces"])]
    for n in names:
        cells = []
        for r in summary["spaces"]:
            m = r["metrics"][n]
            ci = "" if m["low"] is None else f" [{m['low']:.3g}, {m['high']:.3g}]"
            cell = f"{m['value']:.3g}{ci}"
            cells.append(f"{cell:>30s}")
        lines.append(f"{n:26s}" + "".join(cells))
    lines.append(f"{'evaluations':26s}" + "".join(f"{r['evaluations']:>30d}" for r in summary["spaces"]))
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    """Samples (or reads) the networks and prints their metrics side by side."""
    if args.out is not None:
        check_output(args.out, directory=True)
    if args.trace is not None:
        if args.problem is not None or args.run_set is not None or args.space:
            raise InputError("--trace analyses a trace already sampled: drop --problem, --run-set and --space")
        summary = _from_trace(args)
    else:
        if args.minimize:
            raise InputError("--minimize applies to a --trace; the problems here are maximised")
        summary = _sample(args)
    if args.json:
        print_json(summary)
    else:
        print(_format(summary))
        if args.out is not None:
            print(f"written to {args.out}/")
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape lon``."""
    p = sub.add_parser("lon", help="local optima networks, full space against morphology frozen, or of a trace",
                       description="Sample local optima networks by iterated local search (climbs by the GA's "
                                   "move, kicks, accept equal or better) in the full space and with the body "
                                   "frozen, on the same budget; write each space's trace (run, fitness1, node1, "
                                   "fitness2, node2), LON and CMLON as GraphML, a figure, and the metrics with a "
                                   "bootstrap over runs and their sensitivity to the node precision. Or read a "
                                   "trace from any tool (--trace) and give its networks and metrics.")
    src = p.add_mutually_exclusive_group()
    src.add_argument("--run-set", type=run_set, help="the biped of this run set (default 2)")
    src.add_argument("--problem", type=problem_spec, metavar="NAME[:ARGS]", help="a registered problem, e.g. bypass")
    src.add_argument("--trace", metavar="FILE", help="read this trace instead of sampling")
    p.add_argument("--space", type=lambda v: tuple(v.split(",")), metavar="S,S",
                   help="spaces: full, control (body at the midpoints), body (at --body's); default full,control")
    p.add_argument("--store", metavar="DB", help="with --space body: the store of --body")
    p.add_argument("--body", type=non_negative, metavar="ID", help="with --space body: the individual whose body")
    add_sampling_arguments(p, precision=3)
    p.add_argument("--minimize", action="store_true", help="with --trace: lower fitness is better")
    p.add_argument("--starts", type=positive, metavar="K", help="score the biped over K leaned starts (smoothed)")
    p.add_argument("--out", metavar="DIR", help="folder for traces, GraphML, figures and summary.json")
    p.add_argument("--json", action="store_true", help="print JSON")
    add_physics_arguments(p)
    add_executor_arguments(p)
    p.set_defaults(func=run)
