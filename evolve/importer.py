"""A lineage from another EA, imported into a store every reader takes: ``landscape import``.

The rows (:mod:`evolve.lineage_file`) are checked as a whole before anything is written: every
parent known and of the same run, no cycle in the ancestry, parents born before their children,
a crossover child's genes its parents' (or its logged mutations'), a mutant equal to its parent
outside its mutated loci, and every generation of a run with a population. The first problem is
one line naming the row, the id and the field, and no store is written.

The store is of the lineage schema (2) every reader reads, with nothing invented: a run's GA
config is ``{}`` and its seed ``-1`` (the other EA's are not known), its versions ``{}`` (so no
logged fitness stands in for an evaluation of ours: knockouts evaluate parent and child again),
steps ``0`` and halt ``none``. What only an import has sits beside the schema's tables, as an
archive's does: ``meta.imported_from`` (the file, its format, SHA-256, rows and time) and
``imported`` (each individual's id and row in the file, its operators, crossover points and
mutated loci as given). A child of crossover then mutation is stored as a crossover child (its
two parents; a knockout's edits are what it differs from its first parent by) with its mutations
logged beside it when the crossover's product is known (from its crossover points), and its
operators in ``imported``.
"""

from __future__ import annotations

import hashlib
import json
import sqlite3
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from evolve.lineage_file import LineageRowError, Row, format_of, read_rows
from evolve.records import genome_to_blob
from evolve.store import now, open_store
from landscape.errors import InputError
from landscape.genome import GenomeLayout

IMPORTED_SCHEMA = """
CREATE TABLE imported (
    individual INTEGER PRIMARY KEY REFERENCES individuals(id),
    source_id TEXT NOT NULL,
    source_row INTEGER NOT NULL,
    operators TEXT NOT NULL,
    crossover_points TEXT,
    mutated_loci TEXT
);
"""
"""Each imported individual's provenance: its id and row in the file, and its operators as given (JSON lists)."""


@dataclass(frozen=True)
class Imported:
    """What an import wrote.

    Attributes:
        store: The store.
        source: The file.
        format: ``jsonl``, ``csv`` or ``parquet``.
        sha256: The file's digest.
        individuals: Rows imported.
        runs: Runs, by their label in the file, with their last generation.
        crossover_then_mutation: Children of both operators.
    """

    store: str
    source: str
    format: str
    sha256: str
    individuals: int
    runs: dict[str, int]
    crossover_then_mutation: int

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready."""
        return dict(self.__dict__)


def _bad(path: Path, row: Row, field: str, what: str) -> LineageRowError:
    return LineageRowError(f"{path} row {row.number} (id {row.id}): {field}: {what}")


def _cycle(rows: dict[Any, Row]) -> tuple[Row, Any] | None:
    """A row on a cycle of the parent links and the parent that closes it, or ``None``."""
    state: dict[Any, int] = {}  # 1: on the current path, 2: done
    for start in rows:
        if state.get(start):
            continue
        stack = [(start, iter(rows[start].parents))]
        state[start] = 1
        while stack:
            node, parents = stack[-1]
            parent = next(parents, None)
            if parent is None:
                state[node] = 2
                stack.pop()
            elif state.get(parent) == 1:
                return rows[node], parent
            elif not state.get(parent) and parent in rows:
                state[parent] = 1
                stack.append((parent, iter(rows[parent].parents)))
    return None


def _product(points: Sequence[int], p1: np.ndarray, p2: np.ndarray) -> np.ndarray:
    """The crossover's child: the first parent's genes, then the second's from each point to the next, and so on."""
    take = np.zeros(len(p1), dtype=bool)
    edges = [*points, len(p1)]
    for a, b in zip(edges[0::2], edges[1::2], strict=False):
        take[a:b] = True
    return np.where(take, p2, p1)


