"""``landscape project``: lineages in a PCA plane, or fitness on a plane through three stored genomes."""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path
from typing import Any

import numpy as np

from analyses.cli.args import (
    add_cache_argument,
    add_executor_arguments,
    check_cache,
    check_output,
    check_stores,
    int_list,
    positive_float,
    progress,
    run_set,
    where_of,
)
from analyses.cli.bounds import MAX_STARTS, check_memory, count
from analyses.output.staging import staged_folder
from landscape.errors import InputError
from landscape.problem import Simulated


def _ids(value: str) -> tuple[int, ...]:
    try:
        ids = tuple(int(v) for v in value.split(","))
    except ValueError:
        ids = ()
    if len(ids) not in (2, 3) or min(ids, default=-1) < 0:
        raise argparse.ArgumentTypeError(f"{value!r}: expected A,B,C (three individual ids) or A,B with --axis")
    return ids


def _pca(args: argparse.Namespace, out: Path) -> tuple[dict[str, Any], Any]:
    from analyses.output.report_folder import ReportFolder
    from analyses.projection.figure import plot_chains
    from analyses.projection.lineages import read_lineages
    from analyses.projection.pca import fit_pca

    chains, clouds = read_lineages(args.db, args.generations or (), run_set=args.run_set)
    fitted = "the populations of generations " + ",".join(map(str, args.generations)) if clouds else \
        "the best of each generation"
    projection = fit_pca(np.vstack([c.genomes for c in clouds or chains]))
    folder = ReportFolder(out)
    plot_chains(projection, chains, folder.file("pca.png"), clouds=clouds,
                title=f"best of each generation, {len(chains)} runs\nPCA of {projection.fitted_on} genomes ({fitted})")
    rows = []
    for c in chains:
        xy = projection.project(c.genomes)
        rows += [[c.label, c.group, "best", g, float(f), float(x), float(y)] for g, (f, (x, y)) in
                 enumerate(zip(c.fitness, xy, strict=True))]
    for c in clouds:
        xy = projection.project(c.genomes)
        g = int(c.label.split()[-1])
        rows += [[c.label, c.group, "population", g, float(f), float(x), float(y)] for f, (x, y) in
                 zip(c.fitness, xy, strict=True)]
    folder.write_csv("pca.csv", ["chain", "group", "kind", "generation", "fitness", "pc1", "pc2"], rows)
    return {"kind": "pca", "runs": len(chains), "genomes": projection.fitted_on, "fitted": fitted,
            "explained": projection.explained.tolist(), "evaluations": 0}, folder


def _plane(args: argparse.Namespace, out: Path) -> tuple[dict[str, Any], Any]:
    from analyses.output.report_folder import ReportFolder
    from analyses.projection.figure import plot_plane
    from analyses.projection.plane import axis, grid_for, grid_shape, plane_along, plane_through, sample_plane
    from analyses.selection import choose
    from analyses.walks.smoothing import smoothed
    from evolve.evaluator import Evaluator

    if len(args.db) != 1:
        raise InputError("--plane takes its genomes from one store")
    if len(args.plane) == 2 and args.axis is None:
        raise InputError("--plane A,B needs --axis LOCUS (a locus name or index) for its second direction")
    if len(args.plane) == 3 and args.axis is not None:
        raise InputError("--plane A,B,C is fixed by its three genomes: drop --axis")
    chosen = choose(args.db, ids=args.plane, run_set=args.run_set)
    inds = [ind for _, ind in chosen.individuals]
    problem = smoothed(chosen.problem, args.starts)
    names = [locus.name for locus in problem.layout.loci]
    labels = {f"{'ABC'[k]} (id {ind.id}, {ind.fitness:.3g})": ind.genome for k, ind in enumerate(inds)}
    if len(inds) == 3:
        plane = plane_through(*(i.genome for i in inds))
        v_label = "toward C, orthogonal to B - A (gene units)"
    else:
        locus = names.index(args.axis) if args.axis in names else None
        if locus is None:
            try:
                locus = int(args.axis)
            except ValueError:
                raise InputError(f"--axis {args.axis!r}: not a locus of {problem.name} (e.g. {names[0]}, or an index "
                                 f"0-{len(names) - 1})") from None
        plane = plane_along(inds[0].genome, inds[1].genome, axis(len(names), locus))
        v_label = f"along {names[locus]} (gene units)"
    n_x, n_y = grid_shape(plane, args.grid or 41, height=args.height)
    check_memory(f"a grid of {n_x} x {n_y} points", n_x * n_y * (len(names) + 4) * 8 * 2,
                 "pass a smaller --grid or --height")
    xs, ys = grid_for(plane, args.grid or 41, height=args.height)
    if args.budget is not None and len(xs) * len(ys) > args.budget:
        raise InputError(f"a grid of {len(xs)} x {len(ys)} = {len(xs) * len(ys)} points is over --budget {args.budget} "
                         "evaluations; pass a smaller --grid or a larger --budget")
    from analyses.budget import Part, advise

    advise("project", [Part(problem, len(xs) * len(ys), [i.genome for i in inds])], where_of(args),
           bound="at most", timed_on="the plane's stored genomes")  # points off the gene box are not evaluated
    folder = ReportFolder(out)  # only now: refused input leaves no folder behind
    started = time.perf_counter()
    with progress(len(xs) * len(ys), "plane", "eval") as bar, \
            Evaluator(problem, args.cache or ":memory:", where=where_of(args), progress=bar.update) as ev:
        sample = sample_plane(ev, plane, xs, ys)
        simulated = ev.simulated
    minutes = (time.perf_counter() - started) / 60
    plot_plane(sample, folder.file("plane.png"), points=labels, v_label=v_label,
               fitness_label="fitness (ul)" if isinstance(problem, Simulated) else "fitness",
               title=f"{problem.name}: fitness on the plane ({sample.evaluations} evaluations, {minutes:.1f} min)")
    gx, gy = np.meshgrid(xs, ys)
    folder.write_csv("plane.csv", ["x", "y", "fitness"],
                     [[float(x), float(y), None if not np.isfinite(f) else float(f)]
                      for x, y, f in zip(gx.ravel(), gy.ravel(), sample.fitness.ravel(), strict=True)])
    return {"kind": "plane", "problem": problem.name, "individuals": list(args.plane), "axis": args.axis,
            "grid": [len(xs), len(ys)], "evaluations": sample.evaluations, "simulated": simulated,
            "minutes": minutes, "length_ab": plane.length,
            "fitness_max": float(np.nanmax(sample.fitness)) if sample.evaluations else None}, folder


