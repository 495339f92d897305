"""``landscape replay``: re-simulate a logged individual under its run's stored problem and compare."""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path
from typing import Any

from analyses.cli.args import write_trajectory
from evolve.lineage import Lineage


def run(args: argparse.Namespace) -> int:
    """Re-simulates one logged individual; exit 0 if it gives the logged evaluation, 1 if not."""
    with Lineage(args.db) as lin:
        ind = lin.individual(args.individual)
        problem = lin.rebuild(ind.run)
    t = time.perf_counter()
    e = problem.evaluate(ind.genome, trajectory=args.trajectory is not None)
    seconds = time.perf_counter() - t
    if args.trajectory is not None:
        write_trajectory(Path(args.trajectory), e.trajectory)
    match = e.fitness == ind.fitness and e.steps == ind.steps and e.halt == ind.halt
    out = {"individual": args.individual, "run": ind.run, "logged_fitness": ind.fitness,
           "replayed_fitness": e.fitness, "logged_steps": ind.steps, "replayed_steps": e.steps,
           "logged_halt": ind.halt, "replayed_halt": e.halt, "match": match, "seconds": seconds}
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        verdict = "identical" if match else "DIFFERENT"
        print(f"individual {args.individual} (run {ind.run}): logged {ind.fitness!r}, replayed {e.fitness!r}: "
              f"{verdict}")
    return 0 if match else 1


def add_command(sub: Any) -> None:
    """Registers ``landscape replay``."""
    p = sub.add_parser("replay", help="re-simulate a logged individual",
                       description="Re-simulate one individual with its run's stored physics and compare.")
    p.add_argument("db", metavar="DB", help="the lineage store")
    p.add_argument("--individual", type=int, required=True, metavar="ID", help="individual id")
    p.add_argument("--trajectory", metavar="OUT.csv", help="write the centre of mass path (ul) as CSV")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=run)
