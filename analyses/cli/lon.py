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
from analyses.cli.settings import add_dry_run, default, print_plan, settings_of
from analyses.lon.basin import BasinSettings
from analyses.lon.sampling import LonSampling, SamplingSettings, lon_table, trace_networks
from analyses.output.progress import open_ended
from landscape.errors import InputError

S = SamplingSettings
MOST_RUNS, MOST_BUDGET, MOST_PATIENCE, MOST_RESAMPLES, MOST_BATCH = 10_000, 10_000_000, 1_000_000, 100_000, 10_000
"""The largest values the flags take (a bound, not a default)."""


def _spaces(args: argparse.Namespace) -> dict[str, Any]:
    """The problems to sample (:func:`analyses.lon.sampling.lon_spaces`) of the flags' problem and body."""
    from analyses.lon.sampling import lon_spaces
    from analyses.walks.smoothing import smoothed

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
    given = args.store is not None and args.body is not None
    return lon_spaces(problem, wanted, (lambda: _body(args, problem)) if given else None)


def _body(args: argparse.Namespace, problem: Any) -> tuple[int, Any]:
    """``--body``'s id and genome, read from ``--store``.

    Raises:
        InputError: On a store that cannot be read, or an individual of another layout.
    """
    from evolve.lineage import Lineage

    check_stores([args.store])
    with Lineage(args.store) as lin:
        ind = lin.individual(args.body)
    if len(ind.genome) != len(problem.layout):
        raise InputError(f"individual {args.body} of {args.store} has {len(ind.genome)} genes; "
                         f"{problem.name} has {len(problem.layout)}: pick the store's run set")
    return args.body, ind.genome


def add_sampling_arguments(p: argparse.ArgumentParser) -> None:
    """The flags of a LON sample and its node identity, shared by ``lon`` and ``report-networks``.

    Their defaults are :class:`SamplingSettings`'s fields' (one place).
    """
    def flag(name: str, *, help: str, **kwargs: Any) -> None:
        dest = name.removeprefix("--").replace("-", "_")
        p.add_argument(name, default=default(S, dest), help=help.format(default=default(S, dest)), **kwargs)

    flag("--runs", type=count("runs", MOST_RUNS), help="runs per space (default {default})")
    flag("--budget", type=count("evaluations a run", MOST_BUDGET, minimum=None), metavar="EVALS",
         help="evaluations per run (default {default})")
    flag("--climb", help="the local search's move (default {default})")
    flag("--kick", help="the perturbation: replace:K, gaussian:SIGMA or uniform:SHARE (default {default})")
    flag("--patience", type=count("failed tries", MOST_PATIENCE), help="failed tries that end a climb (default "
         "{default})")
    flag("--precision", type=int, help="decimals of node identity (default {default})")
    p.add_argument("--precisions", type=int_list("decimals", 0, "0,1,2,3,4"), metavar="P,P,...",
                   help="also give the metrics at these precisions (the sensitivity)")
    p.add_argument("--fitness-precision", type=int, metavar="P", help="round fitness to P decimals")
    flag("--identity", type=lambda v: tuple(v.split(",")), metavar="I[,I]",
         help="node identity: rounded (genes rounded at --precision), basin (those joined by barrier-free segments) "
              "or rounded,basin side by side (default rounded)")
    basin = BasinSettings()
    p.add_argument("--basin-tolerance", type=float, metavar="SHARE",
                   help=f"with basin: the barrier allowed, a share of the lower optimum's |fitness| (default "
                        f"{basin.tolerance})")
    p.add_argument("--basin-neighbours", type=positive, metavar="K",
                   help=f"with basin: nearest optima each optimum is tested against (default {basin.neighbours})")
    p.add_argument("--basin-points", type=positive, metavar="N",
                   help=f"with basin: points evaluated inside each segment (default {basin.points})")
    flag("--resamples", type=count("resamples", MOST_RESAMPLES), help="bootstrap resamples of the runs (default "
         "{default})")
    flag("--seed", type=non_negative, help="seed of the sample (default {default})")
    p.add_argument("--batch", type=count("candidates at once", MOST_BATCH),
                   help="candidates of a climb evaluated at once (default: the workers)")
    p.add_argument("--cache", metavar="FILE", help="evaluation cache file (a rerun simulates nothing again)")


