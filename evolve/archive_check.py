"""An archive that cannot be misread: its digests, recorded when it is written and checked by every reader.

An archive (:mod:`evolve.archive`) is committed data, read by every command that reads a store. A
damaged one (a page overwritten, the file cut short, a bit flipped, a row removed) must be refused,
not read as a shorter or different run. Two digests guard it:

* ``DIGESTS``, a file in the archive's folder (committed with it), holds one line an archive,
  ``<SHA-256 of the file's bytes>  <file name>``, the format of ``sha256sum`` (so ``sha256sum -c
  DIGESTS`` in the folder checks them without this toolkit). Any change to a byte is refused.
  Archives written before digests existed get their line without being rewritten
  (:func:`record_digest`, from ``landscape study digest`` or ``study run``, after SQLite checks
  every page and the study its run).
* ``meta.archive_digest``, inside every archive written since (:func:`content_digest`): the
  SHA-256 of every table's rows but that one, so an archive copied away from its folder is still
  checked (a change that leaves every row as it was, in a page's unused bytes, is not seen there).

An archive that has neither (written by an older version and not yet recorded) is checked by
SQLite page by page and by its size, which catches a damaged page or a cut file but not a removed
row. Nothing here writes to an archive; ``DIGESTS`` is replaced whole, under a lock on its folder.
"""

from __future__ import annotations

import fcntl
import hashlib
import os
import re
import sqlite3
from pathlib import Path

from landscape.errors import InputError

MANIFEST = "DIGESTS"
"""The file, in an archive folder, that holds each archive's SHA-256."""

DIGEST_KEY = "archive_digest"
"""The ``meta`` key of an archive's own content digest."""

_LINE = re.compile(r"([0-9a-f]{64}) [ *](.+)")


def file_sha256(path: Path) -> str:
    """The SHA-256 of a file's bytes."""
    h = hashlib.sha256()
    with path.open("rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def recorded(folder: Path) -> dict[str, str]:
    """The digests ``DIGESTS`` records in a folder, by file name (empty if it has none).

    Raises:
        InputError: If a line is not ``<sha256>  <name>``.
    """
    path = folder / MANIFEST
    try:
        text = path.read_text()
    except FileNotFoundError:
        return {}
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read {path}: {exc}") from None
    out = {}
    for n, line in enumerate(text.splitlines(), 1):
        match = _LINE.fullmatch(line)
        if match is None:
            raise InputError(f"{path} line {n} is not '<sha256>  <file name>' ({line[:60]!r}); restore it from git")
        out[match.group(2)] = match.group(1)
    return out


def recorded_digest(path: Path) -> str | None:
    """The SHA-256 the folder's ``DIGESTS`` records for a file, or ``None``."""
    return recorded(path.parent).get(path.name)


def check_bytes(path: Path, digest: str) -> None:
    """Refuses a file whose bytes are not those recorded.

    Raises:
        InputError: Naming the file and how to get it back.
    """
    if file_sha256(path) != digest:
        raise InputError(f"{path} is damaged: its SHA-256 is not the one {path.parent / MANIFEST} records for it "
                         f"(a changed, cut or lengthened file); it was not read: restore it from git or a backup")


def check_size(path: Path) -> None:
    """Refuses an SQLite file whose size is not the whole number of pages its header says it has.

    Raises:
        InputError: If the file is cut short or lengthened.
    """
    with path.open("rb") as f:
        header = f.read(100)
    if len(header) < 100 or header[:16] != b"SQLite format 3\x00":
        return  # not SQLite at all: the kind check says so
    page = int.from_bytes(header[16:18], "big")
    page = 65536 if page == 1 else page
    pages, changes, valid_for = (int.from_bytes(header[i:i + 4], "big") for i in (28, 24, 92))
    size = path.stat().st_size
    expected = pages * page if pages and changes == valid_for else None
    if size % page or (expected is not None and size != expected):
        raise InputError(f"{path} is damaged: it is {size:,} bytes, not the {expected or 'whole number of'} "
                         f"{'bytes' if expected else f'{page}-byte pages'} its header says; it was not read: "
                         "restore it from git or a backup")


def content_digest(con: sqlite3.Connection) -> str:
    """The SHA-256 of every table's definition and rows (in key order), but ``meta.archive_digest`` itself."""
    h = hashlib.sha256()
    tables = con.execute("SELECT name, sql FROM sqlite_master WHERE type = 'table' ORDER BY name").fetchall()
    for name, sql in tables:
        h.update(repr((name, sql)).encode())
        width = len(con.execute(f'PRAGMA table_info("{name}")').fetchall())
        where = f" WHERE key != '{DIGEST_KEY}'" if name == "meta" else ""
        order = ", ".join(str(i) for i in range(1, width + 1))
        for row in con.execute(f'SELECT * FROM "{name}"{where} ORDER BY {order}'):
            h.update(repr(row).encode())
    return h.hexdigest()


def check_content(path: Path, con: sqlite3.Connection) -> None:
    """Refuses an archive whose rows are not those its ``meta.archive_digest`` was made of, or a damaged page.

    Raises:
        InputError: Naming the archive and how to get it back.
    """
    try:
        row = con.execute("SELECT value FROM meta WHERE key = ?", (DIGEST_KEY,)).fetchone()
        pages = con.execute("PRAGMA quick_check").fetchall()
        changed = row is not None and content_digest(con) != row[0]
    except sqlite3.DatabaseError as exc:
        raise InputError(f"{path} is damaged (SQLite: {exc}); it was not read: restore it from git or a "
                         "backup") from None
    if pages != [("ok",)]:
        raise InputError(f"{path} is damaged (SQLite: {pages[0][0] if pages else 'no answer'}); it was not read: "
                         "restore it from git or a backup")
    if changed:
        raise InputError(f"{path} is damaged: its rows are not those its {DIGEST_KEY} was made of (a row changed "
                         "or removed); it was not read: restore it from git or a backup")


def record_digest(path: Path, *, replace: bool = False) -> bool:
    """Records an archive's SHA-256 in its folder's ``DIGESTS``; returns whether a line was added or changed.

    A line already there is kept unless ``replace`` (a new archive of that name was just written):
    recording never overrules the digest an archive was committed with. The manifest is written
    whole under a temporary name and renamed, while a lock on the folder keeps a second recorder
    out, so a kill leaves the old manifest or the new one.
    """
    folder = path.parent
    digest = file_sha256(path)
    fd = os.open(folder, os.O_RDONLY)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        lines = recorded(folder)
        if lines.get(path.name) == digest or (path.name in lines and not replace):
            return False
        lines[path.name] = digest
        tmp = folder / f".{MANIFEST}.{os.getpid()}.tmp"
        try:
            with tmp.open("w") as f:
                f.writelines(f"{d}  {name}\n" for name, d in sorted(lines.items()))
                f.flush()
                os.fsync(f.fileno())
            os.replace(tmp, folder / MANIFEST)
            os.fsync(fd)
        finally:
            tmp.unlink(missing_ok=True)
        return True
    finally:
        os.close(fd)  # drops the lock
