"""What the commands share: argument types, flag groups, and small printers (the parser: :mod:`.parser`).

Every user error is :class:`landscape.InputError` (a ``ValueError``): :func:`analyses.cli.main.main`
prints it as one line, ``landscape <command>: error: ...``, and exits 2. Argument types raise
``argparse.ArgumentTypeError``, which argparse prints the same way.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import shlex
import sqlite3
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from tqdm import tqdm

from analyses.cli.bounds import MAX_STEPS, WORKERS_HELP, count, default_workers, workers
from analyses.cli.bounds import cpu_count as cpu_count  # where the commands have always found it
from analyses.cli.problem_spec import problem_of_spec
from analyses.cli.problem_spec import problem_spec as parse_problem_spec
from analyses.output.progress import progress_bar
from analyses.output.provenance import read_stores
from evolve.config import GAConfig
from evolve.executors import Where
from evolve.lineage import Lineage
from landscape.biped.config import SimConfig
from landscape.biped.problem import RUN_SETS, make_problem
from landscape.bounds import FLAT_FACTORIES, PHYSICS_MOST
from landscape.errors import InputError


def _whole(value: str) -> int | None:
    try:
        return int(value)
    except ValueError:
        return None


def positive(value: str) -> int:
    """A whole number of at least 1."""
    n = _whole(value)
    if n is None or n < 1:
        raise argparse.ArgumentTypeError(f"{value!r} is not a positive whole number")
    return n


def non_negative(value: str) -> int:
    """A whole number of 0 or more (a seed, a count that may be zero)."""
    n = _whole(value)
    if n is None or n < 0:
        raise argparse.ArgumentTypeError(f"{value!r} is not a whole number of 0 or more")
    return n


def positive_float(value: str) -> float:
    """A finite number above 0 (NaN and infinity are refused)."""
    try:
        x = float(value)
    except ValueError:
        x = float("nan")
    if not (math.isfinite(x) and x > 0):
        raise argparse.ArgumentTypeError(f"{value!r} is not a finite number above 0")
    return x


def run_set(value: str) -> int:
    """One of the paper's run sets, 1-4."""
    n = _whole(value)
    if n not in RUN_SETS:
        raise argparse.ArgumentTypeError(f"unknown run set {value!r}; expected 1, 2, 3 or 4 (Table 2)")
    return n


