"""Is this SQLite file ours, whole and of which schema: one answer for lineage stores and caches alike.

Every SQLite file this toolkit writes has a ``meta(key, value)`` table with ``application`` (what
kind of file it is) and ``schema_version``. :class:`FileKind` names one kind, the schema versions
this code reads and the tables a file of the kind has; :meth:`FileKind.check` refuses, in one line
that names the fix, a file that is another kind, corrupt, of a schema it cannot read, or without
its tables; :meth:`FileKind.check_intact` adds SQLite's own check of every page
(:meth:`FileKind.damage`), for a file about to be written; :meth:`FileKind.check_replaceable`
lets ``--force`` replace only a file of this kind (whole, damaged or half-made), never another
program's; :meth:`FileKind.create` writes the tables and meta rows of a new file in one
transaction.
"""

from __future__ import annotations

import sqlite3
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from landscape.errors import InputError


def _corrupt(exc: sqlite3.DatabaseError) -> bool:
    """Whether SQLite found the file damaged (a page it cannot read), rather than not one of its files."""
    return getattr(exc, "sqlite_errorname", "") == "SQLITE_CORRUPT" or "malformed" in str(exc)


def _sqlite_header(path: Path) -> bool:
    """Whether a file begins as an SQLite database does (so a corrupt one is a damaged database)."""
    try:
        with path.open("rb") as f:
            return f.read(16) == b"SQLite format 3\x00"
    except OSError:
        return False


