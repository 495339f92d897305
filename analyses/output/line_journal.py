"""An append-only file of JSON lines, one a finished piece of a long study, that survives a kill and a fresh machine.

A study of many hours (``test-bypass`` on the smoothed biped, the replication's matched null) is
longer than a session of the project's machine, and its evaluation cache is scratch, lost with
the machine. Each finished piece is appended as one JSON line, flushed and synced before the next
piece starts, small enough to commit as it grows; a study started again reads the pieces it holds
instead of computing them, and loses at most the piece in progress. A last line cut by a kill is
dropped at the next append. Numbers go through ``json`` (``repr``'s shortest round-trip digits), so
a resumed study gives the same bits as one run through.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from landscape.errors import InputError


class LineJournal:
    """The whole lines of a journal file, by key, read once; each new one appended as it finishes.

    Args:
        path: The file (created on the first append).
        version: The line format; a line of another is refused.
        what: What the journal holds, for the refusal (``a test-bypass journal``).
        fields: Fields every line must have besides ``version`` and ``key``.
        flag: The flag that names the file, for the refusal's advice.

    Raises:
        InputError: When the file holds a line that is not a line of this journal.
    """

    def __init__(self, path: str | Path, *, version: int, what: str, fields: set[str], flag: str) -> None:
        self.path = Path(path)
        self.version = version
        self.lines: dict[str, dict[str, Any]] = {}
        self._whole: int | None = None  # the length of the file's whole lines, when a cut line follows them
        if self.path.is_dir():
            raise InputError(f"{self.path} is a folder: give {flag} a file (it is created on the first line)")
        folder = self.path.parent
        while not folder.exists():  # the first line creates the missing folders: the nearest that exists must take them
            folder = folder.parent
        if not folder.is_dir() or not os.access(folder, os.W_OK | os.X_OK):
            raise InputError(f"cannot write {self.path}: {folder} is not a writable folder; give {flag} a file in one")
        if self.path.exists():
            for n, line in enumerate(self._complete(), start=1):
                try:
                    record = json.loads(line)
                    ok = record.get("version") == version and {"key", *fields} <= record.keys()
                except (json.JSONDecodeError, AttributeError):
                    ok = False
                if not ok:
                    raise InputError(f"{self.path} line {n} is not {what} line (version {version}): give another "
                                     f"{flag}")
                self.lines[record["key"]] = record

    def _complete(self) -> Iterator[str]:
        """The file's whole lines; a last line cut by a kill is dropped at the first append."""
        data = self.path.read_bytes()
        whole = data[: data.rfind(b"\n") + 1]
        if len(whole) < len(data):
            self._whole = len(whole)
        yield from (line for line in whole.decode(errors="replace").split("\n") if line.strip())

    def append(self, key: str, record: dict[str, Any]) -> None:
        """Appends a finished piece under ``key``, durable before this returns."""
        record = {"version": self.version, "key": key, **record}
        self.path.parent.mkdir(parents=True, exist_ok=True)
        if self._whole is not None:
            os.truncate(self.path, self._whole)
            self._whole = None
        with self.path.open("a") as f:
            f.write(json.dumps(record, sort_keys=True) + "\n")
            f.flush()
            os.fsync(f.fileno())
        self.lines[key] = record
