"""pybullet, without the lines its C code prints: the build banner, and the solver switch.

Pybullet's C code prints a "pybullet build time" banner on stderr as it loads, and two lines
on stdout each time a world switches to the MLCP solver (every evaluation under
``SimConfig(solver="dantzig")``). Neither can be silenced from Python's ``sys.stdout`` or
``sys.stderr``, so the file descriptor is pointed at ``/dev/null`` around the call, and the C
library's buffers are flushed before it is pointed back, so that nothing buffered escapes later.
A command's output then carries only what the command itself says.
"""

from __future__ import annotations

import ctypes
import os
import sys
from collections.abc import Iterator
from contextlib import contextmanager, suppress
from types import ModuleType

try:
    _libc: ctypes.CDLL | None = ctypes.CDLL(None)
except OSError:  # pragma: no cover (a platform without a C library to load)
    _libc = None


@contextmanager
def silenced(fd: int) -> Iterator[None]:
    """Points file descriptor ``fd`` (1 for stdout, 2 for stderr) at ``/dev/null`` while the block runs.

    What C code writes goes to the process's descriptors, whatever Python's ``sys.stdout`` is,
    so the descriptor itself is swapped. The C library's buffers are flushed before the swap (so
    that earlier output is not lost) and after it (so that nothing written inside escapes later).
    A descriptor is the process's, not a thread's: this is for the one simulation a process runs
    at a time (each pool or Dask worker is its own single-threaded process).
    """
    for stream in (sys.stdout, sys.stderr):
        with suppress(AttributeError, OSError, ValueError):
            stream.flush()
    if _libc is not None:
        _libc.fflush(None)
    try:
        saved = os.dup(fd)
    except OSError:  # no such descriptor (a daemon without stdout): nothing to silence
        yield
        return
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, fd)
        yield
    finally:
        if _libc is not None:
            _libc.fflush(None)
        os.dup2(saved, fd)
        os.close(saved)
        os.close(devnull)


def _import_quietly() -> ModuleType:
    with silenced(2):
        import pybullet
    return pybullet


pb = _import_quietly()
