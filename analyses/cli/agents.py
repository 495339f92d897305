"""``landscape agents``: the four agents of Table 2 and a sample of their landscapes."""

from __future__ import annotations

import argparse
from typing import Any

from analyses.cli.args import print_json, progress
from analyses.cli.bounds import MAX_STEPS, count, seed
from landscape.biped.config import SimConfig


def run(args: argparse.Namespace) -> int:
    """Evaluates the zero genome, the fall baseline and random genomes of each agent."""
    from analyses.agents.summary import (  # imported when the command runs: --help stays fast
        format_agents,
        summarize_agents,
    )

    config = SimConfig() if args.steps is None else SimConfig(max_steps=args.steps)
    with progress(4 * args.samples, "agents") as bar:
        rows = summarize_agents(samples=args.samples, seed=args.seed, config=config, progress=bar.update)
    if args.json:
        print_json([r.to_dict() for r in rows])
    else:
        print(format_agents(rows))
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape agents``."""
    p = sub.add_parser("agents",
                       description="Evaluate the four agents of Table 2: body, fall baseline, zero genome, "
                                   "and random genomes with their halts and gaits.")
    p.add_argument("--samples", type=count("samples", 100_000), default=50,
                   help="random genomes per run set (default 50)")
    p.add_argument("--seed", type=seed, default=0, help="seed of the random genomes (default 0)")
    p.add_argument("--steps", type=count("steps", MAX_STEPS), help="maximum steps per evaluation (default 2000)")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=run)
