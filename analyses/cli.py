"""The ``landscape`` command line.

Every command has ``--help``. Errors are one line on stderr (``landscape <command>: error:
...``) and a non-zero exit, never a traceback.
"""

from __future__ import annotations

import argparse
import csv
import json
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, NoReturn

import numpy as np
from tqdm import tqdm

from analyses.progress import progress_bar

EXIT_USAGE = 2


class CliError(Exception):
    """A user error: printed as one line, exit status 2."""


class _Parser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line."""

    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _progress(total: int, desc: str) -> tqdm:
    return progress_bar(total, desc, "eval", leave=False)


def _print_json(data: Any) -> None:
    print(json.dumps(data, indent=2, allow_nan=False))


def _run_set(value: str) -> int:
    from landscape.problem import RUN_SETS

    try:
        n = int(value)
    except ValueError:
        n = -1
    if n not in RUN_SETS:
        raise argparse.ArgumentTypeError(f"unknown run set {value!r}; expected 1, 2, 3 or 4 (Table 2)")
    return n


def _positive(value: str) -> int:
    try:
        n = int(value)
    except ValueError:
        n = 0
    if n < 1:
        raise argparse.ArgumentTypeError(f"{value!r} is not a positive whole number")
    return n


def _problem_of_flags(args: argparse.Namespace) -> Any:
    """The run set's problem under ``--steps`` and each ``--physics KEY=VALUE``."""
    from analyses.cli_evolve import sim_config_from_args
    from landscape.problem import make_problem

    return make_problem(args.run_set, sim_config_from_args(args))


def cmd_evaluate(args: argparse.Namespace) -> int:
    """``landscape evaluate``: fitness, steps, halt and gait of one genome."""
    from analyses.genome_io import read_genome

    problem = _problem_of_flags(args)
    if args.genome is not None:
        genome = read_genome(args.genome)
        source = str(args.genome)
    else:
        genome = problem.layout.random(np.random.default_rng(args.random))
        source = f"random seed {args.random}"
    genome = problem.layout.validate(genome)
    result = problem.evaluate(genome, trajectory=args.trajectory is not None)
    if args.trajectory is not None:
        _write_trajectory(Path(args.trajectory), result.trajectory)
    if args.json:
        out = {"run_set": args.run_set, "genome_length": len(problem.layout), "genome_source": source}
        out.update(result.to_dict())
        out["config"] = problem.config.to_dict()
        _print_json(out)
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


def _write_trajectory(path: Path, trajectory: np.ndarray | None) -> None:
    if trajectory is None:
        raise CliError("this problem has no trajectory to write")
    try:
        with path.open("w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["step", "east_ul", "north_ul", "up_ul"])
            for i, (x, y, z) in enumerate(trajectory):
                w.writerow([i, repr(float(x)), repr(float(y)), repr(float(z))])
    except OSError as exc:
        raise CliError(f"cannot write trajectory to {str(path)!r}: {exc.strerror}") from None


def cmd_agents(args: argparse.Namespace) -> int:
    """``landscape agents``: the four agents of Table 2 and a sample of their landscapes."""
    from analyses.agents import format_agents, summarize_agents
    from landscape.config import SimConfig

    config = SimConfig() if args.steps is None else SimConfig(max_steps=args.steps)
    with _progress(4 * args.samples, "agents") as bar:
        rows = summarize_agents(samples=args.samples, seed=args.seed, config=config, progress=bar.update)
    if args.json:
        _print_json([r.to_dict() for r in rows])
    else:
        print(format_agents(rows))
    return 0


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of every command."""
    parser = _Parser(prog="landscape", description="Fitness landscapes of the Bongard & Paul (2001) biped.")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND", parser_class=_Parser)

    p = sub.add_parser("agents", help="the paper's four agents and a sample of their landscapes",
                       description="Evaluate the four agents of Table 2: body, fall baseline, zero genome, "
                                   "and random genomes with their halts and gaits.")
    p.add_argument("--samples", type=_positive, default=50, help="random genomes per run set (default 50)")
    p.add_argument("--seed", type=int, default=0, help="seed of the random genomes (default 0)")
    p.add_argument("--steps", type=_positive, help="maximum steps per evaluation (default 2000)")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_agents)

    p = sub.add_parser("evaluate", help="evaluate one genome",
                       description="Simulate one genome and print its fitness, steps, halt and gait.")
    p.add_argument("--run-set", type=_run_set, required=True, help="1-4 (Table 2)")
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument("--genome", metavar="FILE", help="genome file: plain text or JSON numbers")
    src.add_argument("--random", metavar="SEED", type=int, help="evaluate a random genome from this seed")
    p.add_argument("--steps", type=_positive, help="maximum steps (default 2000)")
    p.add_argument("--physics", action="append", default=[], metavar="KEY=VALUE",
                   help="override a SimConfig setting, e.g. --physics starts=3 (repeatable)")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.add_argument("--trajectory", metavar="OUT.csv", help="write the centre of mass path (ul) as CSV")
    p.set_defaults(func=cmd_evaluate)

    from analyses.cli_evolve import add_commands

    add_commands(sub, _positive, _run_set)
    from analyses.cli_lineage import add_lineage_command

    add_lineage_command(sub)
    from analyses.cli_bench import add_bench_command

    add_bench_command(sub, _positive, _run_set)
    from analyses.cli_compare import add_compare_command

    add_compare_command(sub, _positive)
    from analyses.cli_report import add_report_command

    add_report_command(sub)
    from analyses.cli_knockout import add_knockout_command

    add_knockout_command(sub, _positive, _run_set)
    from analyses.cli_robustness import add_robustness_command

    add_robustness_command(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Runs the command line; returns the exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    func: Callable[[argparse.Namespace], int] = args.func
    prog = f"landscape {args.command}"
    try:
        return func(args)
    except (CliError, ValueError) as exc:
        print(f"{prog}: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print(f"{prog}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
