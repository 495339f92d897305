"""``landscape bypass``: the bypass detector on pairs of stored genomes, one verdict each, and a paired test."""

from __future__ import annotations

import argparse
import itertools
import json
import time
from typing import Any

from analyses.cli.args import (
    add_executor_arguments,
    check_output,
    check_stores,
    non_negative,
    positive,
    progress,
    where_of,
)
from landscape.errors import InputError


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


def _quantile(value: str) -> float:
    try:
        q = float(value)
    except ValueError:
        q = float("nan")
    if not 0 <= q < 0.5:
        raise argparse.ArgumentTypeError(f"{value!r}: expected 0 (the profile's minimum) up to below 0.5")
    return q


def _individuals(args: argparse.Namespace) -> tuple[Any, list[tuple[Any, Any]]]:
    """The problem and the pairs of individuals to test."""
    from evolve.lineage import Lineage

    if args.pair and len(args.db) != 1:
        raise InputError("--pair names individuals of one store: give exactly one DB")
    if not args.pair and not args.final_bests and not args.improvements:
        raise InputError("give --pair A,B (repeatable), --final-bests (every pair of the runs' final bests) or "
                         "--improvements N (the N largest morphological improvements, parent and child)")
    pairs, bests, descriptions, problem = [], [], set(), None
    for path in args.db:
        with Lineage(path) as lin:
            mine = [(lin.individual(a), lin.individual(b)) for a, b in args.pair]
            if args.improvements:
                steps = [lin.morphological_improvements(int(r.run)) for r in lin.runs().itertuples()]
                rows = sorted((row for df in steps for row in df.itertuples()), key=lambda r: (-r.gain, r.child))
                mine += [(lin.individual(int(r.parent)), lin.individual(int(r.child)))
                         for r in rows[:args.improvements]]
            best = [lin.best(int(r.run)) for r in lin.runs().itertuples() if int(r.generations_completed) >= 0] \
                if args.final_bests else []
            for ind in [x for p in mine for x in p] + best:
                descriptions.add(json.dumps(lin.problem(ind.run), sort_keys=True))
            if problem is None and (mine or best):
                problem = lin.rebuild((mine[0][0] if mine else best[0]).run)
            pairs += mine
            bests += best
    if len(descriptions) > 1:
        raise InputError("the individuals come from runs of different problems; test one problem at a time")
    pairs += list(itertools.combinations(bests, 2))
    if not pairs or problem is None:
        raise InputError("no pair to test: the stores need at least two runs with an evaluated generation")
    return problem, pairs


