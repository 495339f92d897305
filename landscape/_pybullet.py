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
import io
import os
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from types import ModuleType
from typing import TextIO

try:
    _libc: ctypes.CDLL | None = ctypes.CDLL(None)
except OSError:  # pragma: no cover (a platform without a C library to load)
    _libc = None


@contextmanager
def silenced(stream: TextIO) -> Iterator[None]:
    """Points ``stream``'s file descriptor at ``/dev/null`` while the block runs.

    A stream without a file descriptor (pytest's capture, a StringIO) is left as it is: C code
    writes to the process's descriptors, not to it.
    """
    try:
        fd = stream.fileno()
    except (AttributeError, OSError, io.UnsupportedOperation, ValueError):
        yield
        return
    stream.flush()
    saved = os.dup(fd)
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
    with silenced(sys.stderr):
        import pybullet
    return pybullet


pb = _import_quietly()
