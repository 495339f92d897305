"""Bounds on what a user asks for: one source of the numbers, for the command line and the study file.

The command line (``analyses.cli.bounds``, ``--problem NAME:ARGS``) and a study file
(:mod:`evolve.study_file`) refuse the same values with the same bounds, before any work: a bound
here is what memory or time holds, not a taste. :func:`problem_args_fault` checks a synthetic
problem's arguments against its factory's defaults (which keys it takes, of what type, in what range).
"""

from __future__ import annotations

import json
import math
from typing import Any

MAX_SEED = 2**63 - 1
"""The largest seed (an SQLite INTEGER, and what every seed of a store or report is kept as)."""

MAX_STEPS = 1_000_000
"""The most simulation steps an evaluation may run (the paper's 2000 is the default; 500 s of the biped's time)."""

MAX_STARTS = 1000
"""The most leaned starts a genome is scored over (``starts = K``: K times the cost)."""

MAX_LOCI = 1000
"""The most loci a synthetic problem gets (the biped has 60 to 68; 1000 keeps a store's genomes and a walk's
rows within memory)."""

MAX_COUNT = 10_000
"""The most of any other count a factory takes (bumps, funnels, terms, optima a locus)."""

MAX_POPULATION = 100_000
"""The most individuals a generation of a study holds (about 4 kB each a generation: 400 MB)."""

MAX_GENERATIONS = 100_000
"""The most generations a study's run evolves."""

MAX_LABEL = 64
"""The longest name a study's set may have (it is part of every file name of its runs)."""

PHYSICS_MOST = {"max_steps": MAX_STEPS, "starts": MAX_STARTS}
"""The physics settings (``SimConfig``) with an upper bound beyond their own checks, and the bound."""

FLAT_FACTORIES = ("bypass", "bypass_family", "rugged", "multilinear", "funnels")
"""The registered problems whose arguments are flat JSON values, checked by :func:`problem_args_fault`."""

_LEAST = {("multilinear", "order"): 2, ("rugged", "k"): 1, ("funnels", "funnels"): 1, ("funnels", "bumps"): 0}
"""Smallest values a factory needs that its own checks leave to numpy (``order=0``: numpy's "low >= high")."""


def defaults(name: str) -> dict[str, Any]:
    """The factory's arguments and their defaults: the ``args`` of the problem it builds with none."""
    from landscape.registry import rebuild

    return dict(rebuild({"factory": name, "args": {}}).describe().get("args", {}))


def spec(name: str, args: dict[str, Any]) -> str:
    """``NAME:KEY=VALUE,...``, as the command line writes a problem."""
    return f"{name}:" + ",".join(f"{k}={json.dumps(v)}" for k, v in args.items())


def usage(name: str, known: dict[str, Any]) -> str:
    """Which keys a factory takes, and their defaults (the remedy of every refusal)."""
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


def problem_args_fault(name: str, args: dict[str, Any]) -> str | None:
    """What is wrong with a flat factory's arguments (a key it does not take, a type, a bound), or ``None``.

    Only built-in factories are built here (for their defaults): nothing of a user's is imported.
    """
    known = defaults(name)
    given = spec(name, args)
    for key, value in args.items():
        if key not in known:
            return f"{given}: {name} has no argument {key!r}; {usage(name, known)}"
        wrong = _expect(key, value, known[key])
        if wrong is not None:
            return f"{given}: {key}={json.dumps(value)} is not {wrong}; {usage(name, known)}"
        if isinstance(value, int) and not isinstance(value, bool):
            least = _LEAST.get((name, key), 0)
            most = MAX_SEED if key == "seed" else MAX_LOCI if key.startswith("n_") else MAX_COUNT
            if not least <= value <= most:
                return f"{given}: {key}={value} is out of range; expected {least} to {most:,}"
    loci = {k: v for k, v in (known | args).items() if k.startswith("n_") and isinstance(v, int)}
    if sum(loci.values()) > MAX_LOCI:
        return (f"{given}: {' + '.join(f'{k}={v}' for k, v in loci.items())} is {sum(loci.values()):,} loci, "
                f"above the {MAX_LOCI:,} allowed; pass fewer")
    return None
