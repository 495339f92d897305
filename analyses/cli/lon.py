"""``landscape lon``: sample local optima networks in the full and the control-only space, or read a trace."""

from __future__ import annotations

import argparse
import sys
from typing import Any

from analyses.cli.args import (
    add_executor_arguments,
    add_physics_arguments,
    biped_of,
    check_cache,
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
from analyses.cli.bounds import count
from analyses.cli.problem_spec import HELP as PROBLEM_HELP
from analyses.cli.problem_spec import METAVAR as SPEC
from analyses.cli.problem_spec import problem_of_store
from analyses.cli.settings import add_dry_run
from analyses.output.progress import open_ended
from landscape.errors import InputError

SPACES = ("full", "control", "body")


def _spaces(args: argparse.Namespace) -> dict[str, Any]:
    """The problems to sample: full, control (body at the midpoints), body (frozen at a stored genome's)."""
    from analyses.walks.smoothing import smoothed
    from landscape.subspace import freeze_morphology

    wanted = args.space or ("full", "control")
    if args.body is not None and "body" not in wanted:
        raise InputError("--body applies to --space body (the body frozen at that individual's): add --space body, "
                         "or drop --body")
    if args.store is not None and args.problem is None:  # the store's own problem (of --run-set's runs)
        if args.steps is not None or args.physics:
            raise InputError("with --store the problem and its physics are the store's: drop --steps and --physics")
        check_stores([args.store], run_set=args.run_set)
        problem = problem_of_store(args.store, args.run_set)
    else:
        problem = synthetic_of(args) if args.problem is not None else biped_of(args, args.run_set or 2)
    problem = smoothed(problem, args.starts)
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
    from analyses.lon.metrics import edge_kinds, lon_metrics, networks
    from analyses.lon.render import write_networks
    from analyses.lon.trace import read_trace
    from analyses.output.report_folder import ReportFolder

    trace = read_trace(args.trace)
    maximize = not args.minimize
    try:
        nets = networks(trace, maximize=maximize)
    except ValueError as e:
        raise InputError(f"{args.trace}: {e}") from None
    metrics = lon_metrics(trace, maximize=maximize)
    kinds = edge_kinds(nets.lon, maximize=maximize)
    summary = {"trace": args.trace, "maximize": maximize, "transitions": len(trace), "edges": kinds,
               "metrics": metrics.to_dict(), "warnings": []}
    if kinds["worsening"] and not kinds["improving"]:
        flag = "pass --minimize" if maximize else "drop --minimize"
        summary["warnings"].append(f"every one of the trace's {kinds['worsening']} non-neutral edges worsens fitness "
                                   f"when {'maximising' if maximize else 'minimising'}: is lower fitness better? "
                                   f"{flag}")
    if args.out is not None:
        folder = ReportFolder(args.out)
        write_networks(nets, folder, "", maximize=maximize,
                       title=f"{args.trace}: CMLON of {metrics.optima} optima, {metrics.funnels} funnels")
        folder.write_json("summary.json", summary)
    return summary


def add_sampling_arguments(p: argparse.ArgumentParser, *, precision: int) -> None:
    """The flags of a LON sample and its node identity, shared by ``lon`` and ``report-networks``."""
    p.add_argument("--runs", type=count("runs", 10_000), default=10, help="runs per space (default 10)")
    p.add_argument("--budget", type=count("evaluations a run", 10_000_000, minimum=None), default=1000,
                   metavar="EVALS", help="evaluations per run (default 1000)")
    p.add_argument("--climb", default="replace:1", help="the local search's move (default replace:1)")
    p.add_argument("--kick", default="replace:6",
                   help="the perturbation: replace:K, gaussian:SIGMA or uniform:SHARE (default replace:6)")
    p.add_argument("--patience", type=count("failed tries", 1_000_000), default=30,
                   help="failed tries that end a climb (default 30)")
    p.add_argument("--precision", type=int, default=precision, help=f"decimals of node identity (default {precision})")
    p.add_argument("--precisions", type=int_list("decimals", 0, "0,1,2,3,4"), metavar="P,P,...",
                   help="also give the metrics at these precisions (the sensitivity)")
    p.add_argument("--fitness-precision", type=int, metavar="P", help="round fitness to P decimals")
    p.add_argument("--identity", type=lambda v: tuple(v.split(",")), default=("rounded",), metavar="I[,I]",
                   help="node identity: rounded (genes rounded at --precision), basin (those joined by "
                        "barrier-free segments) or rounded,basin side by side (default rounded)")
    p.add_argument("--basin-tolerance", type=float, metavar="SHARE",
                   help="with basin: the barrier allowed, a share of the lower optimum's |fitness| (default 0.05)")
    p.add_argument("--basin-neighbours", type=positive, metavar="K",
                   help="with basin: nearest optima each optimum is tested against (default 5)")
    p.add_argument("--basin-points", type=positive, metavar="N",
                   help="with basin: points evaluated inside each segment (default 9)")
    p.add_argument("--resamples", type=count("resamples", 100_000), default=200,
                   help="bootstrap resamples of the runs (default 200)")
    p.add_argument("--seed", type=non_negative, default=0, help="seed of the sample (default 0)")
    p.add_argument("--batch", type=count("candidates at once", 10_000),
                   help="candidates of a climb evaluated at once (default: the workers)")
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


def identity_settings(args: argparse.Namespace) -> tuple[tuple[str, ...], Any]:
    """The node identities asked and the basin identity's settings (None without ``basin``).

    Raises:
        InputError: On an unknown identity, a basin flag without the basin identity, or a basin
            setting out of range.
    """
    from analyses.lon.basin import BasinSettings
    from analyses.lon.study import check_identities

    identities = check_identities(args.identity)
    given = {f"--basin-{k}": v for k, v in (("tolerance", args.basin_tolerance), ("neighbours", args.basin_neighbours),
                                             ("points", args.basin_points)) if v is not None}
    if "basin" not in identities:
        if given:
            raise InputError(f"{next(iter(given))} applies to the basin identity: add --identity basin "
                             "(or rounded,basin)")
        return identities, None
    defaults = BasinSettings()
    return identities, BasinSettings(
        tolerance=defaults.tolerance if args.basin_tolerance is None else args.basin_tolerance,
        neighbours=defaults.neighbours if args.basin_neighbours is None else args.basin_neighbours,
        points=defaults.points if args.basin_points is None else args.basin_points)


def warn(line: str) -> None:
    """A warning, one line on stderr; the command goes on."""
    print(f"landscape lon: warning: {line}", file=sys.stderr)


def _sample(args: argparse.Namespace) -> dict[str, Any] | None:
    from analyses.lon.pilot import pilot_climb
    from analyses.lon.render import write_lon_report
    from analyses.lon.study import lon_study
    from evolve.cache import EvaluationCache

    if args.out is None:
        raise InputError("sampling writes traces, graphs and figures: add --out DIR")
    check_cache(args.cache)  # before the plan's trial evaluations
    settings = sampling_settings(args)
    identities, basin = identity_settings(args)
    spaces = _spaces(args)
    from analyses.budget import advise_lon

    advise_lon(spaces, settings, basin, where_of(args))
    if args.dry_run:
        return None
    cache = EvaluationCache(args.cache or ":memory:")
    warnings = []
    try:
        for name, problem in spaces.items():  # a pilot climb, whose evaluations the sample finds cached
            line = pilot_climb(problem, settings, where=where_of(args), cache=cache).warning()
            if line is not None:
                warnings.append(f"{name}: {line}")
                warn(warnings[-1])
        with progress(len(spaces) * args.runs * args.budget, "lon", "eval") as bar:  # a refusal: no folder yet
            study = lon_study(spaces, settings, precision=args.precision, precisions=args.precisions or (),
                              fitness_precision=args.fitness_precision, resamples=args.resamples,
                              identities=identities, basin=basin, where=where_of(args), cache=cache,
                              progress=open_ended(bar, "lon (basin segments)"))
    finally:
        cache.close()
    given = {"runs": args.runs, "budget": args.budget, "climb": args.climb, "kick": args.kick,
             "patience": args.patience, "seed": args.seed, "precision": args.precision,
             "fitness_precision": args.fitness_precision, "starts": args.starts, "identities": list(identities),
             "basin": None if basin is None else {"tolerance": basin.tolerance, "neighbours": basin.neighbours,
                                                  "points": basin.points}}
    return write_lon_report(study, args.out, settings=given, warnings=warnings)


SHOWN = ["optima", "edges", "funnels", "global_sinks", "local_funnels", "global_funnel_proportion",
         "sink_strength", "global_strength", "neutral_share", "lon_funnels", "lon_global_sinks", "lon_neutral",
         "lon_global_strength", "lon_sink_strength", "success", "final_success", "deviation", "sink_fitness", "best"]


def _format(summary: dict[str, Any]) -> str:
    if "trace" in summary:
        m = summary["metrics"]
        return f"{summary['trace']}: " + ", ".join(f"{k} {v:.4g}" if isinstance(v, float) else f"{k} {v}"
                                                 for k, v in m.items())
    columns = [(r, identity) for r in summary["spaces"] for identity in r["identities"]]
    several = len(summary["settings"]["identities"]) > 1
    heads = [f"{r['space']} ({identity})" if several else r["space"] for r, identity in columns]
    lines = [f"{'metric':26s}" + "".join(f"{h[:28]:>30s}" for h in heads)]
    for n in SHOWN:
        cells = []
        for r, identity in columns:
            m = r["identities"][identity][n]
            ci = "" if m["low"] is None else f" [{m['low']:.3g}, {m['high']:.3g}]"
            cells.append(f"{m['value']:.3g}{ci}" if isinstance(m["value"], float) else f"{m['value']}{ci}")
        lines.append(f"{n:26s}" + "".join(f"{c:>30s}" for c in cells))
    lines.append(f"{'evaluations':26s}" + "".join(
        f"{r['evaluations'] + (r['basins']['evaluations'] if identity == 'basin' else 0):>30d}"
        for r, identity in columns))
    for r in summary["spaces"]:
        b = r["basins"]
        if b is not None:
            lines.append(f"{r['space']}: {b['nodes']} rounded nodes in {b['basins']} basins; {b['pairs']} segments "
                         f"tested, {b['joined']} joined; {b['evaluations']} segment points ({b['simulated']} "
                         f"simulated), {b['minutes']:.1f} min")
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    """Samples (or reads) the networks and prints their metrics side by side."""
    if args.out is not None:
        check_output(args.out, directory=True)
    if args.trace is not None:
        if args.problem is not None or args.run_set is not None or args.space or args.store or args.body is not None:
            raise InputError("--trace analyses a trace already sampled: drop --problem, --run-set, --space, --store "
                             "and --body")
        given = [flag for flag, value, default in (
            ("--runs", args.runs, 10), ("--budget", args.budget, 1000), ("--climb", args.climb, "replace:1"),
            ("--kick", args.kick, "replace:6"), ("--patience", args.patience, 30), ("--seed", args.seed, 0),
            ("--batch", args.batch, None), ("--cache", args.cache, None), ("--starts", args.starts, None))
            if value != default]
        if given:
            raise InputError(f"--trace reads a sample already taken; {', '.join(given)} set how to sample: drop "
                             f"{'it' if len(given) == 1 else 'them'}")
        if "basin" in args.identity or any(v is not None for v in (args.basin_tolerance, args.basin_neighbours,
                                                                     args.basin_points)):
            raise InputError("a trace names its nodes but holds no genomes, so it has no basin identity: drop "
                             "--identity basin and the --basin flags (sample instead)")
        summary = _from_trace(args)
        for line in summary["warnings"]:
            warn(line)
    else:
        if args.minimize:
            raise InputError("--minimize applies to a --trace; the problems here are maximised")
        summary = _sample(args)
        if summary is None:  # --dry-run: the plan alone
            return 0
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
                                   "bootstrap over runs and their sensitivity to the node precision, with nodes "
                                   "by rounded genes or by basin (optima joined when the segment between them "
                                   "has no barrier beyond a tolerance; --identity rounded,basin gives both). A "
                                   "pilot climb warns first when the budget is too small to reach an optimum. Or "
                                   "read a trace from any tool (--trace) and give its networks and metrics.")
    src = p.add_mutually_exclusive_group()
    src.add_argument("--run-set", type=run_set, help="the biped of this run set (default 2); with --store, its runs'")
    src.add_argument("--problem", type=problem_spec, metavar=SPEC, help=PROBLEM_HELP)
    src.add_argument("--trace", metavar="FILE", help="read this trace instead of sampling")
    p.add_argument("--space", type=lambda v: tuple(v.split(",")), metavar="S,S",
                   help="spaces: full, control (body at the midpoints), body (at --body's); default full,control")
    p.add_argument("--store", metavar="DB", help="the problem of this store's runs (and with --space body, the store "
                   "of --body)")
    p.add_argument("--body", type=non_negative, metavar="ID", help="with --space body: the individual whose body")
    add_sampling_arguments(p, precision=2)  # one default for a flag two commands share (report-networks: 2)
    p.add_argument("--minimize", action="store_true", help="with --trace: lower fitness is better")
    p.add_argument("--starts", type=positive, metavar="K", help="score the biped over K leaned starts (smoothed)")
    p.add_argument("--out", metavar="DIR", help="folder for traces, GraphML, figures and summary.json")
    p.add_argument("--json", action="store_true", help="print JSON")
    add_physics_arguments(p)
    add_dry_run(p)
    add_executor_arguments(p)
    p.set_defaults(func=run)
