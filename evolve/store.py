"""The lineage store: one SQLite file holding every individual, mutation and population.

Schema version 1 (``meta.schema_version``), written in WAL mode. Tables:

* ``meta(key, value)``: ``application`` = ``landscape-lineage``, ``schema_version``.
* ``runs``: one row per run: ``run`` (0, 1, ... in the store), ``run_set``, ``seed`` (the
  experiment's seed; generation ``g`` of run ``r`` draws from ``SeedSequence(seed,
  spawn_key=(r, g))``), ``problem`` (JSON: name, run set, genome length and the full physics
  config), ``ga`` (JSON GA config), ``versions`` (JSON package versions), ``status``
  (``running``, ``stopped`` or ``completed``), ``generations_completed`` (-1 before the initial
  population is in; the initial population is generation 0), ``created``, ``updated`` (UTC ISO
  times), ``seconds`` (evaluation wall time so far).
* ``individuals``: every individual ever evaluated: ``id``, ``run``, ``generation`` (born),
  ``origin`` (``initial``, ``crossover`` or ``mutation``), ``parent1``, ``parent2`` (ids or
  NULL), ``crossover_point`` (a crossover child takes loci ``< point`` from ``parent1`` and the
  rest from ``parent2``), ``genome`` (float64 little-endian bytes), ``fitness``, ``steps``,
  ``halt``, ``gait`` (JSON).
* ``mutations``: every point mutation: ``individual``, ``locus``, ``kind`` (``control`` or
  ``morphology``), ``old``, ``new`` (genes).
* ``populations``: which individuals form each generation, with their ``rank`` (0 = fittest;
  ties go to the older id).

A generation is written in one transaction, so a run killed at any moment loses at most the
generation in progress. Nothing is pickled. A writer holds an exclusive lock on ``<store>.lock``
while its connection is open, so a second process cannot write (or replace) a store that is
being evolved; the lock dies with its process.
"""

from __future__ import annotations

import fcntl
import hashlib
import json
import os
import sqlite3
from collections.abc import Iterator, Sequence
from contextlib import closing, contextmanager
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import numpy as np

APPLICATION = "landscape-lineage"
SCHEMA_VERSION = 1

_SCHEMA = """
CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE runs (
    run INTEGER PRIMARY KEY,
    run_set INTEGER,
    seed INTEGER NOT NULL,
    problem TEXT NOT NULL,
    ga TEXT NOT NULL,
    versions TEXT NOT NULL,
    status TEXT NOT NULL,
    generations_completed INTEGER NOT NULL,
    created TEXT NOT NULL,
    updated TEXT NOT NULL,
    seconds REAL NOT NULL
);
CREATE TABLE individuals (
    id INTEGER PRIMARY KEY,
    run INTEGER NOT NULL REFERENCES runs(run),
    generation INTEGER NOT NULL,
    origin TEXT NOT NULL CHECK (origin IN ('initial', 'crossover', 'mutation')),
    parent1 INTEGER REFERENCES individuals(id),
    parent2 INTEGER REFERENCES individuals(id),
    crossover_point INTEGER,
    genome BLOB NOT NULL,
    fitness REAL NOT NULL,
    steps INTEGER NOT NULL,
    halt TEXT NOT NULL,
    gait TEXT
);
CREATE INDEX individuals_run ON individuals(run, generation);
CREATE TABLE mutations (
    individual INTEGER NOT NULL REFERENCES individuals(id),
    locus INTEGER NOT NULL,
    kind TEXT NOT NULL CHECK (kind IN ('control', 'morphology')),
    old REAL NOT NULL,
    new REAL NOT NULL,
    PRIMARY KEY (individual, locus)
);
CREATE TABLE populations (
    run INTEGER NOT NULL,
    generation INTEGER NOT NULL,
    rank INTEGER NOT NULL,
    individual INTEGER NOT NULL REFERENCES individuals(id),
    PRIMARY KEY (run, generation, rank)
);
"""


# Every column whose value the seed and config decide: all but the wall-clock times.
CONTENT_COLUMNS = {
    "runs": "run, run_set, seed, problem, ga, versions, status, generations_completed",
    "individuals": "*",
    "mutations": "*",
    "populations": "*",
}


def content_rows(con: sqlite3.Connection) -> dict[str, list[tuple[Any, ...]]]:
    """The store's content (every table, wall-clock times left out), in key order."""
    return {t: con.execute(f"SELECT {cols} FROM {t} ORDER BY 1, 2").fetchall() for t, cols in CONTENT_COLUMNS.items()}


