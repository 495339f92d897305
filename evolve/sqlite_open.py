"""How a store's SQLite file is opened: a reader that writes nothing beside it, a writer that leaves one file.

Apart from :mod:`evolve.store`, whose rules (what a store is, when it may be written) use these
connections; these know only SQLite's files: WAL or rollback mode, ``-wal`` and ``-shm``, and a
writer's lock released when its connection closes (:mod:`evolve.lock`).
"""

from __future__ import annotations

import os
import sqlite3
from contextlib import suppress
from pathlib import Path

from evolve.lock import release
from landscape.errors import InputError


def fsync(path: Path) -> None:
    """Makes a file (or a directory's entries) durable before the next step relies on it."""
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def open_writable(p: Path) -> sqlite3.Connection:
    """A writer's connection in WAL mode, closed back to a single file (the caller holds the writer lock)."""
    con = _open(p, read_only=False)
    try:
        con.execute("PRAGMA journal_mode = WAL")
    except sqlite3.Error as exc:
        sqlite3.Connection.close(con)  # the writer lock is released by its caller
        raise InputError(f"cannot write {p}: {exc}") from None
    return con


class _WriterConnection(sqlite3.Connection):
    """A connection that holds the store's writer lock until it is closed, and leaves one file behind."""

    lock_key: str | None = None

    def close(self) -> None:
        with suppress(sqlite3.Error):  # back to a single file; refused (harmless) while a reader has it open
            self.execute("PRAGMA journal_mode = DELETE")
        super().close()
        if self.lock_key is not None:
            key, self.lock_key = self.lock_key, None
            release(key)


def _in_wal_mode(path: Path) -> bool:
    """Whether the file's header says WAL (bytes 18-19 of an SQLite header are 2 in WAL mode)."""
    with path.open("rb") as f:
        header = f.read(20)
    return len(header) == 20 and header[:16] == b"SQLite format 3\x00" and header[18] == 2


def open_reader(path: Path) -> sqlite3.Connection:
    """A read-only connection that creates no ``-wal``/``-shm`` file.

    A store in WAL mode with neither file beside it has no writer (a writer in WAL mode keeps
    both while it is connected): it is read as immutable, which makes SQLite create neither. An
    old store left in WAL mode by an earlier version is such a file (a writer of this version
    leaves the store in rollback mode, read with SQLite's locks). An immutable read takes no lock:
    a writer that resumes the store while such a read is still going could be read half-written,
    so do not resume an old store while a long read of it (a report, a backup) runs.
    """
    wal = _in_wal_mode(path)
    quiet = wal and not any(Path(str(path) + s).exists() for s in ("-wal", "-shm"))
    return _open(path, read_only=True, immutable=quiet, shm_read_only=wal and not quiet)


def _open(path: Path, *, read_only: bool, immutable: bool = False, shm_read_only: bool = False) -> sqlite3.Connection:
    """A connection; a reader of a store in WAL mode reads its ``-shm`` without writing to it.

    SQLite's ``readonly_shm`` lets a reader use a writer's ``-shm`` (or, with no writer, an index of
    the ``-wal`` in its own memory) without marking its reads there, so reading a store, or backing
    it up, changes no byte of any of its files.
    """
    query = ("?mode=ro" + ("&immutable=1" if immutable else "") + ("&readonly_shm=1" if shm_read_only else "")
             if read_only else "")
    uri = path.resolve().as_uri() + query  # as_uri escapes '#', '?' and '%'
    try:
        con = sqlite3.connect(uri, uri=True, factory=sqlite3.Connection if read_only else _WriterConnection)
    except sqlite3.OperationalError as exc:
        raise InputError(f"cannot open {path}: {exc}") from None
    con.execute("PRAGMA foreign_keys = ON")
    return con