def run(args: argparse.Namespace) -> int:
    """One detection per pair: the verdict, the barriers, a figure; then the share of bypasses and the test."""
    from analyses.bypass.align import align_hidden
    from analyses.bypass.detector import detect
    from analyses.bypass.figure import plot_detection
    from analyses.bypass.pairs import pairs_test
    from analyses.bypass.path import PathSettings
    from analyses.output.report_folder import ReportFolder
    from analyses.walks.smoothing import smoothed
    from evolve.evaluator import Evaluator

    check_stores(args.db)
    if args.out is not None:
        check_output(args.out, directory=True)
    if args.budget < 1:
        raise InputError(f"--budget {args.budget}: expected at least 1 evaluation a path")
    settings = PathSettings(budget=args.budget)
    problem, pairs = _individuals(args)
    problem = smoothed(problem, args.starts)
    if problem.layout.morphology_loci.size == 0:
        raise InputError(f"{problem.name} has no morphological locus: there is no body to free")
    folder = ReportFolder(args.out) if args.out is not None else None
    rows, found = [], []
    started = time.perf_counter()
    with progress(len(pairs), "bypass", "pair") as bar, Evaluator(problem, where=where_of(args)) as ev:
        for a, b in pairs:
            al = align_hidden(problem.layout, a.genome, b.genome)
            genome_b = al.genome if args.align else b.genome
            d = detect(ev, a.genome, genome_b, replicates=args.replicates, settings=settings, quantile=args.quantile,
                       seed=args.seed)
            found.append(d)
            row = {"a": a.id, "b": b.id, "run_a": a.run, "run_b": b.run, "logged_a": a.fitness, "logged_b": b.fitness,
                   "aligned": bool(args.align and al.applies), "permutation": list(al.permutation),
                   "distance_before": al.distance_before, "distance_after": al.distance_after, **d.to_dict()}
            rows.append(row)
            if folder is not None:
                plot_detection(d, folder.file(f"pair-{a.id}-{b.id}.png"),
                               title=f"{a.id} and {b.id}: {d.verdict} (frozen {d.frozen_median:.3g}, free "
                                     f"{d.free_median:.3g}, spread {d.spread:.3g})")
            bar.update(1)
    minutes = (time.perf_counter() - started) / 60
    test = pairs_test(found)
    summary = {"problem": problem.name, "pairs": rows, "test": test.to_dict(),
               "settings": {"budget_per_path": args.budget, "replicates": args.replicates, "quantile": args.quantile,
                            "align": args.align, "seed": args.seed, "starts": args.starts},
               "evaluations": sum(d.evaluations for d in found), "minutes": minutes}
    if folder is not None:
        folder.write_json("summary.json", summary)
    if args.json:
        print(json.dumps(summary, indent=2, allow_nan=False, default=float))
        return 0
    print(f"{problem.name}: {len(pairs)} pairs, {args.replicates} searches a space of {args.budget} evaluations each; "
          f"{summary['evaluations']} evaluations, {minutes:.1f} min")
    print("   A       B     f(A)     f(B)  straight  frozen    free  spread  verdict")
    for r, d in zip(rows, found, strict=True):
        print(f"{r['a']:6d}  {r['b']:6d} {d.fitness_a:8.3f} {d.fitness_b:8.3f} {d.straight.below_lower:8.3f} "
              f"{d.frozen_median:7.3f} {d.free_median:7.3f} {d.spread:7.3f}  {d.verdict}")
    p = "n/a" if test.wilcoxon_p is None else f"{test.wilcoxon_p:.3g}"
    print(f"bypass in {test.bypasses} of {test.pairs} pairs; frozen minus free barrier, median "
          f"{test.median_difference:.3g}; one-sided Wilcoxon p = {p}")
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape bypass``."""
    p = sub.add_parser("bypass", help="does freeing the body lower the barrier between two genomes?",
                       description="For each pair of stored genomes: the fitness profile of the straight segment, "
                                   "then the best path found with the body frozen and with it free (same budget, "
                                   "--replicates searches each), the barriers and a verdict; over all pairs, the "
                                   "share of bypass verdicts and a one-sided Wilcoxon test of frozen minus free "
                                   "barriers. B's hidden neurons are first relabelled to A's (biped only).")
    p.add_argument("db", nargs="+", metavar="DB", help="lineage stores (of one problem)")
    p.add_argument("--pair", type=_pair, action="append", default=[], metavar="A,B",
                   help="two individual ids of the (one) store (repeatable)")
    p.add_argument("--final-bests", action="store_true", help="every pair of the runs' final bests")
    p.add_argument("--improvements", type=positive, metavar="N", help="the N largest morphological improvements of "
                   "the stores' lineages: a mutant fitter than its parent, with a body mutation (parent, child)")
    p.add_argument("--starts", type=positive, metavar="K", help="score the biped over K leaned starts (a smoothed "
                   "landscape, K times the cost) instead of the store's own physics")
    p.add_argument("--budget", type=int, default=2000, metavar="EVALS", help="evaluations per path search "
                   "(default 2000)")
    p.add_argument("--replicates", type=positive, default=5, help="path searches per space (default 5)")
    p.add_argument("--quantile", type=_quantile, default=0.0, help="the profile's low point: 0 its minimum (default), "
                   "or a low quantile for a chaotic fitness, e.g. 0.05")
    p.add_argument("--no-align", dest="align", action="store_false", help="do not relabel B's hidden neurons")
    p.add_argument("--seed", type=non_negative, default=0, help="seed of the first search (default 0)")
    p.add_argument("--out", metavar="DIR", help="write a figure per pair and summary.json into DIR")
    p.add_argument("--json", action="store_true", help="print JSON")
    add_executor_arguments(p)
    p.set_defaults(func=run)
