"""The lineage store: one SQLite file holding every individual, mutation and population.

Schema version 2 (``meta.schema_version``), written in WAL mode. Tables:

* ``meta(key, value)``: ``application`` = ``landscape-lineage``, ``schema_version``.
* ``runs``: one row per run: ``run`` (0, 1, ... in the store), ``seed`` (the
  experiment's seed; generation ``g`` of run ``r`` draws from ``SeedSequence(seed,
  spawn_key=(r, g))``), ``problem`` (JSON: the problem's description, from which
  :func:`landscape.rebuild` makes it again; for the biped, its run set and full physics),
  ``ga`` (JSON GA config), ``versions`` (JSON package versions), ``status``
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

Version 1 stores (written before any problem but the biped could be stored) also have a
``runs.run_set`` column, and their problem JSON has no ``factory``; they are read and resumed as
they are, never rewritten (the run set is read from the problem JSON in both versions).

A generation is written in one transaction, so a run killed at any moment loses at most the
generation in progress. Nothing is pickled. A writer holds an exclusive lock on ``<store>.lock``
while its connection is open, so a second process cannot write (or replace) a store that is
being evolved; the lock dies with its process.
"""

from __future__ import annotations

import fcntl
import hashlib
import os
import sqlite3
from collections.abc import Iterator, Sequence
from contextlib import closing, contextmanager
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import numpy as np

from evolve.records import gait_to_json, genome_to_blob
from evolve.sqlite_file import FileKind
from landscape.errors import InputError

LINEAGE_STORE = FileKind(application="landscape-lineage", what="a landscape lineage store", fix="pass another --db",
                         schema_version=2, readable=(1, 2))

_SCHEMA = """
CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE runs (
    run INTEGER PRIMARY KEY,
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


WALL_CLOCK_COLUMNS = frozenset({"created", "updated", "seconds"})
"""The columns of ``runs`` that the seed and config do not decide."""


def content_rows(con: sqlite3.Connection) -> dict[str, list[tuple[Any, ...]]]:
    """The store's content (every table, wall-clock times left out), in key order."""
    run_columns = [r[1] for r in con.execute("PRAGMA table_info(runs)") if r[1] not in WALL_CLOCK_COLUMNS]
    tables = {"runs": ", ".join(run_columns), "individuals": "*", "mutations": "*", "populations": "*"}
    return {t: con.execute(f"SELECT {cols} FROM {t} ORDER BY 1, 2").fetchall() for t, cols in tables.items()}


def content_digest(con: sqlite3.Connection) -> str:
    """A SHA-256 of :func:`content_rows`: equal digests mean the same lineage, bit for bit."""
    h = hashlib.sha256()
    for table, rows in content_rows(con).items():
        h.update(table.encode())
        for row in rows:
            h.update(repr(row).encode())
    return h.hexdigest()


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


def open_store(path: str | Path, *, mode: str) -> sqlite3.Connection:
    """Opens a lineage store.

    Args:
        path: The SQLite file.
        mode: ``"read"`` (must exist, opened read-only), ``"append"`` (must exist),
            ``"create"`` (must not exist) or ``"overwrite"`` (replaced if it exists).

    Raises:
        InputError: If the file is missing, exists when it must not, is not a store of ours, is
            corrupt, or has another schema version. Nothing is changed in that case.
    """
    p = Path(path)
    if mode not in ("read", "append", "create", "overwrite"):
        raise ValueError(f"mode is {mode!r}; expected read, append, create or overwrite")
    if mode in ("read", "append") and not p.exists():
        raise InputError(f"{p} does not exist; evolve a store first with 'landscape evolve --db {p}'")
    if mode == "create" and p.exists():
        raise InputError(f"{p} already exists; pass --resume to continue it or --force to replace it")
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
        LINEAGE_STORE.check(con, p)
    except BaseException:
        con.close()
        raise
    return con


def _open_writable(p: Path, mode: str) -> sqlite3.Connection:
    if mode == "create" and p.exists():
        raise InputError(f"{p} already exists; pass --resume to continue it or --force to replace it")
    if mode == "overwrite" and p.exists():
        if p.stat().st_size:
            with closing(_open(p, read_only=True)) as probe:
                LINEAGE_STORE.check(probe, p)  # never replace a file that is not a store of ours
        for suffix in ("", "-wal", "-shm"):
            Path(str(p) + suffix).unlink(missing_ok=True)
    con = _open(p, read_only=False)
    if mode in ("create", "overwrite"):
        con.execute("PRAGMA journal_mode = WAL")
        LINEAGE_STORE.create(con, _SCHEMA)
    return con


# Writers hold an exclusive advisory lock on ``<store>.lock`` while their connection is open, so
# two processes never evolve the same store at once. The kernel drops the lock when its process
# dies, even by SIGKILL, so a killed run can always be resumed.
_LOCKS: dict[str, int] = {}  # resolved store path -> lock file descriptor (one writer per store)


def _lock(path: Path) -> str:
    key = str(path.resolve())
    if key in _LOCKS:
        raise InputError(f"{path} is already open for writing in this process; close that connection first")
    try:
        fd = os.open(key + ".lock", os.O_RDWR | os.O_CREAT, 0o644)
    except OSError as exc:
        raise InputError(f"cannot write beside {path}: {exc.strerror}; check the directory exists and is "
                         "writable") from None
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        holder = os.pread(fd, 32, 0).decode(errors="replace").strip() or "another"
        os.close(fd)
        raise InputError(f"{path} is being written by process {holder}; wait for it to finish or stop it, "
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
        raise InputError(f"cannot open {path}: {exc}") from None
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
                 b.fitness, b.steps, b.halt, gait_to_json(b.gait))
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