def _mutations(path: Path, row: Row, rows: dict[Any, Row], layout: GenomeLayout) -> list[tuple[int, str, float, float]]:
    """The child's logged mutations ``(locus, kind, old, new)``, its genome checked against its parents."""
    child = row.genome
    p1 = rows[row.parents[0]].genome
    p2 = rows[row.parents[1]].genome if len(row.parents) == 2 else None
    mutated = "mutation" in row.operators
    given = set(row.mutated_loci or ())
    if p2 is None:  # a mutant: its parent's genome but at its mutated loci
        before = p1
    elif row.crossover_points is not None:
        before = _product(row.crossover_points, p1, p2)
    else:  # crossover without its points: each gene is one parent's, unless mutated
        neither = [int(i) for i in np.flatnonzero((child != p1) & (child != p2))]
        if not mutated and neither:
            raise _bad(path, row, "genome", f"gene {neither[0]} is neither parent's; add mutation to its operators")
        stray = [i for i in neither if i not in given]
        if row.mutated_loci is not None and stray:
            raise _bad(path, row, "mutated_loci", f"gene {stray[0]} is neither parent's but is not among them")
        return []  # the product is not known: the mutations' old genes are not either (the loci are in 'imported')
    differ = {int(i) for i in np.flatnonzero(child != before)}
    if not mutated and differ:
        raise _bad(path, row, "genome", f"gene {min(differ)} is not what crossover_points give; add mutation to its "
                                        "operators, or fix the points")
    if row.mutated_loci is not None and differ - given:
        raise _bad(path, row, "mutated_loci", f"gene {min(differ - given)} differs from "
                                              f"{'its parent' if p2 is None else 'the crossover product'} but is not "
                                              "among them")
    loci = sorted(given | differ) if mutated else []
    return [(i, layout.kinds[i], float(before[i]), float(child[i])) for i in loci]


def plan_import(path: Path, rows: list[Row], layout: GenomeLayout) -> dict[str, Any]:
    """The store's rows from the file's, every check of the whole lineage made first.

    Raises:
        LineageRowError: For the first bad row (its number, id and field).
    """
    by_id: dict[Any, Row] = {}
    for row in rows:
        if row.id in by_id:
            raise _bad(path, row, "id", f"a duplicate of row {by_id[row.id].number}'s; ids must be unique")
        by_id[row.id] = row
    for row in rows:
        for parent in row.parents:
            if parent not in by_id:
                raise _bad(path, row, "parents", f"{parent!r} is no individual of the file")
    cycle = _cycle(by_id)
    if cycle is not None:
        row, parent = cycle
        raise _bad(path, row, "parents", f"{parent!r} closes a cycle in the ancestry (an individual its own ancestor)")
    for row in rows:
        for parent in (by_id[p] for p in row.parents):
            if parent.run != row.run:
                raise _bad(path, row, "parents", f"{parent.id!r} is of run {parent.run!r}, not {row.run!r}")
            if parent.generation >= row.generation:
                raise _bad(path, row, "generation", f"{row.generation}, not after its parent {parent.id!r}'s "
                                                    f"{parent.generation}")
    runs = list(dict.fromkeys(r.run for r in rows))
    numeric = all(isinstance(r.id, int) and 0 <= r.id < 2**63 for r in rows)
    ids = {r.id: (r.id if numeric else i) for i, r in enumerate(rows)}
    members: dict[Any, dict[int, list[Row]]] = {run: {} for run in runs}
    for row in rows:
        for g in row.populations:
            members[row.run].setdefault(g, []).append(row)
    last: dict[str, int] = {}
    for run in runs:
        gens = sorted(members[run])
        if not gens:
            raise InputError(f"{path}: run {run!r} has no population (no row gives populations); say which "
                             "generations each individual was in")
        missing = sorted(set(range(gens[-1] + 1)) - set(gens))
        if missing:
            raise InputError(f"{path}: run {run!r} has no population at generation {missing[0]} (its populations "
                             f"run to {gens[-1]}); every generation from 0 needs one")
        last[str(run)] = gens[-1]
    individuals = []
    mutations = []
    for row in sorted(rows, key=lambda r: ids[r.id]):
        if row.parents:
            mutations += [(ids[row.id], *m) for m in _mutations(path, row, by_id, layout)]
        point = row.crossover_points[0] if row.crossover_points and len(row.crossover_points) == 1 and \
            row.operators[0] == "crossover" else None
        individuals.append((ids[row.id], runs.index(row.run), row.generation, row.origin,
                            ids[row.parents[0]] if row.parents else None,
                            ids[row.parents[1]] if len(row.parents) == 2 else None, point, row.genome, row.fitness))
    populations = []
    for run in runs:
        for g, rs in members[run].items():
            ranked = sorted(rs, key=lambda r: (-r.fitness, ids[r.id]))
            populations += [(runs.index(run), g, rank, ids[r.id]) for rank, r in enumerate(ranked)]
    imported = [(ids[r.id], str(r.id), r.number, json.dumps(list(r.operators)),
                 None if r.crossover_points is None else json.dumps(list(r.crossover_points)),
                 None if r.mutated_loci is None else json.dumps(list(r.mutated_loci))) for r in rows]
    return {"runs": runs, "last": last, "individuals": individuals, "mutations": mutations,
            "populations": populations, "imported": imported,
            "both": sum(r.operators == ("crossover", "mutation") for r in rows)}


