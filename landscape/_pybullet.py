"""pybullet, imported without its "pybullet build time" banner on stderr.

The banner is printed by the extension's C code as it loads, so it cannot be silenced from
Python's ``sys.stderr``; the file descriptor is pointed at ``/dev/null`` for the import. A
command's stderr then carries only what the command itself says.
"""

from __future__ import annotations

import io
import os
import sys
from types import ModuleType


def _import_quietly() -> ModuleType:
    try:
        fd = sys.stderr.fileno()
    except (AttributeError, OSError, io.UnsupportedOperation):
        import pybullet

        return pybullet
    sys.stderr.flush()
    saved = os.dup(fd)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, fd)
        import pybullet
    finally:
        os.dup2(saved, fd)
        os.close(saved)
        os.close(devnull)
    return pybullet


pb = _import_quietly()
