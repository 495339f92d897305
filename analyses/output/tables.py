"""Tables every analysis writes: CSV with exact floats, and how a group of runs is named and ordered."""

from __future__ import annotations

import csv
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from analyses.output.groups import Group, group_of
from landscape.errors import InputError


def _cell(x: Any) -> Any:
    """A CSV cell: floats (numpy's too) by ``repr`` of the Python float, numpy integers as ints."""
    if isinstance(x, (float, np.floating)):
        return repr(float(x))
    return int(x) if isinstance(x, np.integer) else x


def write_csv(path: str | Path, columns: Sequence[str], rows: Iterable[Sequence[Any]]) -> Path:
    """Writes a CSV table, floats by ``repr`` so that they read back to the same bits.

    Raises:
        InputError: If the file cannot be written; the message says why.
    """
    p = Path(path)
    try:
        with p.open("w", newline="") as f:
            w = csv.writer(f)
            w.writerow(columns)
            for row in rows:
                w.writerow([_cell(x) for x in row])
    except OSError as exc:
        raise InputError(f"cannot write {p}: {exc.strerror}") from None
    return p


def group_order(group: int | str | Group) -> tuple[int, int | str]:
    """Sort key of run groups: the biped's run sets in number order, then other problems by name."""
    return group_of(group).order


def group_name(group: int | str | Group) -> str:
    """``run set 2`` for a biped run set, ``problem bypass-2c1m`` for any other problem."""
    return group_of(group).name


def incomplete_text(store: str | Path, run: int, status: str, generation: int) -> str:
    """One sentence on a run that has not completed, with what to do about it."""
    resume = f"continue it with: landscape evolve --db {store} --resume"
    if generation < 0 and status != "running":
        return f"run {run} of {store} has not started (no generation evaluated yet); {resume}"
    if status == "interrupted":
        return (f"run {run} of {store} was interrupted after generation {generation} (no process holds its lock); "
                f"{resume}")
    if status == "running":
        return f"run {run} of {store} is being written now (generation {generation} so far)"
    return f"run {run} of {store} was stopped after generation {generation}; {resume}"


def plural(n: int, one: str, many: str | None = None) -> str:
    """``1 run``, ``2 runs``: a count with its noun in the right number (``many`` for irregular ones)."""
    return f"{n} {one if n == 1 else many or one + 's'}"


def runs_text(n: int) -> str:
    """``1 run``, ``4 runs``."""
    return plural(n, "run")
