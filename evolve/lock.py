"""The writer lock of a store: one process writes a store at a time, and a reader can tell if one is.

A writer holds an exclusive advisory lock (``flock``) on ``<store>.lock`` while its connection is
open, and writes its process id into it. The kernel drops the lock when its process dies, even by
SIGKILL, so a killed run can always be resumed, and a run that reads ``running`` while nobody
holds its lock was interrupted. The lock file is named by the store's path (symbolic links
resolved), so a writer also locks the store file itself (:func:`hold_file`): a second writer that
reaches the same file by another name (a hard link) is refused as a second writer. ``flock`` and
SQLite's own (POSIX) locks are independent on Linux and macOS; on NFS, where Linux turns ``flock``
into a POSIX lock, keep stores on a local disk (SQLite advises the same).
"""

from __future__ import annotations

import fcntl
import os
import time
from pathlib import Path

from landscape.errors import InputError

_HELD: dict[str, int] = {}  # resolved store path -> lock file descriptor (one writer per store)
_FILES: dict[str, int] = {}  # the same key -> a descriptor of the store file, holding its flock


def lock_path(store: Path) -> Path:
    """The lock file beside a store."""
    return Path(str(store.resolve()) + ".lock")


def acquire(store: Path) -> str:
    """Takes the writer lock of a store; returns the key that :func:`release` takes.

    Raises:
        InputError: If this process or another one already writes the store, or the lock file
            cannot be made.
    """
    key = str(store.resolve())
    if key in _HELD:
        raise InputError(f"{store} is already open for writing in this process; close that connection first")
    while True:
        fd = _locked(store, key + ".lock")
        try:
            same = os.path.samestat(os.fstat(fd), os.stat(key + ".lock"))
        except FileNotFoundError:
            same = False
        if same:
            break
        os.close(fd)  # its holder removed it as we waited for it: lock the file that has the name now
    os.ftruncate(fd, 0)
    os.pwrite(fd, str(os.getpid()).encode(), 0)
    _HELD[key] = fd
    return key


def _locked(store: Path, name: str) -> int:
    """A descriptor of the lock file, exclusively locked.

    Raises:
        InputError: If another process holds it, or it cannot be made.
    """
    try:
        fd = os.open(name, os.O_RDWR | os.O_CREAT, 0o644)
    except OSError as exc:
        raise InputError(f"cannot write beside {store}: {exc.strerror}; check the directory exists and is "
                         "writable") from None
    for attempt in range(20):  # a reader's status probe (being_written) holds the lock for microseconds
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            return fd
        except BlockingIOError:
            if attempt < 19:
                time.sleep(0.005)
    holder = os.pread(fd, 32, 0).decode(errors="replace").strip() or "another"
    os.close(fd)
    raise InputError(f"{store} is being written by process {holder}; wait for it to finish or stop it, "
                     "then pass --resume")


def hold_file(key: str, store: Path) -> None:
    """Locks the store file itself for the writer that holds ``key`` (again after it is replaced).

    The descriptor is closed by :func:`release`, after the writer's SQLite connection (closing a
    descriptor of a file drops the POSIX locks SQLite holds on it in this process).

    Raises:
        InputError: If another process writes the same file under another name.
    """
    try:
        fd = os.open(store, os.O_RDONLY)
    except OSError as exc:
        raise InputError(f"cannot open {store}: {exc.strerror}") from None
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        holder = _flock_holder(os.fstat(fd)) or "another"
        os.close(fd)
        raise InputError(f"{store} is the same file as a store being written by process {holder} under another "
                         "name (a hard link); a store has one writer at a time: wait for it to finish or stop it, "
                         "then pass --resume") from None
    old = _FILES.get(key)
    _FILES[key] = fd
    if old is not None:  # the file it held was replaced (--force): hold the new one only
        os.close(old)


def _flock_holder(st: os.stat_result) -> str | None:
    """The process holding a flock on a file, from Linux's ``/proc/locks`` (``None`` elsewhere)."""
    inode = f"{os.major(st.st_dev):02x}:{os.minor(st.st_dev):02x}:{st.st_ino}"
    try:
        lines = Path("/proc/locks").read_text().splitlines()
    except OSError:
        return None
    for line in lines:
        fields = line.split()
        if "FLOCK" in fields and inode in fields and "->" not in fields:
            return fields[fields.index(inode) - 1]
    return None


def release(key: str) -> None:
    """Releases a lock :func:`acquire` took, removing its file first (nothing is left beside the store)."""
    fd = _FILES.pop(key, None)
    if fd is not None:
        os.close(fd)
    held = _HELD.pop(key)
    try:
        if os.path.samestat(os.fstat(held), os.stat(key + ".lock")):
            os.unlink(key + ".lock")  # still ours, and locked: nobody else can be holding it
    except OSError:
        pass  # gone already, or a read-only folder: the lock is released all the same
    finally:
        os.close(held)


def being_written(store: Path) -> bool:
    """Whether a process (this one included) holds the store's writer lock; never creates the lock file."""
    path = lock_path(store)
    try:
        fd = os.open(path, os.O_RDONLY)
    except FileNotFoundError:
        return False
    try:
        fcntl.flock(fd, fcntl.LOCK_SH | fcntl.LOCK_NB)
    except BlockingIOError:
        return True
    finally:
        os.close(fd)  # closing also drops the shared lock, if it was taken
    return False


def check_no_writer(store: Path) -> None:
    """Refuses a store another process writes, by this name or another (a hard link); takes no lock.

    A resume that finds nothing to do writes nothing, so it never takes the writer lock; it must
    still not report a store "completed" while a writer may be extending it. Call it before opening
    a reader of the store (probing the file's own lock closes a descriptor of it, which would drop
    the POSIX locks a connection of this process holds on it).

    Raises:
        InputError: Naming the writer's process, as :func:`acquire` and :func:`hold_file` do.
    """
    if being_written(store):
        holder = os.pread(fd := os.open(lock_path(store), os.O_RDONLY), 32, 0).decode(errors="replace").strip()
        os.close(fd)
        raise InputError(f"{store} is being written by process {holder or 'another'}; wait for it to finish or stop "
                         "it, then pass --resume")
    try:
        fd = os.open(store, os.O_RDONLY)
    except OSError:
        return  # missing or unreadable: the store's opening says so
    try:
        fcntl.flock(fd, fcntl.LOCK_SH | fcntl.LOCK_NB)
    except BlockingIOError:
        holder = _flock_holder(os.fstat(fd)) or "another"
        raise InputError(f"{store} is the same file as a store being written by process {holder} under another "
                         "name (a hard link); a store has one writer at a time: wait for it to finish or stop it, "
                         "then pass --resume") from None
    finally:
        os.close(fd)
