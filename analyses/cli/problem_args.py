"""The arguments of ``--problem NAME:KEY=VALUE,...``, checked against the factory before anything is built.

A factory's own defaults (what ``describe()`` gives when it is built with none) say which keys it
takes and of what type, so a wrong key, a text where a number goes (``n_control=abc``), a boolean
where a count goes (``n_control=true``), a number where settings go (``bypass:bypass=3``) or a
count beyond what memory holds (``n_control=1000000000``) is refused in one line that names the key,
what it expects and the factory's defaults. What the factory itself refuses is said with the same
line's remedy.
"""

from __future__ import annotations

import argparse
import json
import math
from typing import Any

from landscape.errors import InputError
from landscape.registry import rebuild

MAX_LOCI = 1000
"""The most loci a synthetic problem gets from the command line (the biped has 60 to 68; 1000 keeps a
store's genomes and a walk's rows within memory)."""

MAX_COUNT = 10_000
"""The most of any other count a factory takes (bumps, funnels, terms, optima a locus)."""

MAX_SEED = 2**63 - 1

_LEAST = {("multilinear", "order"): 2, ("rugged", "k"): 1, ("funnels", "funnels"): 1, ("funnels", "bumps"): 0}
"""Smallest values a factory needs that its own checks leave to numpy (``order=0``: numpy's "low >= high")."""


def defaults(name: str) -> dict[str, Any]:
    """The factory's arguments and their defaults: the ``args`` of the problem it builds with none."""
    return dict(rebuild({"factory": name, "args": {}}).describe().get("args", {}))


def _spec(name: str, args: dict[str, Any]) -> str:
    return f"{name}:" + ",".join(f"{k}={json.dumps(v)}" for k, v in args.items())


def _usage(name: str, known: dict[str, Any]) -> str:
    flat = ",".join(f"{k}={v}" for k, v in known.items() if not isinstance(v, dict))
    return f"{name} takes {', '.join(known)} (defaults {flat})"


def _expect(key: str, value: Any, default: Any) -> str | None:
    """What is wrong with ``value`` for a key whose default is ``default``, or ``None``."""
    if isinstance(default, bool):
        return None if isinstance(value, bool) else "true or false"
    if isinstance(default, int):
        return None if isinstance(value, int) and not isinstance(value, bool) else "a whole number"
    if isinstance(default, float):
        ok = isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)
        return None if ok else "a finite number"
    if isinstance(default, str):
        return None if isinstance(value, str) else "a word"
    if isinstance(default, dict):
        if not isinstance(value, dict):
            return f"a JSON object of its settings, e.g. {key}={{\"{next(iter(default), 'x')}\":...}}"
        unknown = sorted(set(value) - set(default))
        return None if not unknown else f"settings among {', '.join(default)} (not {', '.join(unknown)})"
    return None


def check_problem_args(name: str, args: dict[str, Any]) -> None:
    """Refuses an argument the factory does not take, of the wrong type, or beyond a bound.

    Raises:
        argparse.ArgumentTypeError: One line naming the key, what it expects and the defaults.
    """
    known = defaults(name)
    spec = _spec(name, args)
    for key, value in args.items():
        if key not in known:
            raise argparse.ArgumentTypeError(f"{spec}: {name} has no argument {key!r}; {_usage(name, known)}")
        wrong = _expect(key, value, known[key])
        if wrong is not None:
            raise argparse.ArgumentTypeError(f"{spec}: {key}={json.dumps(value)} is not {wrong}; "
                                             f"{_usage(name, known)}")
        if isinstance(value, int) and not isinstance(value, bool):
            least = _LEAST.get((name, key), 0)
            most = MAX_SEED if key == "seed" else MAX_LOCI if key.startswith("n_") else MAX_COUNT
            if not least <= value <= most:
                raise argparse.ArgumentTypeError(f"{spec}: {key}={value} is out of range; expected {least} to "
                                                 f"{most:,}")
    loci = {k: v for k, v in (known | args).items() if k.startswith("n_") and isinstance(v, int)}
    if sum(loci.values()) > MAX_LOCI:
        raise argparse.ArgumentTypeError(f"{spec}: {' + '.join(f'{k}={v}' for k, v in loci.items())} is "
                                         f"{sum(loci.values()):,} loci, above the {MAX_LOCI:,} allowed; pass fewer")


def build_problem(name: str, args: dict[str, Any]) -> Any:
    """The problem of ``--problem NAME:ARGS``; what the factory refuses becomes one line with its remedy.

    Raises:
        InputError: Naming the arguments and the factory's defaults.
    """
    check_problem_args(name, args)
    spec = _spec(name, args)
    try:
        return rebuild({"factory": name, "args": args})
    except (InputError, ValueError, TypeError, ArithmeticError) as exc:
        raise InputError(f"--problem {spec}: {exc}; {_usage(name, defaults(name))}") from None