def run_sets(value: str) -> tuple[int, ...]:
    """Distinct run sets, comma-separated (``1,2``)."""
    try:
        sets = tuple(int(v) for v in value.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{value!r}: expected run sets like 1,2") from None
    if not sets or any(s not in RUN_SETS for s in sets) or len(set(sets)) != len(sets):
        raise argparse.ArgumentTypeError(f"{value!r}: expected distinct run sets from 1-4, like 1,2")
    return sets


def lean(value: str) -> float:
    """A small non-zero start lean, radians."""
    try:
        x = float(value)
    except ValueError:
        x = float("nan")
    if not (math.isfinite(x) and 0 < abs(x) <= 0.1):
        raise argparse.ArgumentTypeError(f"lean {value!r}: expected a small non-zero angle in radians, |lean| <= 0.1")
    return x


_CLI_FACTORIES = FLAT_FACTORIES
"""The registered problems whose arguments are flat."""


def problem_spec(value: str) -> tuple[str, dict[str, Any]]:
    """``NAME[:KEY=VALUE,...]`` or ``MODULE:FACTORY[:KEY=VALUE,...]`` (see :mod:`analyses.cli.problem_spec`)."""
    return parse_problem_spec(value)


def add_executor_arguments(p: argparse.ArgumentParser) -> None:
    """Where evaluations run: ``--workers``, ``--scheduler`` or ``--dask-workers`` (see :func:`where_of`)."""
    where = p.add_mutually_exclusive_group()
    where.add_argument("--workers", type=workers, default=default_workers(), help=WORKERS_HELP)
    where.add_argument("--scheduler", metavar="ADDR", help="address of a running Dask scheduler")
    where.add_argument("--dask-workers", type=workers, metavar="N", help="start a local Dask cluster of N workers "
                       "(at most the cores, as --workers)")


def where_of(args: argparse.Namespace) -> Where:
    """The executor the flags of :func:`add_executor_arguments` ask for."""
    return Where(workers=args.workers, scheduler=args.scheduler, dask_workers=args.dask_workers)


def add_physics_arguments(p: argparse.ArgumentParser | Any, *, steps_help: str = "maximum steps per evaluation "
                          "(default 2000)") -> None:
    """``--steps`` and ``--physics KEY=VALUE`` (see :func:`sim_config_of`)."""
    p.add_argument("--steps", type=count("steps", MAX_STEPS), help=steps_help)
    p.add_argument("--physics", action="append", default=[], metavar="KEY=VALUE",
                   help="override a SimConfig setting, e.g. --physics servo_force=40 (repeatable; stored with "
                        "the run)")


def add_ga_arguments(p: argparse.ArgumentParser, *, population: int, generations: int) -> None:
    """The GA's settings as flags; unset ones keep the paper's proportions (``GAConfig.scaled``)."""
    g = p.add_argument_group("genetic algorithm")
    g.add_argument("--population", type=positive, help=f"population (default {population})")
    g.add_argument("--generations", type=non_negative, metavar="G",
                   help=f"generations after the initial one (default {generations}); with --resume, "
                        "raises the last generation of every run to G (exact: the longer run is the same run)")
    g.add_argument("--elites", type=positive, help="survivors per generation (default half the population)")
    g.add_argument("--crossover-pairs", type=non_negative, metavar="N", help="one-point crossings per generation "
                   "(default 38/300 of the population, at most half the non-elites); mutants fill the rest")
    g.add_argument("--tournament", type=positive, help="tournament size (default 3)")
    g.add_argument("--mutations", type=positive_float, metavar="MEAN",
                   help="mean point mutations per mutant (default 5, at most the genome length); a mutant that "
                        "draws none gets one, so the realised mean is MEAN + (1 - MEAN/n)^n on n loci: 5.006 for "
                        "5 on 63 loci, 1.36 for 1")
    add_physics_arguments(g)
    p.set_defaults(default_generations=generations, default_population=population)


def _physics_value(key: str, text: str, default: Any) -> Any:
    if key in _OPTIONAL:  # None leaves pybullet's own value
        if text.lower() == "none":
            return None
        try:
            return float(text)
        except ValueError:
            raise InputError(f"--physics {key}={text}: expected a number, or none for pybullet's own") from None
    if isinstance(default, bool):
        if text.lower() not in ("true", "false", "1", "0"):
            raise InputError(f"--physics {key}={text}: expected true or false")
        return text.lower() in ("true", "1")
    try:
        return type(default)(text)
    except ValueError:
        kind = {int: "whole number", float: "number"}.get(type(default), "word")
        raise InputError(f"--physics {key}={text}: expected a {kind}") from None


_OPTIONAL = ("solver_residual_threshold", "global_cfm")


def physics_overrides(args: argparse.Namespace) -> dict[str, Any]:
    """The settings ``--steps`` and each ``--physics KEY=VALUE`` ask for (only those)."""
    base = SimConfig.settings()
    over: dict[str, Any] = {} if args.steps is None else {"max_steps": args.steps}
    for item in args.physics:
        key, sep, text = item.partition("=")
        if not sep or key not in base:
            raise InputError(f"--physics {item!r}: expected KEY=VALUE with KEY one of {', '.join(sorted(base))}")
        over[key] = _physics_value(key, text, base[key])
        most = PHYSICS_MOST.get(key)
        if most is not None and over[key] > most:
            raise InputError(f"--physics {key}={text} is above the {most:,} allowed; pass at most {most:,}")
    return over


def sim_config_of(args: argparse.Namespace) -> SimConfig:
    """The physics of the flags: defaults, ``--steps``, then each ``--physics KEY=VALUE``."""
    try:
        return SimConfig(**(SimConfig.settings() | physics_overrides(args)))
    except InputError:
        raise  # already names its --physics item
    except ValueError as exc:
        raise InputError(f"--physics: {exc}") from None


def ga_of(args: argparse.Namespace) -> GAConfig:
    """The GA config of the flags of :func:`add_ga_arguments`."""
    over: dict[str, Any] = {"generations": args.default_generations if args.generations is None else args.generations}
    for flag, name in (("elites", "elites"), ("crossover_pairs", "crossover_pairs"), ("tournament", "tournament"),
                       ("mutations", "mutations_mean")):
        if getattr(args, flag) is not None:
            over[name] = getattr(args, flag)
    try:
        ga = GAConfig.scaled(args.population or args.default_population, **over)
        if args.tournament is not None and ga.tournament > ga.elites:  # the default 3 stands at any population
            raise InputError(f"--tournament {ga.tournament} is above the {ga.elites} elites a tournament draws "
                             f"among (population {ga.population}); expected at most {ga.elites}")
        return ga
    except InputError:
        raise
    except ValueError as exc:  # name the flags, not the fields
        text = str(exc)
        field, _, rest = text.partition(" ")
        flags = {"crossover_pairs": "--crossover-pairs", "mutations_mean": "--mutations", "elites": "--elites",
                 "generations": "--generations", "tournament": "--tournament", "population": "--population"}
        raise InputError(f"{flags.get(field, field)} {rest}") from None


def biped_of(args: argparse.Namespace, number: int) -> Any:
    """The run set's problem under ``--steps`` and each ``--physics KEY=VALUE``."""
    return make_problem(number, sim_config_of(args))


def synthetic_of(args: argparse.Namespace) -> Any:
    """The problem ``--problem NAME[:ARGS]`` names (physics flags do not apply to it)."""
    if args.steps is not None or args.physics:
        raise InputError("--steps and --physics set the biped's physics; they do not apply to --problem")
    name, kwargs = args.problem
    return problem_of_spec(name, kwargs)


def int_list(what: str, minimum: int, example: str, *, maximum: int = 10**9) -> Callable[[str], tuple[int, ...]]:
    """An argument type for comma-separated integers, each at least ``minimum``, repeats dropped in order.

    Args:
        what: What the numbers are, for the message (``start counts``).
        minimum: The smallest allowed.
        example: A valid value, for the message.
        maximum: The largest allowed (the bound is in the message).
    """
    def parse(value: str) -> tuple[int, ...]:
        try:
            numbers = tuple(int(v) for v in value.split(","))
        except ValueError:
            numbers = ()
        if not numbers or min(numbers) < minimum:
            raise argparse.ArgumentTypeError(f"{value!r}: expected {what}, each at least {minimum}, e.g. {example}")
        if max(numbers) > maximum:
            raise argparse.ArgumentTypeError(f"{value!r}: {max(numbers):,} is above the {maximum:,} {what} allowed")
        return tuple(dict.fromkeys(numbers))

    return parse


start_counts = int_list("start counts of the biped's landscapes", 1, "1,5", maximum=1000)
"""``1,5`` -> (1, 5): 1 is the single start, K > 1 the biped smoothed over K starts."""


def progress(total: int | None, desc: str, unit: str = "eval", *, initial: int = 0) -> tqdm:
    """A progress bar that disappears when done (``initial``: units done before, outside its rate)."""
    return progress_bar(total, desc, unit, leave=False, initial=initial)


def print_json(data: Any) -> None:
    """Prints indented JSON (no NaN)."""
    print(json.dumps(data, indent=2, allow_nan=False))


def command_line() -> str:
    """The command line as typed, for a report to record."""
    return "landscape " + " ".join(shlex.quote(a) for a in sys.argv[1:])


def write_trajectory(path: Path, trajectory: np.ndarray | None) -> None:
    """Writes a centre-of-mass path as CSV (exact floats).

    Raises:
        InputError: If the problem has no path, or the file cannot be written.
    """
    if trajectory is None:
        raise InputError("this problem has no trajectory to write")
    try:
        with path.open("w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["step", "east_ul", "north_ul", "up_ul"])
            for i, (x, y, z) in enumerate(trajectory):
                w.writerow([i, repr(float(x)), repr(float(y)), repr(float(z))])
    except OSError as exc:
        raise InputError(f"cannot write trajectory to {str(path)!r}: {exc.strerror}") from None


def check_stores(paths: Sequence[str], *, run_set: int | None = None) -> None:
    """Every store opens as ours, reads whole, and none is given twice (by any path), before any work starts.

    Args:
        paths: The stores.
        run_set: A ``--run-set`` filter, which must match a run of at least one store.

    Raises:
        InputError: Naming the store that is not ours or cannot be read, the store given twice, or the
            filter that matches nothing.
    """
    from analyses.selection import check_run_set

    for i, p in enumerate(paths):
        try:
            with Lineage(p) as lin:  # opened as a reader: no -wal or -shm left
                lin.check_readable()
        except (sqlite3.Error, pd.errors.DatabaseError) as exc:
            raise InputError(f"{p} cannot be read as a lineage store ({str(exc).splitlines()[-1]}); restore it "
                             "from a backup (landscape backup) or evolve it again") from None
        for q in paths[:i]:
            if os.path.samefile(p, q):
                raise InputError(f"{q} and {p} are the same store; give each store once")
    check_run_set(paths, run_set)
    read_stores(paths)  # a report's summary.json names them


def check_output(path: str | Path, *, directory: bool, flag: str = "--out") -> None:
    """An output path can be written: refused before any work, not after it.

    Raises:
        InputError: If a directory is asked for where a file is (or the reverse), the folder to write
            into does not exist or is under a file, or it is read-only.
    """
    p = Path(path)
    if "\0" in str(p):
        raise InputError(f"cannot write {str(p)!r} ({flag}): a path cannot hold NUL; pass another {flag}")
    if directory and p.exists() and not p.is_dir():
        raise InputError(f"cannot write the report into {p}: it is a file; pass another {flag}")
    if not directory and p.is_dir():
        raise InputError(f"cannot write {p} ({flag}): it is a directory; pass a file name")
    if not directory and not p.parent.is_dir():
        raise InputError(f"cannot write {p} ({flag}): its directory {p.parent} does not exist; create it or pass "
                         f"another {flag}")
    there = p if directory else p.parent
    while not there.exists() and there != there.parent:
        there = there.parent
    if not there.is_dir():
        raise InputError(f"cannot write {p} ({flag}): {there} is a file, not a folder; pass another {flag}")
    if not os.access(there, os.W_OK | os.X_OK) or (p.exists() and not os.access(p, os.W_OK)):
        raise InputError(f"cannot write {p} ({flag}): {there if not p.exists() else p} is read-only; make it "
                         f"writable or pass another {flag}")


def check_cache(path: str | None) -> None:
    """A ``--cache`` file can be used: its folder exists, and an existing file is an evaluation cache.

    Checked before any work, so a bad cache leaves nothing behind (no folder, no report half made).

    Raises:
        InputError: If it cannot be written or is some other file.
    """
    if path is None:
        return
    check_output(path, directory=False, flag="--cache")
    if Path(path).exists() and Path(path).stat().st_size > 0:
        from evolve.cache import EvaluationCache

        EvaluationCache(path).close()


def add_cache_argument(p: argparse.ArgumentParser) -> None:
    """``--cache FILE``: the evaluation cache of every command that evaluates (default: in memory)."""
    p.add_argument("--cache", metavar="FILE", help="evaluation cache file: run the same command again (after a kill, "
                   "say) and nothing already simulated is simulated again (default: in memory)")