def content_digest(con: sqlite3.Connection) -> str:
    """A SHA-256 of :func:`content_rows`: equal digests mean the same lineage, bit for bit."""
    h = hashlib.sha256()
    for table, rows in content_rows(con).items():
        h.update(table.encode())
        for row in rows:
            h.update(repr(row).encode())
    return h.hexdigest()


class StoreError(ValueError):
    """A store that cannot be used as asked; the message says why and what to do."""


def genome_to_blob(genome: np.ndarray) -> bytes:
    """A genome as float64 little-endian bytes."""
    return np.asarray(genome, dtype="<f8").tobytes()


def blob_to_genome(blob: bytes) -> np.ndarray:
    """The inverse of :func:`genome_to_blob`."""
    return np.frombuffer(blob, dtype="<f8").astype(np.float64)


def now() -> str:
    """The current UTC time, ISO 8601."""
    return datetime.now(UTC).isoformat(timespec="seconds")


@dataclass(frozen=True)
class NewIndividual:
    """An individual to be written: provenance, genome and evaluation."""

    origin: str
    parent1: int | None
    parent2: int | None
    crossover_point: int | None
    genome: np.ndarray
    fitness: float
    steps: int
    halt: str
    gait: dict[str, Any] | None
    mutations: Sequence[tuple[int, str, float, float]] = ()