def sampling_settings(args: argparse.Namespace) -> Any:
    """The :class:`LonSettings` of the flags (:class:`SamplingSettings` checks the budget and every precision).

    Raises:
        InputError: On a budget under 2 or a precision out of range.
    """
    return settings_of(SamplingSettings, args).lon(args.workers if args.dask_workers is None else args.dask_workers)


def identity_settings(args: argparse.Namespace) -> tuple[tuple[str, ...], Any]:
    """The node identities asked and the basin identity's settings (None without ``basin``).

    Raises:
        InputError: On an unknown identity, a basin flag without the basin identity, or a basin
            setting out of range.
    """
    settings = settings_of(SamplingSettings, args)
    return settings.identity, settings.basin()


def warn(line: str) -> None:
    """A warning, one line on stderr; the command goes on."""
    print(f"landscape lon: warning: {line}", file=sys.stderr)


def _check_trace_flags(args: argparse.Namespace) -> None:
    """A trace is read, not sampled: the flags of a sample are refused with it."""
    if args.problem is not None or args.run_set is not None or args.space or args.store or args.body is not None:
        raise InputError("--trace analyses a trace already sampled: drop --problem, --run-set, --space, --store "
                         "and --body")
    given = [f"--{name.replace('_', '-')}" for name in ("runs", "budget", "climb", "kick", "patience", "seed")
             if getattr(args, name) != default(S, name)]
    given += [flag for flag, value in (("--batch", args.batch), ("--cache", args.cache), ("--starts", args.starts))
              if value is not None]
    if given:
        raise InputError(f"--trace reads a sample already taken; {', '.join(given)} set how to sample: drop "
                         f"{'it' if len(given) == 1 else 'them'}")
    if "basin" in args.identity or any(v is not None for v in (args.basin_tolerance, args.basin_neighbours,
                                                                 args.basin_points)):
        raise InputError("a trace names its nodes but holds no genomes, so it has no basin identity: drop "
                         "--identity basin and the --basin flags (sample instead)")


def _sample(args: argparse.Namespace) -> dict[str, Any] | None:
    """The sample of the flags' spaces: plan (with the pilots), run, written into ``--out``; None for a dry run."""
    from analyses.lon.render import write_lon_report

    if args.minimize:
        raise InputError("--minimize applies to a --trace; the problems here are maximised")
    if args.out is None:
        raise InputError("sampling writes traces, graphs and figures: add --out DIR")
    check_cache(args.cache)  # before the plan's trial evaluations
    sampling = LonSampling(_spaces(args), settings_of(SamplingSettings, args), args.starts,
                           cache=None if args.dry_run else args.cache)  # a dry run writes no cache
    with sampling.opened() as sampling:  # the pilots' evaluations: the sample finds them in its cache
        plan = sampling.plan(where_of(args))
        print_plan(plan)
        if args.dry_run:
            return None
        with progress(len(sampling.spaces) * sampling.settings.runs * sampling.settings.budget, "lon", "eval") as bar:
            study = sampling.run(where_of(args), progress=open_ended(bar, "lon (basin segments)"))
    return write_lon_report(study, args.out, settings=sampling.given, warnings=plan.warnings)


def run(args: argparse.Namespace) -> int:
    """Samples (or reads) the networks and prints their metrics side by side."""
    if args.out is not None:
        check_output(args.out, directory=True)
    if args.trace is not None:
        _check_trace_flags(args)
        summary = trace_networks(args.trace, maximize=not args.minimize, out=args.out)
        for line in summary["warnings"]:
            warn(line)
    else:
        summary = _sample(args)
        if summary is None:  # --dry-run: the plan alone
            return 0
    if args.json:
        print_json(summary)
    else:
        print(lon_table(summary))
        if args.out is not None:
            print(f"written to {args.out}/")
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape lon``."""
    p = sub.add_parser("lon",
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
    add_sampling_arguments(p)
    p.add_argument("--minimize", action="store_true", help="with --trace: lower fitness is better")
    p.add_argument("--starts", type=positive, metavar="K", help="score the biped over K leaned starts (smoothed)")
    p.add_argument("--out", metavar="DIR", help="folder for traces, GraphML, figures and summary.json")
    p.add_argument("--json", action="store_true", help="print JSON")
    add_physics_arguments(p)
    add_dry_run(p)
    add_executor_arguments(p)
    p.set_defaults(func=run)
