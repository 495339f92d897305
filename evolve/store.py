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
generation in progress, and each committed generation is checkpointed into the ``.db`` file at
once, so the ``.db`` alone (copied without its ``-wal``) holds every finished generation, except
those a reader's snapshot held back at the last checkpoint (they reach the ``.db`` at the next
one), and nothing consistent if the copy is taken while a checkpoint is being written
(milliseconds a generation). ``landscape backup`` makes a copy that is always whole.
Nothing is pickled. A writer holds an exclusive lock on ``<store>.lock`` and on the file itself
while its connection is open (:mod:`evolve.lock`), so a second process cannot write (or replace)
a store that is being evolved, under its name or another (a hard link); the lock dies with its
process, and its file goes when it is released. An archive (:mod:`evolve.archive`) is read-only:
no writer opens it, and a reader checks it against its digests first (:mod:`evolve.archive_check`).
A reader writes nothing, not even to a writer's ``-shm``. A new store is made whole under
``<store>.creating`` and renamed when complete, so a store is never seen half-made; a store about
to be written is checked page by page first, so a damaged one is never written.
"""

from __future__ import annotations

import hashlib
import os
import sqlite3
from collections.abc import Callable, Iterator, Sequence
from contextlib import closing, contextmanager
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import numpy as np

from evolve.archive_check import check_bytes, check_content, check_size, recorded_digest
from evolve.lock import acquire, hold_file, release
from evolve.records import gait_to_json, genome_to_blob
from evolve.sqlite_file import FileKind
from evolve.sqlite_open import fsync, open_reader, open_writable
from landscape.errors import InputError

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


LINEAGE_STORE = FileKind(application="landscape-lineage", what="a landscape lineage store", fix="pass another --db",
                         schema_version=2, readable=(1, 2), schema=_SCHEMA,
                         remake="pass --force to make it again")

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


def open_store(path: str | Path, *, mode: str,
               setup: Callable[[sqlite3.Connection], object] | None = None) -> sqlite3.Connection:
    """Opens a lineage store.

    Args:
        path: The SQLite file.
        mode: ``"read"`` (must exist, opened read-only), ``"append"`` (must exist),
            ``"create"`` (must not exist) or ``"overwrite"`` (replaced if it exists).
        setup: For a new store (``create``, ``overwrite``), what to write into it before it takes
            its name (its runs): the store appears with it, or not at all.

    A new store is made whole under ``<path>.creating`` (tables and meta rows in one transaction,
    then ``setup``) and renamed to ``path`` when complete, so a kill at any moment leaves no store
    or a complete one (and maybe a ``.creating`` file, which the next creation replaces).
    ``overwrite`` replaces a store of ours, whole or damaged, or a file an interrupted creation
    left (tables of ours, no rows), never another program's file; the old store stays until the
    new one is complete. ``append`` checks every page first (SQLite's ``quick_check``): a damaged
    store is never written.

    A writer's store is in WAL mode while it is open (readers can read it meanwhile), every
    generation is checkpointed into the ``.db`` file as it is committed, and the store goes back to
    a single file (rollback journal) when the writer closes it. A reader never leaves ``-wal`` or
    ``-shm`` files behind, and a refused open leaves no file beside the path.

    An archive is read-only: ``append`` and ``overwrite`` refuse it before anything is written,
    and ``read`` checks it first against its digests (:mod:`evolve.archive_check`), refusing a
    damaged one.

    Raises:
        InputError: If the file is missing, exists when it must not, is a directory, is not a store
            of ours, is damaged, has another schema version, is written by another process
            (under this name or another), or is an archive opened to write (or a damaged one).
            Nothing is changed in that case.
    """
    p = Path(path)
    if mode not in ("read", "append", "create", "overwrite"):
        raise ValueError(f"mode is {mode!r}; expected read, append, create or overwrite")
    if p.is_dir():
        raise InputError(f"{p} is a directory, not a store; pass a store's file, e.g. {p / 'runs.db'}")
    if mode in ("read", "append") and not p.exists():
        raise InputError(f"{p} does not exist; evolve a store first with 'landscape evolve --db {p}'")
    if mode == "create" and p.exists():
        raise InputError(f"{p} already exists; pass --resume to continue it or --force to replace it")
    digest = recorded_digest(p) if p.is_file() else None  # an archive's, in DIGESTS beside it
    if mode == "read":
        if digest is not None:
            check_bytes(p, digest)  # before SQLite reads a byte of it
        con = open_reader(p)
        try:
            LINEAGE_STORE.check(con, p)
            if digest is None and is_archive(con):
                check_size(p)
                check_content(p, con)
        except BaseException:
            con.close()
            raise
        return con
    if digest is not None:
        raise InputError(_read_only(p))
    if mode == "append" or (mode == "overwrite" and p.exists() and p.stat().st_size):
        with closing(open_reader(p)) as probe:  # is it ours? asked before any file is made beside it
            if mode == "append":
                LINEAGE_STORE.check(probe, p)
            else:
                LINEAGE_STORE.check_replaceable(probe, p)
            check_not_archive(probe, p)
    key = acquire(p)  # before anything is changed: a store being written is never replaced
    try:
        if p.exists():
            hold_file(key, p)  # nor under another name (a hard link)
        if mode != "append":
            _create(p, mode, setup)
            hold_file(key, p)
        if mode == "append":
            with closing(open_reader(p)) as probe:  # every page, now that nobody else writes it
                LINEAGE_STORE.check_intact(probe, p)
        con = open_writable(p)
    except BaseException:
        release(key)
        raise
    con.lock_key = key  # type: ignore[attr-defined]
    return con


def is_archive(con: sqlite3.Connection) -> bool:
    """Whether a store is an archive (:mod:`evolve.archive`): a finished run's pruned record."""
    try:
        return con.execute("SELECT 1 FROM meta WHERE key = 'archive_of'").fetchone() is not None
    except sqlite3.DatabaseError:
        return False  # no meta of ours: the kind check says what it is


def check_not_archive(con: sqlite3.Connection, path: Path) -> None:
    """Refuses, for a writer, a store that is an archive (read-only to every writer).

    Raises:
        InputError: If it is one.
    """
    if is_archive(con):
        raise InputError(_read_only(path))


def _read_only(p: Path) -> str:
    return (f"{p} is an archive, read-only to every writer (it keeps too few individuals to continue its run, and "
            "it is committed data); resume the run's full store, or evolve a new store under another name")


def creating_path(store: Path) -> Path:
    """Where a new store is made before it takes its name."""
    return Path(str(store) + ".creating")


def _create(p: Path, mode: str, setup: Callable[[sqlite3.Connection], object] | None) -> None:
    """Makes the store whole under :func:`creating_path`, then renames it to ``p`` (the caller holds the lock)."""
    tmp = creating_path(p)
    tmp.unlink(missing_ok=True)  # an earlier creation's, killed: nobody else creates p while we hold its lock
    try:
        con = sqlite3.connect(str(tmp))  # no URI: '#' and '?' in a name are taken literally
        try:
            con.execute("PRAGMA journal_mode = OFF")  # an unfinished file is thrown away, never rolled back
            con.execute("PRAGMA foreign_keys = ON")
            LINEAGE_STORE.create(con)
            if setup is not None:
                setup(con)
        finally:
            con.close()
        fsync(tmp)
        if mode == "create" and p.exists():
            raise InputError(f"{p} already exists; pass --resume to continue it or --force to replace it")
        for suffix in ("-wal", "-shm"):  # an old store's, or left beside no file: SQLite would replay them into ours
            Path(str(p) + suffix).unlink(missing_ok=True)
        os.replace(tmp, p)
        fsync(p.parent)
    except sqlite3.Error as exc:
        raise InputError(f"cannot write {p}: {exc}") from None
    except OSError as exc:
        raise InputError(f"cannot write {p}: {exc.strerror}") from None
    finally:
        tmp.unlink(missing_ok=True)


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
    """Writes one generation in one transaction (:func:`checkpoint` then copies it into the ``.db``).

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


def checkpoint(con: sqlite3.Connection) -> None:
    """Copies what is committed in the ``-wal`` into the ``.db`` file, so that the file alone holds it.

    PASSIVE: it never waits for a reader, so it never stalls a run; what a reader's snapshot still
    needs stays in the ``-wal`` until the next checkpoint.
    """
    con.execute("PRAGMA wal_checkpoint(PASSIVE)")
