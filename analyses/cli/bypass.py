"""``landscape bypass``: the bypass detector on pairs of stored genomes, one verdict each, and a paired test."""

from __future__ import annotations

import argparse
import contextlib
import itertools
import json
import math
import time
from collections.abc import Callable
from typing import Any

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
from analyses.output.staging import staged_folder
from analyses.selection import WITHIN_RUNS, choose
from landscape.errors import InputError
from landscape.problem import Simulated

DEFAULT_BUDGET = 1000
"""The default budget of a path search: above the 790 that the power curve validated for the body
search at 3 replicates (:data:`analyses.bypass.power.VALIDATED`), where it was right in 20 of 20 seeds."""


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


def _individuals(args: argparse.Namespace) -> tuple[Any, list[tuple[Any, Any]]]:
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
    return chosen.problem, pairs


def run(args: argparse.Namespace) -> int:
    """One detection per pair: the verdict, the barriers, the difference and its interval, a figure; then the test."""
    from analyses.bypass.align import align_hidden
    from analyses.bypass.detector import detect
    from analyses.bypass.figure import plot_detection, summary_line
    from analyses.bypass.pairs import pairs_test
    from analyses.bypass.path import PathSettings
    from analyses.bypass.power import budget_warning
    from analyses.output.report_folder import ReportFolder
    from analyses.stats.text import render
    from analyses.walks.smoothing import smoothed
    from evolve.cache import EvaluationCache
    from evolve.evaluator import Evaluator

    check_stores(args.db)
    if args.out is not None:
        check_output(args.out, directory=True)
    check_cache(args.cache)
    if args.budget < 1:
        raise InputError(f"--budget {args.budget}: expected at least 1 evaluation a path")
    replicates = args.replicates if args.replicates is not None else (5 if args.search == "random" else 3)
    settings = PathSettings(budget=args.budget)
    settings.check_budget()
    problem, pairs = _individuals(args)
    searched = smoothed(problem, args.starts)
    measured = smoothed(problem, args.measure_starts) if args.measure_starts is not None else None
    if searched.layout.morphology_loci.size == 0:
        raise InputError(f"{searched.name} has no morphological locus: there is no body to free")
    warning = budget_warning(args.budget, replicates, args.search)
    from analyses.budget import Part, advise, detection_evaluations, pairs_warning

    search, profile = detection_evaluations(args.budget, replicates, measured=measured is not None, settings=settings)
    genomes = [ind.genome for pair in pairs for ind in pair]
    parts = [Part(searched, len(pairs) * search, genomes), Part(measured or searched, len(pairs) * profile, genomes)]
    advise("bypass", parts if measured is not None else [Part(searched, len(pairs) * (search + profile), genomes)],
           where_of(args), bound="at most" if args.search == "random" else "about",
           timed_on="the pairs' stored genomes", warnings=[warning, pairs_warning(len(pairs))])
    rows, found = [], []
    started = time.perf_counter()
    with contextlib.ExitStack() as stack:
        folder = ReportFolder(stack.enter_context(staged_folder(args.out))) if args.out is not None else None
        cache = stack.enter_context(contextlib.closing(EvaluationCache(args.cache or ":memory:")))
        bar = stack.enter_context(progress(len(pairs), "bypass", "pair"))
        ev = stack.enter_context(Evaluator(searched, cache, where=where_of(args)))
        mv = stack.enter_context(Evaluator(measured if measured is not None else searched, cache,
                                           where=where_of(args)))
        for a, b in pairs:
            al = align_hidden(searched.layout, a.genome, b.genome)
            genome_b = al.genome if args.align else b.genome
            d = detect(ev, a.genome, genome_b, replicates=replicates, settings=settings, quantile=args.quantile,
                       seed=args.seed, search=args.search, rule=args.rule, tolerance=args.tolerance,
                       alpha=args.alpha, measure=mv if measured is not None else None)
            found.append(d)
            row = {"a": a.id, "b": b.id, "run_a": a.run, "run_b": b.run, "logged_a": a.fitness, "logged_b": b.fitness,
                   "aligned": bool(args.align and al.applies), "permutation": list(al.permutation),
                   "distance_before": al.distance_before, "distance_after": al.distance_after, **d.to_dict()}
            rows.append(row)
            if folder is not None:
                plot_detection(d, folder.file(f"pair-{a.id}-{b.id}.png"), title=f"{a.id} and {b.id}: {summary_line(d)}",
                               unit="ul" if isinstance(searched, Simulated) else None)
            bar.update(1)
        minutes = (time.perf_counter() - started) / 60
        test = pairs_test(found)
        summary = {"problem": searched.name, "pairs": rows, "test": test.to_dict(), "warning": warning,
                   "settings": {"budget_per_path": args.budget, "replicates": replicates, "quantile": args.quantile,
                                "search": args.search, "rule": found[0].decision.rule if found[0].decision else None,
                                "tolerance": args.tolerance, "alpha": args.alpha, "align": args.align,
                                "seed": args.seed,
                                "starts": args.starts, "measure_starts": args.measure_starts},
                   "evaluations": sum(d.evaluations for d in found), "minutes": minutes}
        if folder is not None:
            folder.write_json("summary.json", summary)
    if args.json:
        print(json.dumps(summary, indent=2, allow_nan=False, default=float))
        return 0
    rule = summary["settings"]["rule"]
    plural = "s" if len(pairs) != 1 else ""
    print(f"{searched.name}: {len(pairs)} pair{plural}, {replicates} searches a space of {args.budget} evaluations "
          f"each ({args.search} search, {'best replicate' if rule == 'best' else 'median of replicates'}); "
          f"{summary['evaluations']} evaluations, {minutes:.1f} min")
    print(f"   A       B     f(A)     f(B)  straight  frozen    free  difference [{1 - args.alpha:.0%} interval]  "
          "verdict")
    for r, d in zip(rows, found, strict=True):
        v = d.decision
        assert v is not None
        interval = "" if v.interval is None else f"[{v.interval[0]:5.2f}, {v.interval[1]:5.2f}]"
        print(f"{r['a']:6d}  {r['b']:6d} {d.fitness_a:8.3f} {d.fitness_b:8.3f} {d.straight.below_lower:8.3f} "
              f"{v.frozen:7.3f} {v.free:7.3f}  {v.relative:6.2f} {interval:16s}  {d.verdict}")
    p = "n/a" if test.wilcoxon_p is None else f"{test.wilcoxon_p:.3g}"
    print(f"bypass in {test.bypasses} of {test.pairs} pairs; frozen minus free barrier, median "
          f"{test.median_difference:.3g}; one-sided Wilcoxon p = {p}")
    if test.comparison is not None:
        print(render(test.comparison))
    if args.final_bests and len(pairs) > 1:
        print("note: pairs among final bests share genomes, so they are not independent; --within-runs gives one "
              "pair per event")
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape bypass``."""
    p = sub.add_parser("bypass", help="does freeing the body lower the barrier between two genomes?",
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
    p.add_argument("--starts", type=positive, metavar="K", help="score the biped over K leaned starts (a smoothed "
                   "landscape, K times the cost) instead of the store's own physics")
    p.add_argument("--budget", type=count("evaluations a path", 10_000_000, minimum=None), default=DEFAULT_BUDGET,
                   metavar="EVALS", help="evaluations per path "
                   f"search, the same in both spaces (default {DEFAULT_BUDGET}; below the 790 that the power curve in "
                   "docs/bypass.md validated for the body search at 3 replicates, a warning is printed)")
    p.add_argument("--replicates", type=count("replicates", 1_000),
                   help="path searches per space (default 3 for the body search, 5 for the random one)")
    p.add_argument("--search", choices=("body", "follow", "random"), default="body", help="body: the body's curve "
                   "along each frozen path, by CMA-ES (default); follow: the same march with the controller corrected "
                   "where the ridge bends away from it, the free path's controller profiled again with the body "
                   "frozen (a frozen path), and a noise margin from tiny steps (issue 29, docs/bypass.md); random: "
                   "issue 13's random steps in both spaces")
    p.add_argument("--rule", choices=("best", "median"), help="the verdict from the best re-measured replicate of "
                   "each space (default for the body search) or from medians and their spread (default for random)")
    p.add_argument("--tolerance", type=_tolerance, help="the barrier that counts as none, fitness units (default 5 "
                   "%% of the straight segment's fitness range)")
    p.add_argument("--alpha", type=_alpha, default=0.05, help="one minus the confidence of the difference's "
                   "bootstrap interval over replicates (default 0.05)")
    p.add_argument("--measure-starts", type=positive, metavar="K", help="search on the store's physics (or "
                   "--starts) but profile the straight segment and the paths found on the biped smoothed over K "
                   "starts, for a chaotic fitness")
    p.add_argument("--quantile", type=_quantile, default=0.0, help="the profile's low point: 0 its minimum (default), "
                   "or a low quantile for a chaotic fitness, e.g. 0.05")
    p.add_argument("--no-align", dest="align", action="store_false", help="do not relabel B's hidden neurons")
    p.add_argument("--seed", type=non_negative, default=0, help="seed of the first search (default 0)")
    p.add_argument("--out", metavar="DIR", help="write a figure per pair and summary.json into DIR")
    p.add_argument("--json", action="store_true", help="print JSON")
    add_cache_argument(p)
    add_executor_arguments(p)
    p.set_defaults(func=run)
