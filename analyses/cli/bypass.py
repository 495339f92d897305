"""``landscape bypass``: the bypass detector on pairs of stored genomes, one verdict each, and a paired test."""

from __future__ import annotations

import argparse
import itertools
import json
import math
from collections.abc import Callable
from typing import Any

from analyses.bypass.bypass_study import BypassSettings
from analyses.bypass.detector import SEARCHES
from analyses.bypass.path import PathSettings
from analyses.bypass.validated import SIMULATED_SMOOTHING, VALIDATED_REPLICATES
from analyses.bypass.verdict import RULES
from analyses.cli.args import (
    add_cache_argument,
    add_executor_arguments,
    check_cache,
    check_output,
    check_stores,
    non_negative,
    positive,
    progress,
    run_set,
    where_of,
)
from analyses.cli.bounds import count
from analyses.cli.settings import add_dry_run, add_setting, print_plan, settings_of
from analyses.output.staging import staged_folder
from analyses.selection import WITHIN_RUNS, choose
from landscape.errors import InputError

S = BypassSettings
MOST_BUDGET, MOST_REPLICATES = 10_000_000, 1_000
"""The largest values the flags take (a bound, not a default)."""


def _pair(value: str) -> tuple[int, int]:
    try:
        a, b = (int(v) for v in value.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{value!r}: expected A,B (two individual ids)") from None
    if min(a, b) < 0:
        raise argparse.ArgumentTypeError(f"{value!r}: ids are 0 or more")
    if a == b:
        raise argparse.ArgumentTypeError(f"{value!r}: a pair of one individual has no path between")
    return a, b


def _number(accept: Callable[[float], bool], expected: str) -> Callable[[str], float]:
    """An argument type for a number that ``accept`` takes (NaN never passes), with one line otherwise."""
    def parse(value: str) -> float:
        try:
            x = float(value)
        except ValueError:
            x = float("nan")
        if not (math.isfinite(x) and accept(x)):
            raise argparse.ArgumentTypeError(f"{value!r}: expected {expected}")
        return x

    return parse


_quantile = _number(lambda q: 0 <= q < 0.5, "0 (the profile's minimum) up to below 0.5")
_alpha = _number(lambda a: 0 < a < 1, "a number strictly between 0 and 1, e.g. 0.05")
_tolerance = _number(lambda t: t >= 0, "a finite barrier of 0 or more, in fitness units")


def _individuals(args: argparse.Namespace) -> tuple[Any, tuple[tuple[Any, Any], ...]]:
    """The problem and the pairs of individuals to test (chosen as every command chooses, :mod:`analyses.selection`)."""
    if args.pair and len(args.db) != 1:
        raise InputError("--pair names individuals of one store: give exactly one DB")
    if not args.pair and not args.final_bests and not args.improvements and not args.within_runs:
        raise InputError("give --pair A,B (repeatable), --within-runs body|consecutive (pairs within runs, one per "
                         "best-so-far improvement), --final-bests (every pair of the runs' final bests) or "
                         "--improvements N (the N largest morphological improvements, parent and child)")
    ids = [i for p in args.pair for i in p]
    chosen = choose(args.db, ids=ids, final=args.final_bests, improvements=args.improvements or 0,
                    run_set=args.run_set, within=args.within_runs)
    picked = [ind for _, ind in chosen.individuals]
    pairs = [(picked[2 * k], picked[2 * k + 1]) for k in range(len(args.pair))]
    pairs += [(a, b) for _, a, b in chosen.pairs]
    pairs += list(itertools.combinations(picked[len(ids):], 2))
    if not pairs:
        raise InputError("no pair to test: the stores need at least two runs with an evaluated generation")
    return chosen.problem, tuple(pairs)


def run(args: argparse.Namespace) -> int:
    """Settings, the study's plan, one detection a pair and the paired test, the figures, the table."""
    from analyses.bypass.bypass_study import BypassStudy, bypass_summary, write_bypass

    check_stores(args.db)
    if args.out is not None:
        check_output(args.out, directory=True)
    check_cache(args.cache)
    settings = settings_of(BypassSettings, args)
    problem, pairs = _individuals(args)
    study = BypassStudy(problem, pairs, settings)
    print_plan(study.plan(where_of(args)))
    if args.dry_run:
        return 0
    with progress(len(pairs), "bypass", "pair") as bar:
        result = study.run(where_of(args), cache=args.cache, progress=bar.update)
    if args.out is not None:
        with staged_folder(args.out) as out:
            write_bypass(result, out)
    if args.json:
        print(json.dumps(result.to_dict(), indent=2, allow_nan=False, default=float))
        return 0
    print(bypass_summary(result))
    if args.final_bests and len(pairs) > 1:
        print("note: pairs among final bests share genomes, so they are not independent; --within-runs gives one "
              "pair per event")
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape bypass``."""
    p = sub.add_parser("bypass",
                       description="For each pair of stored genomes: the fitness profile of the straight segment, "
                                   "then the best path found with the body frozen and with it free (the body's "
                                   "curve along each frozen path; same budget, --replicates searches each), the "
                                   "barriers, a verdict and the difference frozen minus free relative to the lower "
                                   "genome's fitness with its interval over replicates; over all pairs, the share "
                                   "of bypass verdicts and a one-sided Wilcoxon test of frozen minus free barriers. "
                                   "B's hidden neurons are first relabelled to A's (biped only). A budget below the "
                                   "one the power curve validated (docs/bypass.md) is warned of, and still run.")
    p.add_argument("db", nargs="+", metavar="DB", help="lineage stores (of one problem)")
    p.add_argument("--pair", type=_pair, action="append", default=[], metavar="A,B",
                   help="two individual ids of the (one) store (repeatable)")
    p.add_argument("--within-runs", choices=WITHIN_RUNS, help="pairs within runs, one per best-so-far improvement: "
                   "body, the parent and child of each that edits the body; consecutive, each with the best it "
                   "replaced")
    p.add_argument("--final-bests", action="store_true", help="every pair of the runs' final bests (they share "
                   "genomes: not independent pairs)")
    p.add_argument("--run-set", type=run_set, help="only the runs of this run set (a store of several, as the main "
                   "job's compare.db)")
    p.add_argument("--improvements", type=positive, metavar="N", help="the N largest morphological improvements of "
                   "the stores' lineages: a mutant fitter than its parent, with a body mutation (parent, child)")
    add_setting(p, "--starts", S, type=positive, metavar="K", help="search on the problem scored over K starts (a "
                f"smoothed landscape, K times the cost; default {SIMULATED_SMOOTHING[0]} for a simulated problem such "
                "as the biped, whose single start hides bypasses, else the store's own)")
    add_setting(p, "--budget", S, type=count("evaluations a path", MOST_BUDGET, minimum=None), metavar="EVALS",
                help="evaluations per path search, the same in both spaces (default: the search's advised budget for "
                "the problem, its body and its smoothing, docs/bypass.md: the one its power curve validated, on "
                "the chaotic twin where the biped lives for a simulation, on the smooth family for any other; "
                f"{PathSettings.budget:,} where there is none; short of a validated budget a warning is printed)")
    add_setting(p, "--replicates", S, type=count("replicates", MOST_REPLICATES),
                help="path searches per space (default by search: "
                + ", ".join(f"{n} {k}" for k, n in VALIDATED_REPLICATES.items()) + ")")
    add_setting(p, "--search", S, choices=tuple(sorted(SEARCHES)), help="body: the body's curve "
                "along each frozen path, by CMA-ES (default {default}); follow: the same march with the controller "
                "corrected where the ridge bends away from it, the free path's controller profiled again with the "
                "body frozen (a frozen path), and a noise margin from tiny steps (issue 29, docs/bypass.md); random: "
                "issue 13's random steps in both spaces")
    add_setting(p, "--rule", S, choices=RULES, help="the verdict from the best re-measured replicate of "
                "each space (default for the body search) or from medians and their spread (default for random)")
    add_setting(p, "--tolerance", S, type=_tolerance, help="the barrier that counts as none, fitness units (default "
                "5 %% of the straight segment's fitness range)")
    add_setting(p, "--alpha", S, type=_alpha, help="one minus the confidence of the difference's "
                "bootstrap interval over replicates (default {default})")
    add_setting(p, "--measure-starts", S, type=positive, metavar="K", help="search on --starts but profile the "
                "straight segment and the paths found on the problem smoothed over K starts, for a chaotic fitness "
                f"(default {SIMULATED_SMOOTHING[1]} for a simulated problem, else as searched)")
    add_setting(p, "--quantile", S, type=_quantile, help="the profile's low point: 0 its minimum (default "
                "{default}), or a low quantile for a chaotic fitness, e.g. 0.05")
    add_setting(p, "--no-align", S, name="align", action="store_false", help="do not relabel B's hidden neurons")
    add_setting(p, "--seed", S, type=non_negative, help="seed of the first search (default {default})")
    p.add_argument("--out", metavar="DIR", help="write a figure per pair and summary.json into DIR")
    p.add_argument("--json", action="store_true", help="print JSON")
    add_cache_argument(p)
    add_dry_run(p)
    add_executor_arguments(p)
    p.set_defaults(func=run)
