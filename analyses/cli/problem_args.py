"""The arguments of ``--problem NAME:KEY=VALUE,...``, checked against the factory before anything is built.

A factory's own defaults (what ``describe()`` gives when it is built with none) say which keys it
takes and of what type, so a wrong key, a text where a number goes (``n_control=abc``), a boolean
where a count goes (``n_control=true``), a number where settings go (``bypass:bypass=3``) or a
count beyond what memory holds (``n_control=1000000000``) is refused in one line that names the key,
what it expects and the factory's defaults. What the factory itself refuses is said with the same
line's remedy. The checks and their bounds are :mod:`landscape.bounds`'s, which a study file's
problems meet too.
"""

from __future__ import annotations

import argparse
from typing import Any

from landscape.bounds import MAX_COUNT, MAX_LOCI, MAX_SEED, defaults, problem_args_fault, spec, usage
from landscape.errors import InputError
from landscape.registry import rebuild

__all__ = ["MAX_COUNT", "MAX_LOCI", "MAX_SEED", "build_problem", "check_problem_args", "defaults"]


def check_problem_args(name: str, args: dict[str, Any]) -> None:
    """Refuses an argument the factory does not take, of the wrong type, or beyond a bound.

    Raises:
        argparse.ArgumentTypeError: One line naming the key, what it expects and the defaults.
    """
    fault = problem_args_fault(name, args)
    if fault is not None:
        raise argparse.ArgumentTypeError(fault)


def build_problem(name: str, args: dict[str, Any]) -> Any:
    """The problem of ``--problem NAME:ARGS``; what the factory refuses becomes one line with its remedy.

    Raises:
        InputError: Naming the arguments and the factory's defaults.
    """
    check_problem_args(name, args)
    try:
        return rebuild({"factory": name, "args": args})
    except (InputError, ValueError, TypeError, ArithmeticError) as exc:
        raise InputError(f"--problem {spec(name, args)}: {exc}; {usage(name, defaults(name))}") from None
