"""``landscape evaluate``: fitness, steps, halt and gait of one genome of a run set's agent."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import numpy as np

from analyses.cli.args import biped_of, print_json, run_set, write_trajectory
from analyses.cli.bounds import MAX_STEPS, count, seed
from analyses.output.genomes import read_genome


def run(args: argparse.Namespace) -> int:
    """Evaluates one genome from a file, or a random one, and prints what it did."""
    problem = biped_of(args, args.run_set)
    if args.genome is not None:
        genome = read_genome(args.genome)
        source = str(args.genome)
    else:
        genome = problem.layout.random(np.random.default_rng(args.random))
        source = f"random seed {args.random}"
    genome = problem.layout.validate(genome)
    result = problem.evaluate(genome, trajectory=args.trajectory is not None)
    if args.trajectory is not None:
        write_trajectory(Path(args.trajectory), result.trajectory)
    if args.json:
        out = {"run_set": args.run_set, "genome_length": len(problem.layout), "genome_source": source}
        out.update(result.to_dict())
        out["config"] = problem.config.to_dict()
        print_json(out)
        return 0
    g = result.gait
    print(f"run set {args.run_set} ({problem.name}), genome: {source}")
    print(f"fitness {result.fitness:.3f} ul, steps {result.steps}, halt {result.halt}")
    print(
        f"gait: touchdowns L {g.touchdowns_left} R {g.touchdowns_right}, alternating {g.alternating_touchdowns}, "
        f"single support {g.single_support_share:.0%}, upright {g.steps_upright}/{result.steps} steps, "
        f"lowest centre of mass {g.lowest_com_height:.2f} ul"
    )
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape evaluate``."""
    p = sub.add_parser("evaluate",
                       description="Simulate one genome and print its fitness, steps, halt and gait.")
    p.add_argument("--run-set", type=run_set, required=True, help="1-4 (Table 2)")
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument("--genome", metavar="FILE", help="genome file: plain text or JSON numbers")
    src.add_argument("--random", metavar="SEED", type=seed, help="evaluate a random genome from this seed")
    p.add_argument("--steps", type=count("steps", MAX_STEPS), help="maximum steps (default 2000)")
    p.add_argument("--physics", action="append", default=[], metavar="KEY=VALUE",
                   help="override a SimConfig setting, e.g. --physics starts=3 (repeatable)")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.add_argument("--trajectory", metavar="OUT.csv", help="write the centre of mass path (ul) as CSV")
    p.set_defaults(func=run)
