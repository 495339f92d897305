"""The checks of a study file's fields (:mod:`evolve.study_file`): each one line naming the field, before any run.

A study file is read, whole, before anything is evolved, so a fault in its last set stops nothing
half done. Every number meets the bound the command line's flag has (:mod:`landscape.bounds`, one
source of both); a set's label, part of every file name of its runs, can name no other folder; and
reading imports nothing of a user's: a problem over a registered function (``factory = "function"``)
is checked for its form here and built, importing its module, only when a run needs it.
"""

from __future__ import annotations

import importlib.util
import json
import math
import re
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from evolve.config import GAConfig
from landscape.biped.config import SimConfig
from landscape.bounds import (
    FLAT_FACTORIES,
    MAX_GENERATIONS,
    MAX_LABEL,
    MAX_POPULATION,
    MAX_SEED,
    PHYSICS_MOST,
    problem_args_fault,
)
from landscape.errors import InputError
from landscape.registry import installed_problems, is_import_path, registered_problems

MAX_RUNS = 10_000
"""The most runs a set holds."""



def fail(path: Path, where: str, what: str) -> InputError:
    """The one line of a fault: the file, the field, what is wrong and how to put it right."""
    return InputError(f"{path}: {where}: {what}")


_LABEL = re.compile(r"[A-Za-z0-9_-][A-Za-z0-9_.-]*")


def check_label(path: Path, label: str) -> None:
    """A set's label is part of its runs' file names: letters, digits, ``_``, ``-``, ``.``; no path in it."""
    if not (_LABEL.fullmatch(label) and ".." not in label and len(label) <= MAX_LABEL):
        raise fail(path, f"sets.{json.dumps(label)}", f"the label {json.dumps(label)} cannot name a file: expected "
                    f"1 to {MAX_LABEL} letters, digits, '_', '-' or '.', not starting with '.' and without '..' "
                    "or '/' (e.g. [sets.1t])")


def text(path: Path, where: str, value: Any, *, most: int, required: bool) -> str:
    """A string field: no NUL or newline, at most ``most`` characters."""
    if value is None and not required:
        return ""
    if not isinstance(value, str) or (required and not value):
        raise fail(path, where, f"{value!r}; expected a non-empty string" if value is not None else
                    "missing; give it as a string")
    if "\0" in value or "\n" in value or "\r" in value or len(value) > most:
        raise fail(path, where, f"{value[:40]!r}{'...' if len(value) > 40 else ''}; expected one line of at most "
                    f"{most:,} characters, without NUL")
    return value


def _whole(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _number(value: Any) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)


def _typed(path: Path, where: str, value: Any, default: Any, optional: bool = False) -> None:
    """A setting has the type of its default (a whole number where a count goes, true/false, a word)."""
    if isinstance(default, bool):
        ok, want = isinstance(value, bool), "true or false"
    elif isinstance(default, int):
        ok, want = _whole(value), "a whole number"
    elif isinstance(default, float) or optional:
        ok, want = _number(value), "a finite number"
    elif isinstance(default, str):
        ok, want = isinstance(value, str), "a word in quotes"
    else:
        ok, want = True, ""
    if not ok:
        raise fail(path, where, f"{value!r} is not {want}")


def ga_of(path: Path, protocol: dict[str, Any]) -> GAConfig:
    """The protocol, every key of the type and within the bounds the command line's flags have."""
    defaults = GAConfig().to_dict()
    for key, value in protocol.items():
        _typed(path, f"protocol.{key}", value, defaults[key])
    for key, least, most in (("population", 4, MAX_POPULATION), ("generations", 0, MAX_GENERATIONS)):
        if key in protocol and not least <= protocol[key] <= most:
            raise fail(path, f"protocol.{key}", f"{protocol[key]:,} is out of range; expected {least} to {most:,}, "
                       "the most a study runs")
    population = protocol.pop("population", 300)
    try:
        ga = GAConfig.scaled(population, **protocol)
    except (TypeError, ValueError) as exc:
        field = str(exc).partition(" ")[0]
        raise fail(path, f"protocol.{field}" if field in defaults else "protocol", str(exc)) from None
    if ga.tournament > ga.elites:  # as --tournament: a tournament draws among the elites
        raise fail(path, "protocol.tournament", f"{ga.tournament} is above the {ga.elites} elites a tournament "
                    f"draws among (population {ga.population}); expected at most {ga.elites}")
    return ga


def physics_of(path: Path, physics: dict[str, Any]) -> SimConfig:
    """The physics, every key of its default's type and within the command line's bounds."""
    defaults = SimConfig.settings()
    for key, value in physics.items():
        _typed(path, f"physics.{key}", value, defaults[key], optional=defaults[key] is None)
        most = PHYSICS_MOST.get(key)
        if most is not None and value > most:
            raise fail(path, f"physics.{key}", f"{value:,} is above the {most:,} allowed (the command line's "
                       "bound too)")
    try:
        return SimConfig(**{**defaults, **physics})
    except (TypeError, ValueError) as exc:
        field = str(exc).partition(" ")[0]
        raise fail(path, f"physics.{field}" if field in defaults else "physics", str(exc)) from None


