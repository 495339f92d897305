"""A command's settings from its flags: one frozen dataclass, whose fields' defaults are the flags' defaults.

A flag of a setting is declared with :func:`add_setting`: its help shows the dataclass field's
default, and argparse keeps ``None`` for a flag not given, so a command can refuse a flag that does
not apply (``--share`` on a random walk) and :func:`settings_of` fills the rest from the dataclass.
The default lives in one place, the field.
"""

from __future__ import annotations

import argparse
from dataclasses import MISSING, fields
from typing import Any, TypeVar

T = TypeVar("T")


def default(cls: type, name: str) -> Any:
    """The default of field ``name`` of the dataclass ``cls``."""
    field = next(f for f in fields(cls) if f.name == name)
    if field.default is not MISSING:
        return field.default
    if field.default_factory is not MISSING:
        return field.default_factory()
    raise KeyError(f"{cls.__name__}.{name} has no default")


def add_setting(p: Any, flag: str, cls: type, *, help: str, name: str | None = None, **kwargs: Any) -> None:
    """A flag for field ``name`` (from the flag: ``--crossover-pairs`` -> ``crossover_pairs``) of ``cls``.

    ``help`` may hold ``{default}``, filled with the field's default.
    """
    name = name or flag.removeprefix("--").replace("-", "_")
    p.add_argument(flag, dest=name, default=None, help=help.format(default=default(cls, name)), **kwargs)


def settings_of(cls: type[T], args: argparse.Namespace, **more: Any) -> T:
    """The settings the flags ask for: each field given, the dataclass's defaults for the rest, and ``more``."""
    given = {f.name: getattr(args, f.name) for f in fields(cls)  # type: ignore[arg-type]
             if getattr(args, f.name, None) is not None}
    return cls(**(given | more))


def add_dry_run(p: argparse.ArgumentParser) -> None:
    """``--dry-run``: print the plan and stop."""
    p.add_argument("--dry-run", action="store_true", help="print the plan (evaluations, time, warnings) and stop")


def print_plan(plan: Any) -> None:
    """The plan's lines on stderr (stdout and ``--json`` stay clean); nothing for no work."""
    import sys

    from analyses.budget.plan import render

    if plan is not None and (plan.evaluations or plan.warnings):
        for line in render(plan):
            print(line, file=sys.stderr)
