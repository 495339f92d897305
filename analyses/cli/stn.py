"""``landscape stn``: search trajectory networks of stored runs, one per run set and merged."""

from __future__ import annotations

import argparse
from typing import Any

from analyses.cli.args import check_output, check_stores, int_list, print_json, progress, run_set
from analyses.cli.bounds import count
from analyses.cli.settings import add_setting, settings_of
from analyses.output.staging import staged_folder
from analyses.stn.settings import StnSettings, stn_table
from landscape.errors import InputError

MOST_CELLS, MOST_BUDGET = 10_000, 10**12
"""The largest values the flags take (a bound, not a default)."""


def run(args: argparse.Namespace) -> int:
    """Builds and writes the STNs of the stores, and prints their metrics."""
    check_stores(args.db, run_set=args.run_set)  # before the work's modules load: a wrong path is refused at once
    from analyses.stn.render import write_stn_report

    if args.pca_grid is not None and args.precision is not None:
        raise InputError("--precision (a hypercube) and --pca-grid (cells in the PCA plane) are two partitions: "
                         "choose one")
    settings = settings_of(StnSettings, args)
    check_output(args.out, directory=True)
    with progress(1 + len(settings.sensitivity), "stn", "partition") as bar:
        study = settings.run(args.db, run_set=args.run_set, progress=bar.update)
    with staged_folder(args.out) as out:  # made once the stores are read: bad input leaves no folder
        write_stn_report(study, out)
    summary = study.to_dict()
    if args.json:
        print_json(summary)
    else:
        print(stn_table(summary))
        print(f"written to {args.out}/")
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape stn``."""
    p = sub.add_parser("stn",
                       description="Each run's best-of-generation chain is a trajectory through locations of a "
                                   "partition of genome space (a hypercube at --precision decimals, or a grid of "
                                   "--pca-grid cells in the PCA plane of all runs); one STN per run set and one "
                                   "merged, with their metrics (shared locations among them), GraphML and a "
                                   "figure; --precisions and --grids give the metrics under other partitions.")
    p.add_argument("db", nargs="+", metavar="DB", help="lineage stores (run sets 1 and 2 share one space)")
    p.add_argument("--out", required=True, metavar="DIR", help="folder for GraphML, the figure and summary.json")
    add_setting(p, "--precision", StnSettings, type=int, help="hypercube partition: decimals (default {default})")
    add_setting(p, "--pca-grid", StnSettings, type=count("cells a side", MOST_CELLS, minimum=None), metavar="CELLS",
                help="PCA-plane partition: cells a side")
    p.add_argument("--run-set", type=run_set, help="only the stores' runs of this run set")
    add_setting(p, "--precisions", StnSettings, type=int_list("decimals", 0, "0,1,2"), metavar="P,P,...",
                help="also the metrics under hypercubes of these precisions")
    add_setting(p, "--grids", StnSettings, type=int_list("cells", 2, "10,20,40", maximum=MOST_CELLS),
                metavar="N,N,...", help="also the metrics under PCA grids of these sizes")
    add_setting(p, "--budget", StnSettings, type=count("evaluations a run", MOST_BUDGET, minimum=None),
                metavar="EVALS", help="cut every run at this many evaluations (default: the whole run)")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=run)