def _check_is_ours(con: sqlite3.Connection, path: Path) -> None:
    try:
        tables = {r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
    except sqlite3.DatabaseError:
        raise StoreError(f"{path} is not an SQLite database (corrupt or another kind of file)") from None
    if "meta" not in tables:
        raise StoreError(f"{path} is not a landscape lineage store (no meta table); pass another --db")
    try:
        meta = dict(con.execute("SELECT key, value FROM meta").fetchall())
    except sqlite3.DatabaseError:
        raise StoreError(f"{path} is not a landscape lineage store (its meta table is not ours)") from None
    if meta.get("application") != APPLICATION:
        raise StoreError(f"{path} is not a landscape lineage store (application {meta.get('application')!r})")
    try:
        version = int(meta.get("schema_version", "0"))
    except ValueError:
        raise StoreError(f"{path} has an unreadable schema version {meta.get('schema_version')!r}") from None
    if version > SCHEMA_VERSION:
        raise StoreError(
            f"{path} has schema version {version}, newer than this landscape's {SCHEMA_VERSION}; upgrade landscape"
        )
    if version < SCHEMA_VERSION:
        raise StoreError(f"{path} has schema version {version}; this landscape reads only {SCHEMA_VERSION}")


def open_store(path: str | Path, *, mode: str) -> sqlite3.Connection:
    """Opens a lineage store.

    Args:
        path: The SQLite file.
        mode: ``"read"`` (must exist, opened read-only), ``"append"`` (must exist),
            ``"create"`` (must not exist) or ``"overwrite"`` (replaced if it exists).

    Raises:
        StoreError: If the file is missing, exists when it must not, is not a store of ours, is
            corrupt, or has another schema version. Nothing is changed in that case.
    """
    p = Path(path)
    if mode not in ("read", "append", "create", "overwrite"):
        raise ValueError(f"mode is {mode!r}; expected read, append, create or overwrite")
    if mode in ("read", "append") and not p.exists():
        raise StoreError(f"{p} does not exist; evolve a store first with 'landscape evolve --db {p}'")
    if mode == "create" and p.exists():
        raise StoreError(f"{p} already exists; pass --resume to continue it or --force to replace it")
    if mode == "read":
        con = _open(p, read_only=True)
    else:
        key = _lock(p)  # before anything is changed: a store being written is never replaced
        try:
            con = _open_writable(p, mode)
        except BaseException:
            _unlock(key)
            raise
        con.lock_key = key  # type: ignore[attr-defined]
        if mode in ("create", "overwrite"):
            return con
    try:
        _check_is_ours(con, p)
    except BaseException:
        con.close()
        raise
    return con


def _open_writable(p: Path, mode: str) -> sqlite3.Connection:
    if mode == "create" and p.exists():
        raise StoreError(f"{p} already exists; pass --resume to continue it or --force to replace it")
    if mode == "overwrite" and p.exists():
        if p.stat().st_size:
            with closing(_open(p, read_only=True)) as probe:
                _check_is_ours(probe, p)  # never replace a file that is not a store of ours
        for suffix in ("", "-wal", "-shm"):
            Path(str(p) + suffix).unlink(missing_ok=True)
    con = _open(p, read_only=False)
    if mode in ("create", "overwrite"):
        con.execute("PRAGMA journal_mode = WAL")
        with con:
            con.executescript(_SCHEMA)
            con.executemany("INSERT INTO meta VALUES (?, ?)",
                            [("application", APPLICATION), ("schema_version", str(SCHEMA_VERSION))])
    return con


# Writers hold an exclusive advisory lock on ``<store>.lock`` while their connection is open, so
# two processes never evolve the same store at once. The kernel drops the lock when its process
# dies, even by SIGKILL, so a killed run can always be resumed.
_LOCKS: dict[str, int] = {}  # resolved store path -> lock file descriptor (one writer per store)


def _lock(path: Path) -> str:
    key = str(path.resolve())
    if key in _LOCKS:
        raise StoreError(f"{path} is already open for writing in this process; close that connection first")
    try:
        fd = os.open(key + ".lock", os.O_RDWR | os.O_CREAT, 0o644)
    except OSError as exc:
        raise StoreError(f"cannot write beside {path}: {exc.strerror}; check the directory exists and is "
                         "writable") from None
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        holder = os.pread(fd, 32, 0).decode(errors="replace").strip() or "another"
        os.close(fd)
        raise StoreError(f"{path} is being written by process {holder}; wait for it to finish or stop it, "
                         "then pass --resume") from None
    os.ftruncate(fd, 0)
    os.pwrite(fd, str(os.getpid()).encode(), 0)
    _LOCKS[key] = fd
    return key


def _unlock(key: str) -> None:
    fd = _LOCKS.pop(key)
    os.close(fd)  # releases the lock; the file stays, empty of meaning, for the next writer


class _WriterConnection(sqlite3.Connection):
    """A connection that holds the store's writer lock until it is closed."""

    lock_key: str | None = None

    def close(self) -> None:
        super().close()
        if self.lock_key is not None:
            key, self.lock_key = self.lock_key, None
            _unlock(key)


def _open(path: Path, *, read_only: bool) -> sqlite3.Connection:
    uri = path.resolve().as_uri() + ("?mode=ro" if read_only else "")  # as_uri escapes '#', '?' and '%'
    try:
        con = sqlite3.connect(uri, uri=True, factory=sqlite3.Connection if read_only else _WriterConnection)
    except sqlite3.OperationalError as exc:
        raise StoreError(f"cannot open {path}: {exc}") from None
    con.execute("PRAGMA foreign_keys = ON")
    return con


@contextmanager
def transaction(con: sqlite3.Connection) -> Iterator[sqlite3.Connection]:
    """One atomic transaction: everything inside is committed together or not at all."""
    with con:
        yield con


def write_generation(
    con: sqlite3.Connection,
    run: int,
    generation: int,
    survivors: Sequence[tuple[int, float]],
    born: Sequence[NewIndividual],
    seconds: float,
    *,
    completed: bool,
) -> list[int]:
    """Writes one generation in one transaction.

    Args:
        con: The store.
        run: The run.
        generation: The generation being completed.
        survivors: ``(id, fitness)`` of the individuals kept from the previous generation.
        born: The new individuals, in the order they were bred.
        seconds: Evaluation wall time this generation, added to the run's total.
        completed: Whether this is the run's last generation.

    Returns:
        The ids given to ``born``, in order.
    """
    with transaction(con):
        (top,) = con.execute("SELECT COALESCE(MAX(id), -1) FROM individuals").fetchone()
        ids = list(range(top + 1, top + 1 + len(born)))
        con.executemany(
            "INSERT INTO individuals VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
            [
                (i, run, generation, b.origin, b.parent1, b.parent2, b.crossover_point, genome_to_blob(b.genome),
                 b.fitness, b.steps, b.halt, None if b.gait is None else json.dumps(b.gait))
                for i, b in zip(ids, born, strict=True)
            ],
        )
        con.executemany(
            "INSERT INTO mutations VALUES (?, ?, ?, ?, ?)",
            [(i, *m) for i, b in zip(ids, born, strict=True) for m in b.mutations],
        )
        members = list(survivors) + [(i, b.fitness) for i, b in zip(ids, born, strict=True)]
        ranked = sorted(members, key=lambda m: (-m[1], m[0]))
        con.executemany("INSERT INTO populations VALUES (?, ?, ?, ?)",
                        [(run, generation, rank, m[0]) for rank, m in enumerate(ranked)])
        con.execute(
            "UPDATE runs SET generations_completed = ?, status = ?, updated = ?, seconds = seconds + ? WHERE run = ?",
            (generation, "completed" if completed else "running", now(), seconds, run),
        )
    return ids
