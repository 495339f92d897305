"""Is this SQLite file ours, and of which schema: one answer for lineage stores and caches alike.

Every SQLite file this toolkit writes has a ``meta(key, value)`` table with ``application`` (what
kind of file it is) and ``schema_version``. :class:`FileKind` names one kind and the schema
versions this code reads; :meth:`FileKind.check` refuses, in one line that names the fix, a file
that is another kind, corrupt, or of a schema it cannot read; :meth:`FileKind.create` writes the
meta table of a new file.
"""

from __future__ import annotations

import sqlite3
from dataclasses import dataclass
from pathlib import Path

from landscape.errors import InputError


@dataclass(frozen=True)
class FileKind:
    """One kind of SQLite file of ours.

    Attributes:
        application: The ``meta.application`` value (``landscape-lineage``).
        what: How a message names it, with its article (``a landscape lineage store``).
        fix: What a message tells the user to do instead (``pass another --db``).
        schema_version: The version new files are written with.
        readable: Every version this code reads (older ones included).
    """

    application: str
    what: str
    fix: str
    schema_version: int
    readable: tuple[int, ...]

    def create(self, con: sqlite3.Connection, schema: str) -> None:
        """Writes the tables of a new file and its meta rows, in one transaction."""
        with con:
            con.executescript(schema)
            con.executemany("INSERT INTO meta VALUES (?, ?)",
                            [("application", self.application), ("schema_version", str(self.schema_version))])

    def check(self, con: sqlite3.Connection, path: Path) -> int:
        """Checks that the file is of this kind and of a readable schema; returns its schema version.

        Raises:
            InputError: Naming what the file is instead, and what to do.
        """
        try:
            tables = {r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
        except sqlite3.DatabaseError:
            raise InputError(f"{path} is not an SQLite database (corrupt or another kind of file); "
                             f"{self.fix}") from None
        if "meta" not in tables:
            raise InputError(f"{path} is not {self.what} (no meta table); {self.fix}")
        try:
            meta = dict(con.execute("SELECT key, value FROM meta").fetchall())
        except sqlite3.DatabaseError:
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
