"""``landscape project``: lineages in a PCA plane, or fitness on a plane through three stored genomes."""

from __future__ import annotations

import argparse
from typing import Any

from analyses.cli.args import (
    add_cache_argument,
    add_executor_arguments,
    check_cache,
    check_output,
    check_stores,
    int_list,
    positive_float,
    print_json,
    progress,
    run_set,
    where_of,
)
from analyses.cli.bounds import MAX_STARTS, check_memory, count
from analyses.cli.settings import add_dry_run, add_setting, print_plan, settings_of
from analyses.output.staging import staged_folder
from analyses.projection.plane_study import PlaneSettings
from landscape.errors import InputError

MOST_GRID, MOST_BUDGET = 10_000, 10**9
"""The largest values the flags take (a bound, not a default)."""


def _ids(value: str) -> tuple[int, ...]:
    try:
        ids = tuple(int(v) for v in value.split(","))
    except ValueError:
        ids = ()
    if len(ids) not in (2, 3) or min(ids, default=-1) < 0:
        raise argparse.ArgumentTypeError(f"{value!r}: expected A,B,C (three individual ids) or A,B with --axis")
    return ids


def _plane_study(args: argparse.Namespace) -> Any:
    """The plane the flags ask for, through the store's individuals (refused before any work when it cannot be)."""
    from analyses.projection.plane_study import PlaneSettings, PlaneStudy
    from analyses.selection import choose
    from analyses.walks.smoothing import smoothed

    settings = settings_of(PlaneSettings, args)
    if len(args.db) != 1:
        raise InputError("--plane takes its genomes from one store")
    if len(args.plane) == 2 and args.axis is None:
        raise InputError("--plane A,B needs --axis LOCUS (a locus name or index) for its second direction")
    if len(args.plane) == 3 and args.axis is not None:
        raise InputError("--plane A,B,C is fixed by its three genomes: drop --axis")
    chosen = choose(args.db, ids=args.plane, run_set=args.run_set)
    study = PlaneStudy.of(smoothed(chosen.problem, args.starts), [ind for _, ind in chosen.individuals], args.axis,
                          settings)
    check_memory(*study.memory(), "pass a smaller --grid or --height")
    return study


def _check_flags(args: argparse.Namespace) -> None:
    """Stores, outputs and the cache checked, and the flags of a plane refused for a PCA (it evaluates nothing)."""
    check_stores(args.db, run_set=args.run_set)
    check_output(args.out, directory=True)
    check_cache(args.cache)
    if args.generations and args.plane is not None:
        raise InputError("--generations chooses populations for the PCA; a --plane is fixed by its genomes: drop one")
    if args.plane is None:
        given = [f for f, v in (("--starts", args.starts), ("--axis", args.axis), ("--grid", args.grid),
                                ("--height", args.height), ("--budget", args.budget),
                                ("--cache", args.cache)) if v is not None] + (["--dry-run"] if args.dry_run else [])
        if given:
            raise InputError(f"{', '.join(given)} appl{'ies' if len(given) == 1 else 'y'} to a --plane A,B[,C] (the "
                             "PCA of stored lineages evaluates nothing): add --plane or drop them")


def run(args: argparse.Namespace) -> int:
    """Writes pca.png and pca.csv, or plane.png and plane.csv, and summary.json into ``--out``."""
    _check_flags(args)  # before the work's modules load: bad input is refused at once
    from analyses.output.report_folder import ReportFolder
    from analyses.projection.pca_study import lineage_pca, write_pca
    from analyses.projection.plane_study import write_plane

    if args.plane is None:
        result, write = lineage_pca(args.db, args.generations or (), run_set=args.run_set), write_pca
    else:
        study = _plane_study(args)
        print_plan(study.plan(where_of(args)))
        if args.dry_run:
            return 0
        with progress(study.points(), "plane", "eval") as bar:
            result, write = study.run(where_of(args), cache=args.cache, progress=bar.update), write_plane
    with staged_folder(args.out) as out:  # only now: refused input leaves no folder behind
        folder = ReportFolder(out)
        summary = write(result, folder)
        folder.write_json("summary.json", summary)
    if args.json:
        print_json(summary)
    else:
        done = ", ".join(f"{k} {v:.4g}" if isinstance(v, float) else f"{k} {v}" for k, v in summary.items()
                         if k not in ("kind", "explained"))
        print(f"{summary['kind']}: {done}; written to {args.out}/")
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape project``."""
    p = sub.add_parser("project",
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
    add_setting(p, "--grid", PlaneSettings, type=count("grid points a side", MOST_GRID, minimum=None),
                help="grid points from A's side to B's (default {default})")
    add_setting(p, "--height", PlaneSettings, type=positive_float, help="half the grid's extent across, gene units "
                "(default: square cells over half the length)")
    add_setting(p, "--budget", PlaneSettings, type=count("evaluations", MOST_BUDGET, minimum=None), metavar="EVALS",
                help="with --plane: refuse a grid of more points than this")
    p.add_argument("--starts", type=count("starts", MAX_STARTS), metavar="K",
                   help="with --plane: score the biped over K leaned starts "
                   "(a smoothed landscape, K times the cost)")
    p.add_argument("--generations", type=int_list("generation numbers", 0, "0,50,299"), metavar="G,G,...",
                   help="without --plane: fit the PCA on the whole populations of these generations of every run, "
                   "and draw them beneath the chains")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    add_cache_argument(p)
    add_dry_run(p)
    add_executor_arguments(p)
    p.set_defaults(func=run)
