"""``landscape stn``: search trajectory networks of stored runs, one per run set and merged."""

from __future__ import annotations

import argparse
from typing import Any

from analyses.cli.args import check_output, check_stores, int_list, print_json, progress, run_set
from analyses.cli.bounds import count
from analyses.output.staging import staged_folder
from analyses.output.tables import runs_text
from landscape.errors import InputError


def _format(summary: dict[str, Any]) -> str:
    names = ["nodes", "edges", "best_nodes", "end_nodes", "components", "best_strength", "mean_path_length",
             "mean_weighted_path_length", "paths", "shared_nodes", "shared_share", "best"]
    nets = summary["networks"]
    lines = [f"{runs_text(summary['runs'])}, {summary['partition']}", f"{'metric':26s}" + "".join(f"{n[:14]:>16s}"
                                                                                         for n in nets)]
    for m in names:
        cells = ["n/a" if nets[n][m] is None else f"{nets[n][m]:.4g}" for n in nets]
        lines.append(f"{m:26s}" + "".join(f"{c:>16s}" for c in cells))
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    """Builds and writes the STNs of the stores, and prints their metrics."""
    from analyses.lon.identity import check_precision
    from analyses.stn.render import write_stn_report
    from analyses.stn.study import Partition, stn_study

    check_stores(args.db, run_set=args.run_set)
    if args.budget is not None and args.budget < 1:
        raise InputError(f"--budget {args.budget}: expected at least 1 evaluation a run")
    check_output(args.out, directory=True)
    if args.pca_grid is not None and args.precision is not None:
        raise InputError("--precision (a hypercube) and --pca-grid (cells in the PCA plane) are two partitions: "
                         "choose one")
    if args.pca_grid is not None and args.pca_grid < 2:
        raise InputError(f"--pca-grid {args.pca_grid}: expected at least 2 cells a side")
    if args.pca_grid is None:
        check_precision(args.precision if args.precision is not None else 1)
    for p in args.precisions or ():
        check_precision(p)
    partition = Partition("pca", args.pca_grid) if args.pca_grid is not None else \
        Partition("hypercube", 1 if args.precision is None else args.precision)
    sensitivity = [Partition("hypercube", p) for p in args.precisions or ()] + \
        [Partition("pca", c) for c in args.grids or ()]
    with progress(1 + len(sensitivity), "stn", "partition") as bar:
        study = stn_study(args.db, partition, sensitivity, budget=args.budget, progress=bar.update,
                          run_set=args.run_set)
    with staged_folder(args.out) as out:  # made once the stores are read: bad input leaves no folder
        write_stn_report(study, out)
    summary = study.to_dict()
    if args.json:
        print_json(summary)
    else:
        print(_format(summary))
        print(f"written to {args.out}/")
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape stn``."""
    p = sub.add_parser("stn", help="search trajectory networks of stored runs, per run set and merged",
                       description="Each run's best-of-generation chain is a trajectory through locations of a "
                                   "partition of genome space (a hypercube at --precision decimals, or a grid of "
                                   "--pca-grid cells in the PCA plane of all runs); one STN per run set and one "
                                   "merged, with their metrics (shared locations among them), GraphML and a "
                                   "figure; --precisions and --grids give the metrics under other partitions.")
    p.add_argument("db", nargs="+", metavar="DB", help="lineage stores (run sets 1 and 2 share one space)")
    p.add_argument("--out", required=True, metavar="DIR", help="folder for GraphML, the figure and summary.json")
    p.add_argument("--precision", type=int, help="hypercube partition: decimals (default 1)")
    p.add_argument("--pca-grid", type=count("cells a side", 10_000, minimum=None), metavar="CELLS",
                   help="PCA-plane partition: cells a side")
    p.add_argument("--run-set", type=run_set, help="only the stores' runs of this run set")
    p.add_argument("--precisions", type=int_list("decimals", 0, "0,1,2"), metavar="P,P,...",
                   help="also the metrics under hypercubes of these precisions")
    p.add_argument("--grids", type=int_list("cells", 2, "10,20,40", maximum=10_000), metavar="N,N,...",
                   help="also the metrics under PCA grids of these sizes")
    p.add_argument("--budget", type=count("evaluations a run", 10**12, minimum=None), metavar="EVALS",
                   help="cut every run at this many evaluations (default: the whole run)")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=run)