def run(args: argparse.Namespace) -> int:
    """Writes pca.png and pca.csv, or plane.png and plane.csv, and summary.json into ``--out``."""
    check_stores(args.db, run_set=args.run_set)
    check_output(args.out, directory=True)
    check_cache(args.cache)
    if args.generations and args.plane is not None:
        raise InputError("--generations chooses populations for the PCA; a --plane is fixed by its genomes: drop one")
    if args.plane is None:
        given = [f for f, v in (("--starts", args.starts), ("--axis", args.axis), ("--grid", args.grid),
                                ("--height", args.height), ("--budget", args.budget),
                                ("--cache", args.cache)) if v is not None]
        if given:
            raise InputError(f"{', '.join(given)} appl{'ies' if len(given) == 1 else 'y'} to a --plane A,B[,C] (the "
                             "PCA of stored lineages evaluates nothing): add --plane or drop them")
    if args.budget is not None and args.budget < 1:
        raise InputError(f"--budget {args.budget}: expected at least 1 evaluation")
    if args.grid is not None and args.grid < 2:
        raise InputError(f"--grid {args.grid}: expected at least 2 points a side")
    with staged_folder(args.out) as out:
        summary, folder = _pca(args, out) if args.plane is None else _plane(args, out)
        folder.write_json("summary.json", summary)
    if args.json:
        print(json.dumps(summary, indent=2, allow_nan=False))
    else:
        done = ", ".join(f"{k} {v:.4g}" if isinstance(v, float) else f"{k} {v}" for k, v in summary.items()
                         if k not in ("kind", "explained"))
        print(f"{summary['kind']}: {done}; written to {args.out}/")
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape project``."""
    p = sub.add_parser("project", help="lineages in a PCA plane, or fitness on a plane through stored genomes",
                       description="Without --plane: a PCA of every run's best of each generation (or of the "
                                   "populations of chosen --generations), the runs drawn in its PC1-PC2 plane, one "
                                   "panel per run set. With --plane A,B,C: fitness on "
                                   "the plane through three stored individuals; with --plane A,B --axis LOCUS: on "
                                   "the plane through A and B along a locus (a morphological axis: the measured "
                                   "Fig. 6). Evaluations are cached and run on the chosen executor.")
    p.add_argument("db", nargs="+", metavar="DB", help="lineage stores")
    p.add_argument("--run-set", type=run_set, help="only the stores' runs of this run set (the PCA's chains, the "
                   "plane's ids)")
    p.add_argument("--out", required=True, metavar="DIR", help="folder for the figure, CSV and summary.json")
    p.add_argument("--plane", type=_ids, metavar="A,B[,C]", help="individual ids of the plane's genomes")
    p.add_argument("--axis", metavar="LOCUS", help="with --plane A,B: the locus (name or index) of the second axis")
    p.add_argument("--grid", type=count("grid points a side", 10_000, minimum=None),
                   help="grid points from A's side to B's (default 41)")
    p.add_argument("--height", type=positive_float, help="half the grid's extent across, gene units (default: "
                   "square cells over half the length)")
    p.add_argument("--budget", type=count("evaluations", 10**9, minimum=None), metavar="EVALS",
                   help="with --plane: refuse a grid of more points than this")
    p.add_argument("--starts", type=count("starts", MAX_STARTS), metavar="K",
                   help="with --plane: score the biped over K leaned starts "
                   "(a smoothed landscape, K times the cost)")
    p.add_argument("--generations", type=int_list("generation numbers", 0, "0,50,299"), metavar="G,G,...",
                   help="without --plane: fit the PCA on the whole populations of these generations of every run, "
                   "and draw them beneath the chains")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    add_cache_argument(p)
    add_executor_arguments(p)
    p.set_defaults(func=run)