@lru_cache(maxsize=8)
def layout_of(schema: str) -> dict[str, tuple[str, ...]]:
    """The tables a schema creates and their columns, read by SQLite itself (``meta`` included)."""
    con = sqlite3.connect(":memory:")
    try:
        con.executescript(schema)
        names = [r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY rowid")]
        return {n: tuple(r[1] for r in con.execute(f'PRAGMA table_info("{n}")')) for n in names}
    finally:
        con.close()


@dataclass(frozen=True)
class FileKind:
    """One kind of SQLite file of ours.

    Attributes:
        application: The ``meta.application`` value (``landscape-lineage``).
        what: How a message names it, with its article (``a landscape lineage store``).
        fix: What a message tells the user to do instead (``pass another --db``).
        schema_version: The version new files are written with.
        readable: Every version this code reads (older ones included).
        schema: The SQL that creates a new file's tables (``meta`` among them); every readable file
            has its tables.
        remake: How a message says to make a half-made file again (``pass --force to make it again``).
    """

    application: str
    what: str
    fix: str
    schema_version: int
    readable: tuple[int, ...]
    schema: str = ""
    remake: str = ""

    @property
    def tables(self) -> tuple[str, ...]:
        """The tables every file of this kind has besides ``meta``."""
        return tuple(t for t in layout_of(self.schema) if t != "meta") if self.schema else ()

    def create(self, con: sqlite3.Connection, schema: str | None = None) -> None:
        """Writes the tables of a new file (``schema``, by default the kind's) and its meta rows, in one transaction.

        A kill leaves none of them (``executescript`` alone would commit each table by itself).
        """
        try:
            con.executescript("BEGIN;\n" + (self.schema if schema is None else schema))
            con.executemany("INSERT INTO meta VALUES (?, ?)",
                            [("application", self.application), ("schema_version", str(self.schema_version))])
            con.commit()
        except BaseException:
            con.rollback()
            raise

    def check(self, con: sqlite3.Connection, path: Path) -> int:
        """Checks that the file is of this kind, of a readable schema and has its tables; returns its version.

        Raises:
            InputError: Naming what the file is instead, and what to do.
        """
        tables = self._tables(con, path)
        if self.remake and self._unfinished(con, tables):
            raise InputError(f"{path} holds no data (the empty tables of {self.what} whose creation stopped, or "
                             f"none); {self.remake}")
        version = self._version(con, path, tables)
        missing = [t for t in self.tables if t not in tables]
        if missing:
            raise InputError(f"{path} is {self.what} of schema {version} without its table"
                             f"{'s' if len(missing) > 1 else ''} {', '.join(missing)} (damaged, or made by "
                             f"something else); restore it from a backup, or {self.fix}")
        return version

    def check_intact(self, con: sqlite3.Connection, path: Path) -> int:
        """:meth:`check`, then :meth:`damage`: for a file about to be written.

        Raises:
            InputError: Also if SQLite finds the file damaged (it is then left as it is).
        """
        version = self.check(con, path)
        damage = self.damage(con)
        if damage is not None:
            raise InputError(f"{path} is damaged (SQLite: {damage}); it was left as it is: restore it from a "
                             f"backup, or {self.fix}")
        return version

    @staticmethod
    def damage(con: sqlite3.Connection) -> str | None:
        """What SQLite's ``quick_check`` of every page finds wrong (its first finding), or ``None``."""
        try:
            rows = con.execute("PRAGMA quick_check").fetchall()
        except sqlite3.DatabaseError as exc:
            return str(exc)
        if rows == [("ok",)]:
            return None
        first = str(rows[0][0]) if rows else "quick_check gave no answer"
        return first + (f", and {len(rows) - 1} more findings" if len(rows) > 1 else "")

    def check_replaceable(self, con: sqlite3.Connection, path: Path) -> None:
        """Refuses to replace a file that is not of this kind; one of ours, whole or not, may be replaced.

        Raises:
            InputError: If the file is not SQLite, or is another program's.
        """
        tables = self._tables(con, path)
        if self._unfinished(con, tables):
            return
        if "meta" not in tables:
            raise InputError(f"{path} is not {self.what} (no meta table); it is not replaced: {self.fix}")
        try:
            application = dict(con.execute("SELECT key, value FROM meta").fetchall()).get("application")
        except sqlite3.DatabaseError:
            application = None
        if application != self.application:
            raise InputError(f"{path} is not {self.what} (application {application!r}); it is not replaced: "
                             f"{self.fix}")

    def _unfinished(self, con: sqlite3.Connection, tables: set[str]) -> bool:
        """Whether a file is what an interrupted creation leaves: tables of ours (or none), every one empty.

        Such a file holds no data, so replacing it loses nothing (older versions committed a new
        file's tables one by one, and a kill between them left this).
        """
        layout = layout_of(self.schema) if self.schema else {}
        try:
            for t in tables:
                if t not in layout or tuple(r[1] for r in con.execute(f'PRAGMA table_info("{t}")')) != layout[t]:
                    return False
            return not any(con.execute(f'SELECT EXISTS (SELECT 1 FROM "{t}")').fetchone()[0] for t in tables)
        except sqlite3.DatabaseError:
            return False

    def _damaged(self, path: Path, exc: sqlite3.DatabaseError) -> str:
        return f"{path} is damaged (SQLite: {exc}); restore it from a backup, or {self.fix}"

    def _tables(self, con: sqlite3.Connection, path: Path) -> set[str]:
        try:
            return {r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
        except sqlite3.DatabaseError as exc:
            if _corrupt(exc) and _sqlite_header(path):
                raise InputError(self._damaged(path, exc)) from None
            raise InputError(f"{path} is not an SQLite database (corrupt or another kind of file); "
                             f"{self.fix}") from None

    def _version(self, con: sqlite3.Connection, path: Path, tables: set[str]) -> int:
        if "meta" not in tables:
            raise InputError(f"{path} is not {self.what} (no meta table); {self.fix}")
        try:
            meta = dict(con.execute("SELECT key, value FROM meta").fetchall())
        except sqlite3.DatabaseError as exc:
            if _corrupt(exc):
                raise InputError(self._damaged(path, exc)) from None
            raise InputError(f"{path} is not {self.what} (its meta table is not ours); {self.fix}") from None
        if meta.get("application") != self.application:
            raise InputError(f"{path} is not {self.what} (application {meta.get('application')!r}); {self.fix}")
        try:
            version = int(meta.get("schema_version", "0"))
        except ValueError:
            raise InputError(f"{path} has an unreadable schema version {meta.get('schema_version')!r}") from None
        if version > self.schema_version:
            raise InputError(f"{path} has schema version {version}, newer than this landscape's "
                             f"{self.schema_version}; upgrade landscape")
        if version not in self.readable:
            raise InputError(f"{path} has schema version {version}; this landscape reads "
                             f"{', '.join(map(str, self.readable))}")
        return version
