"""The versions of what decides a fitness, stored with every run and keyed into every cache."""

from __future__ import annotations

import contextlib
import platform
from importlib import metadata
from typing import Any

from landscape.numerics import FMA_FLOOR, floor_of, numerics_floor


def versions() -> dict[str, str]:
    """Versions of Python and of the packages that decide a fitness, and the numerics floor."""
    out = {"python": platform.python_version(), "machine": platform.machine(), "numerics": numerics_floor()}
    for name in ("landscape", "pybullet", "numpy"):
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "unknown"
    with contextlib.suppress(metadata.PackageNotFoundError):  # the optional engine, recorded where installed
        out["mujoco"] = metadata.version("mujoco")
    return out


FITNESS_PACKAGES = ("pybullet", "numpy")
"""The packages whose versions decide a fitness bit for bit (a cache entry is valid only under them)."""


def fitness_identity(recorded: dict[str, Any] | None = None) -> dict[str, Any]:
    """What must match for two evaluations to be the same bits: the packages and the numerics floor.

    ``recorded`` is a run's stored versions (``None``: this process). The floor is named only
    when it is not :data:`landscape.numerics.FMA_FLOOR`, the floor of every store and cache
    written before floors were recorded, so those stay valid as they are.
    """
    v = versions() if recorded is None else recorded
    out: dict[str, Any] = {k: v.get(k) for k in FITNESS_PACKAGES}
    floor = floor_of(v)
    if floor != FMA_FLOOR:
        out["numerics"] = floor
    return out
