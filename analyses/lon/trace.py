"""The sampled trace of a local optima network, in the format the LON and STN codes share.

A trace is one row per transition of a basin-hopping run: ``run, fitness1, node1, fitness2,
node2``: from the local optimum ``node1`` (fitness ``fitness1``) the perturbation and the local
search that followed reached ``node2``. Ochoa's R scripts and lonkit read the same five columns
(whitespace-separated, no header); we write CSV with a header and read either, so traces from
other tools can be analysed here and ours elsewhere. Node names are opaque strings (a rounded
genome, a hash); fitness is a number.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from landscape.errors import InputError

COLUMNS = ("run", "fitness1", "node1", "fitness2", "node2")


@dataclass(frozen=True)
class Trace:
    """Transitions between local optima.

    Attributes:
        rows: A DataFrame with :data:`COLUMNS`, in the order they happened within each run.
    """

    rows: pd.DataFrame

    def __post_init__(self) -> None:
        if list(self.rows.columns) != list(COLUMNS):
            raise InputError(f"a trace has the columns {', '.join(COLUMNS)}; got {', '.join(self.rows.columns)}")

    @classmethod
    def from_rows(cls, rows: list[tuple[int, float, str, float, str]]) -> Trace:
        """A trace from ``(run, fitness1, node1, fitness2, node2)`` tuples."""
        frame = pd.DataFrame(rows, columns=list(COLUMNS))
        return cls(frame.astype({"run": int, "fitness1": float, "node1": str, "fitness2": float, "node2": str}))

    def __len__(self) -> int:
        return len(self.rows)

    @property
    def runs(self) -> list[int]:
        """The runs, in order."""
        return sorted(int(r) for r in self.rows["run"].unique())

    def run_best(self, *, maximize: bool = True) -> dict[int, float]:
        """Each run's best fitness over its rows (both columns): what the run reached.

        Ochoa's scripts count a run a success when any of its rows reaches the best; this is that
        run's best, whether or not its trace logs only accepted moves.
        """
        both = pd.concat([self.rows[["run", "fitness1"]].set_axis(["run", "f"], axis=1),
                          self.rows[["run", "fitness2"]].set_axis(["run", "f"], axis=1)])
        best = both.groupby("run")["f"].max() if maximize else both.groupby("run")["f"].min()
        return {int(r): float(f) for r, f in best.items()}

    def run_final(self) -> dict[int, float]:
        """Each run's last ``fitness2``: where it ended, as lonkit scores a run (its ``final_run_values``)."""
        last = self.rows.groupby("run", sort=True).tail(1)
        return {int(r): float(f) for r, f in zip(last["run"], last["fitness2"], strict=True)}

    def write(self, path: str | Path) -> Path:
        """Writes the trace as CSV with a header (exact floats: ``repr`` round-trips)."""
        p = Path(path)
        with p.open("w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(COLUMNS)
            for run, f1, n1, f2, n2 in self.rows.itertuples(index=False):
                w.writerow([int(run), repr(float(f1)), n1, repr(float(f2)), n2])
        return p


_ROLES = {  # header names of each column: ours, lonkit's, the LON scripts', the STN scripts'
    "run": {"run"},
    "fitness1": {"fitness1", "fit1", "fitness_1", "fit_1"},
    "node1": {"node1", "solution1", "node_1", "solution_1"},
    "fitness2": {"fitness2", "fit2", "fitness_2", "fit_2"},
    "node2": {"node2", "solution2", "node_2", "solution_2"},
}


def _parse(lines: list[tuple[int, list[str]]], source: str) -> Trace:
    rows = []
    for number, fields in lines:
        if len(fields) != 5:
            raise InputError(f"{source} line {number}: expected 5 fields (run, fitness1, node1, fitness2, node2), "
                             f"got {len(fields)}")
        try:
            run, f1, f2 = int(fields[0]), float(fields[1]), float(fields[3])
        except ValueError:
            raise InputError(f"{source} line {number}: run must be an integer and both fitnesses numbers; got "
                             f"{' '.join(fields)!r}") from None
        if not (np.isfinite(f1) and np.isfinite(f2)):
            raise InputError(f"{source} line {number}: a fitness is not finite")
        rows.append((run, f1, fields[2], f2, fields[4]))
    if not rows:
        raise InputError(f"{source}: no transition in the trace")
    return Trace.from_rows(rows)


def _number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _header_order(fields: list[str]) -> list[int] | None:
    """The column order a header gives, or None if the line is data.

    A header is a first line of five fields none of which is a number (a data line has at least
    its run and fitnesses as numbers). Known names (ours, lonkit's ``fit1``/``fit2``, the STN
    scripts' ``Fitness1``/``Solution1``) are matched whatever their order; unknown names are taken
    in the shared order.
    """
    if len(fields) != 5 or any(_number(f) for f in fields):
        return None
    named = [next((role for role, names in _ROLES.items() if f.lower() in names), None) for f in fields]
    if sorted(filter(None, named)) == sorted(_ROLES) :
        return [named.index(role) for role in _ROLES]
    return list(range(5))


def read_trace(path: str | Path) -> Trace:
    """Reads a trace: our CSV (with its header) or the R scripts' whitespace-separated columns.

    A header, if any, is recognised by :func:`_header_order`; its named columns may come in any
    order. Line numbers in errors are those of the file.

    Raises:
        InputError: If the file is missing, or a line is not five fields of the right types.
    """
    p = Path(path)
    try:
        text = p.read_text()
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(f"{p}: cannot read the trace ({e.__class__.__name__}); pass a trace file") from None
    raw = [(number, line) for number, line in enumerate(text.splitlines(), start=1) if line.strip()]
    if raw and "," in raw[0][1]:
        lines = [(number, [f.strip() for f in next(csv.reader([line]))]) for number, line in raw]
    else:
        lines = [(number, line.split()) for number, line in raw]
    order = _header_order(lines[0][1]) if lines else None
    if order is not None:
        lines = [(number, [fields[i] for i in order] if len(fields) == 5 else fields) for number, fields in lines[1:]]
    return _parse(lines, str(p))
