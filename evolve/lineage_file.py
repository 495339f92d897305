"""A lineage file from another EA, read and checked row by row: the schema ``landscape import`` takes.

One row per evaluated individual (``docs/import.md``), as JSON lines (``.jsonl``, ``.ndjson``),
CSV (``.csv``: lists space-separated) or Parquet (``.parquet``, with pyarrow installed):

=================  ========  =====================================================================
field              required  what it is
=================  ========  =====================================================================
id                 yes       unique in the file (a whole number or a word)
run                no        which run (default 0); runs are numbered 0, 1, ... in file order
generation         yes       the generation it was born in (0 = the initial population)
parents            no        its parents' ids, 0 to 2 of them (first: the parent it is knocked against)
operators          if bred   what made it, in order: ``mutation``, ``crossover``, or ``crossover mutation``
genome             yes       its genes, as many as the problem has, each in the locus's range
fitness            yes       a finite number, as the other EA measured it
populations        no        the generations whose population it was in (repeat one for a duplicate)
crossover_points   no        where the child switches parent (``[k]``: one point; ``[a, b]``: two)
mutated_loci       no        the loci mutation changed (default: those that differ)
=================  ========  =====================================================================

Every problem found is one line naming the row, the id and the field (:class:`LineageRowError`).
"""

from __future__ import annotations

import csv
import json
import math
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from landscape.errors import InputError
from landscape.genome import GenomeLayout

FORMATS = {".jsonl": "jsonl", ".ndjson": "jsonl", ".json": "jsonl", ".csv": "csv", ".parquet": "parquet"}
"""A lineage file's format, by its extension."""

FIELDS = ("id", "run", "generation", "parents", "operators", "genome", "fitness", "populations",
          "crossover_points", "mutated_loci")

OPERATORS = {(): "initial", ("mutation",): "mutation", ("crossover",): "crossover",
             ("crossover", "mutation"): "crossover"}
"""The operator sequences a store holds, and the origin each is stored under (crossover then mutation:
a crossover child whose mutations are logged beside it)."""

PARENTS = {"initial": 0, "mutation": 1, "crossover": 2}


class LineageRowError(InputError):
    """One bad row: ``FILE row N (id X): FIELD: what is wrong``."""


@dataclass(frozen=True)
class Row:
    """One individual as the file gives it, its fields checked one by one.

    Attributes:
        number: Its row in the file (1 = the first individual; a CSV's header is not counted).
        id: Its id in the file.
        run: Its run's label in the file.
        generation: Born in.
        parents: Its parents' ids.
        operators: What made it, in order.
        genome: Its genes.
        fitness: Its fitness.
        populations: The generations whose population it was in.
        crossover_points: Where a crossover child switches parent, if given.
        mutated_loci: The loci mutation changed, if given.
    """

    number: int
    id: Any
    run: Any
    generation: int
    parents: tuple[Any, ...]
    operators: tuple[str, ...]
    genome: np.ndarray
    fitness: float
    populations: tuple[int, ...]
    crossover_points: tuple[int, ...] | None
    mutated_loci: tuple[int, ...] | None

    @property
    def origin(self) -> str:
        """``initial``, ``mutation`` or ``crossover`` (crossover then mutation included)."""
        return OPERATORS[self.operators]


class _FieldError(Exception):
    def __init__(self, field: str, what: str) -> None:
        super().__init__(what)
        self.field = field


def format_of(path: Path, given: str | None = None) -> str:
    """The file's format: ``given``, or its extension's.

    Raises:
        InputError: For an extension none of the formats has.
    """
    if given is not None:
        return given
    fmt = FORMATS.get(path.suffix.lower())
    if fmt is None:
        raise InputError(f"{path}: cannot tell its format from {path.suffix or 'no extension'!r}; name it .jsonl, "
                         ".csv or .parquet, or pass --format")
    return fmt


def _records(path: Path, fmt: str) -> Iterator[dict[str, Any]]:
    """The file's rows as dicts (CSV cells as text; Parquet's lists as lists)."""
    if fmt == "jsonl":
        with path.open(encoding="utf-8") as f:
            for n, line in enumerate((x for x in f if x.strip()), start=1):
                try:
                    record = json.loads(line)
                except json.JSONDecodeError as exc:
                    raise LineageRowError(f"{path} row {n}: not a JSON object ({exc.msg}); one object a line") from None
                if not isinstance(record, dict):
                    raise LineageRowError(f"{path} row {n}: {type(record).__name__}, not a JSON object")
                yield record
    elif fmt == "csv":
        with path.open(newline="", encoding="utf-8") as f:
            reader = csv.DictReader(f)
            unknown = [c for c in reader.fieldnames or () if c not in FIELDS]
            if unknown:
                raise InputError(f"{path}: column {unknown[0]!r} is not a field of the schema ({', '.join(FIELDS)})")
            yield from ({k: v for k, v in r.items() if v not in (None, "")} for r in reader)
    elif fmt == "parquet":
        try:
            import pandas as pd

            frame = pd.read_parquet(path)
        except ImportError:
            raise InputError(f"{path}: reading Parquet needs pyarrow (pip install pyarrow); or export JSON lines "
                             "or CSV") from None
        for record in frame.to_dict(orient="records"):
            yield {k: (list(v) if isinstance(v, np.ndarray) else v) for k, v in record.items()
                   if v is not None and not (isinstance(v, float) and math.isnan(v) and k != "fitness")}
    else:
        raise InputError(f"--format {fmt!r}: expected jsonl, csv or parquet")


