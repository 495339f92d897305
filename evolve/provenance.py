"""The versions of what decides a fitness, stored with every run and keyed into every cache."""

from __future__ import annotations

import platform
from importlib import metadata


def versions() -> dict[str, str]:
    """Versions of Python and of the packages that decide a fitness."""
    out = {"python": platform.python_version(), "machine": platform.machine()}
    for name in ("landscape", "pybullet", "numpy"):
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "unknown"
    return out


FITNESS_PACKAGES = ("pybullet", "numpy")
"""The packages whose versions decide a fitness bit for bit (a cache entry is valid only under them)."""
