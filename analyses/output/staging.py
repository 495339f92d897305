"""Output written whole or not at all: a report's folder, or a file, appears only once it is complete.

A command writes into a hidden temporary sibling (``.NAME.XXXX.partial``) and moves it into place
at the end, so a refusal, an error or Ctrl-C halfway leaves nothing behind: no empty folder, no
half a report. Into an existing folder the finished files are moved one by one (a file of the
same name is replaced, others are kept), as writing straight into it did.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from landscape.errors import InputError


def _existing_ancestor(path: Path) -> Path:
    p = path.absolute().parent
    while not p.exists():
        p = p.parent
    return p


def _merge(source: Path, target: Path) -> None:
    """Moves every entry of ``source`` into ``target`` (an existing folder), replacing same-named files."""
    for entry in source.iterdir():
        dest = target / entry.name
        if entry.is_dir() and dest.is_dir():
            _merge(entry, dest)
            continue
        if dest.is_dir():
            shutil.rmtree(dest)
        os.replace(entry, dest)


@contextmanager
def staged_folder(path: str | Path, *, flag: str = "--out") -> Iterator[Path]:
    """Yields a temporary folder to write the report into; on success it becomes ``path``.

    Raises:
        InputError: If ``path`` is a file, or no temporary folder can be made beside it.
    """
    target = Path(path)
    if target.exists() and not target.is_dir():
        raise InputError(f"cannot write the report into {target}: it is a file; pass another {flag}")
    where = target.absolute().parent if target.absolute().parent.exists() else _existing_ancestor(target)
    try:
        temp = Path(tempfile.mkdtemp(prefix=f".{target.name}.", suffix=".partial", dir=where))
    except OSError as exc:
        raise InputError(f"cannot write the report into {target}: {exc.strerror}; pass another {flag}") from None
    try:
        yield temp
        _publish(temp)
        target.parent.mkdir(parents=True, exist_ok=True)
        if target.is_dir():
            _merge(temp, target)
        else:
            os.replace(temp, target)
    finally:
        shutil.rmtree(temp, ignore_errors=True)


@contextmanager
def staged_file(path: str | Path) -> Iterator[Path]:
    """Yields a temporary path beside ``path`` (same suffix: a figure keeps its format); on success it moves there.

    Raises:
        InputError: If the file's folder does not exist or cannot be written.
    """
    target = Path(path)
    if not target.parent.is_dir():
        raise InputError(f"cannot write {target}: its directory {target.parent} does not exist")
    try:
        fd, name = tempfile.mkstemp(prefix=f".{target.stem}.", suffix=f".partial{target.suffix}", dir=target.parent)
    except OSError as exc:
        raise InputError(f"cannot write {target}: {exc.strerror}") from None
    os.close(fd)
    temp = Path(name)
    try:
        yield temp
        _publish(temp)
        os.replace(temp, target)
    finally:
        temp.unlink(missing_ok=True)


def _umask() -> int:
    """The process's file-creation mask (read by setting it, then set back)."""
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def _publish(path: Path) -> None:
    """Gives a staged folder (and everything in it) or file the modes a plain write would have.

    ``mkdtemp`` and ``mkstemp`` make their folder and file private (0700, 0600); a report is for
    reading, so it gets 0777 / 0666 less the umask (755 / 644 under the usual 022).
    """
    mask = _umask()
    if path.is_dir():
        for folder, _, files in os.walk(path):
            os.chmod(folder, 0o777 & ~mask)
            for name in files:
                f = Path(folder) / name
                if not f.is_symlink():
                    os.chmod(f, os.stat(f).st_mode & 0o777 | (0o666 & ~mask))
    else:
        os.chmod(path, 0o666 & ~mask)