def _items(value: Any, field: str) -> list[Any]:
    if isinstance(value, str):  # CSV: space-separated; JSON text also taken
        text = value.strip()
        if text.startswith("["):
            try:
                value = json.loads(text)
            except json.JSONDecodeError:
                raise _FieldError(field, f"{value!r} is not a list") from None
        else:
            return text.split()
    if not isinstance(value, list | tuple):
        raise _FieldError(field, f"{value!r} is not a list")
    return list(value)


def _whole(value: Any, field: str, *, least: int = 0) -> int:
    if isinstance(value, bool):
        raise _FieldError(field, f"{value!r} is not a whole number")
    if isinstance(value, float) and value.is_integer():
        value = int(value)
    if isinstance(value, str):
        try:
            value = int(value)
        except ValueError:
            raise _FieldError(field, f"{value!r} is not a whole number") from None
    if not isinstance(value, int | np.integer) or value < least:
        raise _FieldError(field, f"{value!r} is not a whole number of {least} or more")
    return int(value)


def _number(value: Any, field: str) -> float:
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise _FieldError(field, f"{value!r} is not a number") from None
    if isinstance(value, bool) or not math.isfinite(x):
        raise _FieldError(field, f"{value!r} is not a finite number")
    return x


def _ident(value: Any, field: str) -> Any:
    if isinstance(value, bool) or value is None:
        raise _FieldError(field, f"{value!r} is not an id")
    if isinstance(value, float) and value.is_integer():
        return int(value)
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, str):
        return int(value) if value.lstrip("-").isdigit() else value
    if not isinstance(value, int):
        raise _FieldError(field, f"{value!r} is not an id (a whole number or a word)")
    return value


def _row(n: int, record: Mapping[str, Any], layout: GenomeLayout) -> Row:
    unknown = [k for k in record if k not in FIELDS]
    if unknown:
        raise _FieldError(unknown[0], f"not a field of the schema ({', '.join(FIELDS)})")
    for field in ("id", "generation", "genome", "fitness"):
        if field not in record:
            raise _FieldError(field, "missing")
    parents = tuple(_ident(p, "parents") for p in _items(record.get("parents", []), "parents"))
    operators = tuple(str(o) for o in _items(record.get("operators", []), "operators"))
    if operators not in OPERATORS:
        raise _FieldError("operators", f"{' '.join(operators)!r} is not one of: mutation, crossover, crossover "
                                       "mutation (or none for the initial population)")
    if len(parents) != PARENTS[OPERATORS[operators]]:
        want = PARENTS[OPERATORS[operators]]
        made = " ".join(operators) or "an initial individual"
        raise _FieldError("parents", f"{len(parents)} given; {made} has {want}")
    genome = np.array([_number(g, "genome") for g in _items(record["genome"], "genome")], dtype=np.float64)
    if len(genome) != len(layout):
        raise _FieldError("genome", f"{len(genome)} genes; the problem has {len(layout)}")
    try:
        layout.validate(genome)
    except ValueError as exc:
        raise _FieldError("genome", str(exc)) from None
    generation = _whole(record["generation"], "generation")
    populations = tuple(_whole(g, "populations") for g in _items(record.get("populations", []), "populations"))
    early = [g for g in populations if g < generation]
    if early:
        raise _FieldError("populations", f"generation {early[0]} is before it was born (generation {generation})")
    points = loci = None
    if "crossover_points" in record:
        points = tuple(_whole(p, "crossover_points", least=1) for p in _items(record["crossover_points"],
                                                                              "crossover_points"))
        if "crossover" not in operators or not points or list(points) != sorted(set(points)) or \
                points[-1] >= len(genome):
            raise _FieldError("crossover_points", f"{list(points)}: expected increasing loci in 1..{len(genome) - 1}, "
                                           "for a crossover child")
    if "mutated_loci" in record:
        loci = tuple(_whole(x, "mutated_loci") for x in _items(record["mutated_loci"], "mutated_loci"))
        if "mutation" not in operators or len(set(loci)) != len(loci) or any(x >= len(genome) for x in loci):
            raise _FieldError("mutated_loci", f"{list(loci)}: expected distinct loci below {len(genome)}, for a mutant")
    return Row(n, _ident(record["id"], "id"), _ident(record.get("run", 0), "run"), generation, parents, operators,
               genome, _number(record["fitness"], "fitness"), populations, points,
               None if loci is None else tuple(sorted(loci)))


def read_rows(path: str | Path, layout: GenomeLayout, fmt: str | None = None) -> list[Row]:
    """Every row of a lineage file, each field checked against the schema and the problem's layout.

    Raises:
        LineageRowError: For the first bad row: its number, id and field.
        InputError: If the file cannot be read, or holds no row.
    """
    p = Path(path)
    if not p.is_file():
        raise InputError(f"{p} is not a file; pass the lineage file to import")
    rows = []
    try:
        for n, record in enumerate(_records(p, format_of(p, fmt)), start=1):
            try:
                rows.append(_row(n, record, layout))
            except _FieldError as bad:
                raise LineageRowError(f"{p} row {n} (id {record.get('id', '?')}): {bad.field}: {bad}") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read {p}: {exc}") from None
    if not rows:
        raise InputError(f"{p} holds no individual")
    return rows
