"""``landscape robustness``: how much of each final best's fitness survives a leaned start."""

from __future__ import annotations

import argparse
import json
from typing import Any


def _lean(value: str) -> float:
    try:
        x = float(value)
    except ValueError:
        x = float("nan")
    if not (x == x and 0 < abs(x) <= 0.1):
        raise argparse.ArgumentTypeError(f"lean {value!r}: expected a small non-zero angle in radians, |lean| <= 0.1")
    return x


def cmd_robustness(args: argparse.Namespace) -> int:
    """Re-evaluates final bests (or one individual) from leaned starts."""
    from analyses.start_robustness import LEANS, final_best_robustness, format_robustness, start_robustness
    from evolve.lineage import Lineage

    leans = tuple(args.lean) if args.lean else LEANS
    if args.individual is not None and len(args.db) != 1:
        raise ValueError("--individual needs exactly one store")
    rows = []
    for path in args.db:
        with Lineage(path) as lin:
            if args.individual is not None:
                rows.append(start_robustness(lin, args.individual, leans))
            else:
                rows.extend(final_best_robustness(lin, leans))
    if not rows:
        raise ValueError(f"{', '.join(args.db)}: no run holds an evaluated generation; evolve first")
    if args.json:
        print(json.dumps([r.to_dict() for r in rows], indent=2, allow_nan=False))
    else:
        print(format_robustness(rows))
    return 0


def add_robustness_command(sub: Any) -> None:
    """Registers ``landscape robustness`` on the CLI's subparsers."""
    from analyses.start_robustness import LEANS

    p = sub.add_parser("robustness", help="each final best's fitness from imperceptibly leaned starts",
                       description="Re-evaluate each run's final best (or one individual) from starts leaned by "
                                   "tiny angles, under the run's stored physics, and report the median distance "
                                   "it keeps. A best that keeps little is a lucky trajectory of a chaotic gait.")
    p.add_argument("db", nargs="+", metavar="DB", help="lineage stores")
    p.add_argument("--individual", type=int, metavar="ID", help="one individual instead of the final bests")
    p.add_argument("--lean", type=_lean, action="append", metavar="RAD",
                   help=f"a start lean in radians (repeatable; default {', '.join(f'{x:g}' for x in LEANS)})")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_robustness)