def _write(con: sqlite3.Connection, plan: dict[str, Any], problem: dict[str, Any], source: dict[str, Any]) -> None:
    stamp = now()
    con.executescript(IMPORTED_SCHEMA)
    con.execute("INSERT INTO meta VALUES ('imported_from', ?)", (json.dumps(source),))
    con.executemany(
        "INSERT INTO runs (run, seed, problem, ga, versions, status, generations_completed, created, updated, seconds) "
        "VALUES (?, -1, ?, '{}', '{}', 'completed', ?, ?, ?, 0.0)",
        [(i, json.dumps(problem), plan["last"][str(run)], stamp, stamp) for i, run in enumerate(plan["runs"])])
    con.executemany("INSERT INTO individuals VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, 0, 'none', NULL)",
                    [(*x[:7], genome_to_blob(x[7]), x[8]) for x in plan["individuals"]])
    con.executemany("INSERT INTO mutations VALUES (?, ?, ?, ?, ?)", plan["mutations"])
    con.executemany("INSERT INTO populations VALUES (?, ?, ?, ?)", plan["populations"])
    con.executemany("INSERT INTO imported VALUES (?, ?, ?, ?, ?, ?)", plan["imported"])
    con.commit()


def import_lineage(source: str | Path, problem: Any, db: str | Path, *, fmt: str | None = None,
                   force: bool = False) -> Imported:
    """Imports a lineage file into a new store (``force``: replacing a store of ours).

    Args:
        source: The lineage file (:mod:`evolve.lineage_file`).
        problem: The problem its genomes are of (its description goes into every run).
        db: The store to write; it must not exist unless ``force``.
        fmt: The file's format (default: by its extension).
        force: Replace an existing store.

    Raises:
        InputError: For a bad row (one line: the row, the id, the field) or a store that exists;
            nothing is written then.
    """
    path = Path(source)
    description = problem.describe()
    if description.get("factory") is None:
        raise InputError(f"problem {problem.name!r} cannot be rebuilt from its description, so no reader could use "
                         "the store; name it by MODULE:FACTORY")
    if Path(db).exists() and not force:
        raise InputError(f"{db} already exists; pass --force to replace it, or another --db")
    kind = format_of(path, fmt)
    rows = read_rows(path, problem.layout, kind)
    plan = plan_import(path, rows, problem.layout)
    digest = hashlib.sha256(path.read_bytes()).hexdigest()
    info = {"file": path.name, "path": str(path.resolve()), "format": kind, "sha256": digest, "rows": len(rows),
            "imported": now(), "by": "landscape import"}
    con = open_store(db, mode="overwrite" if force else "create",
                     setup=lambda c: _write(c, plan, description, info))
    con.close()
    return Imported(store=str(db), source=str(path), format=kind, sha256=digest, individuals=len(rows),
                    runs=plan["last"], crossover_then_mutation=plan["both"])


def imported_operators(path: str | Path, ids: Sequence[int]) -> dict[int, dict[str, Any]]:
    """What an imported store says of these individuals' making (operators, crossover points, mutated loci).

    Empty for a store that was not imported (it has no ``imported`` table).
    """
    con = open_store(path, mode="read")
    try:
        if con.execute("SELECT 1 FROM sqlite_master WHERE name = 'imported'").fetchone() is None:
            return {}
        out = {}
        for i in ids:
            row = con.execute("SELECT source_id, operators, crossover_points, mutated_loci FROM imported "
                              "WHERE individual = ?", (int(i),)).fetchone()
            if row is not None:
                out[int(i)] = {"source_id": row[0], "operators": json.loads(row[1]),
                               "crossover_points": None if row[2] is None else json.loads(row[2]),
                               "mutated_loci": None if row[3] is None else json.loads(row[3])}
        return out
    finally:
        con.close()


def imported_from(path: str | Path) -> dict[str, Any] | None:
    """Where an imported store's lineage came from (``meta.imported_from``); ``None`` for a store evolved here."""
    con = open_store(path, mode="read")
    try:
        row = con.execute("SELECT value FROM meta WHERE key = 'imported_from'").fetchone()
    finally:
        con.close()
    return None if row is None else json.loads(row[0])