def seeds_of(path: Path, where: str, value: Any) -> tuple[int, ...]:
    """``"1-30"``, ``"1-10,15"`` or a list of whole numbers."""
    items: list[int] = []
    if isinstance(value, str):
        for part in filter(None, (p.strip() for p in value.split(","))):
            low, sep, high = part.partition("-")
            try:
                a, b = (int(low), int(high)) if sep else (int(part), int(part))
            except ValueError:
                raise fail(path, where, f"{part!r} is not a seed or a range like 1001-1030") from None
            if b < a:
                raise fail(path, where, f"range {part!r} runs backwards; write it low-high")
            if b - a >= MAX_RUNS:
                raise fail(path, where, f"range {part!r} holds {b - a + 1} seeds; at most {MAX_RUNS} a set")
            items += range(a, b + 1)
    elif isinstance(value, list) and all(isinstance(v, int) and not isinstance(v, bool) for v in value):
        items = list(value)
    else:
        raise fail(path, where, "expected a list of whole numbers or a string like \"1001-1030\"")
    if not items:
        raise fail(path, where, "no seeds; give at least one")
    bad = [s for s in items if not 0 <= s <= MAX_SEED]
    if bad:
        raise fail(path, where, f"seed {bad[0]} is out of range; expected 0 to 2**63 - 1")
    if len(items) > MAX_RUNS:
        raise fail(path, where, f"{len(items)} seeds; at most {MAX_RUNS} a set")
    return tuple(items)


def table(path: Path, where: str, value: Any, known: set[str]) -> Mapping[str, Any]:
    """A TOML table of known keys only."""
    if not isinstance(value, dict):
        raise fail(path, where, "expected a table")
    unknown = sorted(set(value) - known)
    if unknown:
        raise fail(path, f"{where}.{unknown[0]}" if where else unknown[0],
                    f"unknown key; expected one of {', '.join(sorted(known))}")
    return value




def user_modules(description: Any) -> tuple[str, ...]:
    """The modules of a user's that building a problem would import (its registered functions'), in order."""
    found: list[str] = []
    if isinstance(description, Mapping):
        args = description.get("args")
        if description.get("factory") == "function" and isinstance(args, Mapping):
            key = args.get("function")
            if isinstance(key, str):
                found.append(key.partition(":")[0])
        if is_import_path(description.get("factory")):  # module:factory, a problem from outside the tree
            found.append(str(description["factory"]).partition(":")[0])
        elif isinstance(description.get("factory"), str) and description["factory"] not in registered_problems() \
                and description["factory"] in installed_problems():  # an installed package's entry point
            found.append(installed_problems()[description["factory"]].value.partition(":")[0])
        for value in description.values():
            found += [m for m in user_modules(value) if m not in found]
    elif isinstance(description, list):
        for value in description:
            found += [m for m in user_modules(value) if m not in found]
    return tuple(dict.fromkeys(found))


_FUNCTION_KEY = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*:[A-Za-z_][A-Za-z0-9_.]*")


def problem_of(path: Path, where: str, value: Any) -> tuple[dict[str, Any], Any]:
    """A set's ``problem``: the description, and the problem built (``None`` where it names a user's function).

    Built-in factories are built here (nothing of a user's runs); a problem over a registered
    function is only checked for its form, its module imported when a run needs it.
    """
    from landscape.registry import rebuild

    if not (isinstance(value, dict) and isinstance(value.get("factory"), str)
            and isinstance(value.get("args", {}), dict) and set(value) <= {"factory", "args"}):
        raise fail(path, where, "expected {factory = \"NAME\", args = {...}}")
    description = {"factory": value["factory"], "args": dict(value.get("args", {}))}
    name, args = description["factory"], description["args"]
    if is_import_path(name):
        if not _FUNCTION_KEY.fullmatch(name):
            raise fail(path, f"{where}.factory", f"{name!r}; expected a factory as \"module:name\"")
    elif name not in registered_problems() and name not in installed_problems():
        raise fail(path, f"{where}.factory", f"{name!r} is not a registered problem; expected one of "
                   f"{', '.join(registered_problems())}, or \"module:factory\" for your own")
    modules = user_modules(description)
    if modules:
        for d in _functions(description):
            key = d["args"].get("function")
            if not (isinstance(key, str) and _FUNCTION_KEY.fullmatch(key)):
                raise fail(path, f"{where}.args.function", f"{key!r}; expected a registered function as "
                           "\"module:name\"")
        for module in modules:
            top = module.partition(".")[0]
            if not top or importlib.util.find_spec(top) is None:  # found, not imported: none of its code runs
                raise fail(path, where, f"module {module!r} is not found (on sys.path or PYTHONPATH); install it or "
                           "add its folder to PYTHONPATH")
        return description, None
    if name in FLAT_FACTORIES:
        fault = problem_args_fault(name, args)
        if fault is not None:
            raise fail(path, where, fault)
    if name == "biped" and isinstance(args.get("config"), dict):
        physics_of(path, f"{where}.args.config", dict(args["config"]))
    try:
        return description, rebuild(description)
    except (InputError, TypeError, ValueError, ArithmeticError, KeyError) as exc:
        raise fail(path, where, str(exc)) from None


def _functions(description: Any) -> list[dict[str, Any]]:
    """Every ``function`` description inside a description."""
    if isinstance(description, Mapping):
        mine = [dict(description)] if description.get("factory") == "function" and isinstance(
            description.get("args"), Mapping) else []
        return mine + [d for v in description.values() for d in _functions(v)]
    if isinstance(description, list):
        return [d for v in description for d in _functions(v)]
    return []
