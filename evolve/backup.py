"""A whole copy of a lineage store, taken even while a run writes it (``landscape backup``).

Copying the ``.db`` by hand can miss what a reader's snapshot held back at the last checkpoint, or
catch a checkpoint half-written; SQLite's online backup copies one committed snapshot instead.
"""

from __future__ import annotations

import os
import sqlite3
import tempfile
from contextlib import closing
from pathlib import Path

from evolve.store import LINEAGE_STORE, open_store
from landscape.errors import InputError


def backup(source: str | Path, target: str | Path) -> Path:
    """Copies a store into a new single file, consistently, even while a run is writing the source.

    SQLite's online backup copies a snapshot of the committed generations into
    ``<target>.<random>.creating``; the copy is checked page by page (``quick_check``), and only a
    whole copy takes the target's name: a damaged source gives no copy at all.

    Raises:
        InputError: If the source is not a store of ours or is damaged, or the target exists
            (nothing is overwritten) or cannot be written.
    """
    src, dst = Path(source), Path(target)
    if dst.exists():
        raise InputError(f"{dst} already exists; a backup never overwrites: choose a new name")
    if not dst.parent.is_dir():
        raise InputError(f"cannot write {dst}: its directory does not exist")
    with closing(open_store(src, mode="read")) as con:
        try:
            fd, name = tempfile.mkstemp(prefix=dst.name + ".", suffix=".creating", dir=dst.parent)
        except OSError as exc:
            raise InputError(f"cannot write {dst}: {exc.strerror}") from None
        os.close(fd)
        tmp = Path(name)
        try:
            _copy(con, src, tmp)
            try:
                os.link(tmp, dst)  # never over a file made meanwhile
            except FileExistsError:
                raise InputError(f"{dst} already exists; a backup never overwrites: choose a new name") from None
            except OSError as exc:
                raise InputError(f"cannot write {dst}: {exc.strerror}") from None
        finally:
            tmp.unlink(missing_ok=True)
    return dst


def _copy(con: sqlite3.Connection, src: Path, tmp: Path) -> None:
    """Backs ``con`` up into ``tmp`` and checks the copy.

    Raises:
        InputError: If the copy cannot be written or is damaged (then so is the source).
    """
    try:
        out = sqlite3.connect(str(tmp))
    except sqlite3.Error as exc:
        raise InputError(f"cannot write {tmp}: {exc}") from None
    try:
        con.backup(out)
        out.execute("PRAGMA journal_mode = DELETE")
        damage = LINEAGE_STORE.damage(out)
    except sqlite3.DatabaseError as exc:
        damage = str(exc)
    finally:
        out.close()
    if damage is not None:
        raise InputError(f"{src} is damaged (SQLite: {damage}); no copy was made: restore {src} from an earlier "
                         "backup")
    open_store(tmp, mode="read").close()  # the copy is a store of ours on its own
