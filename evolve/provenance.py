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


def uses_mujoco(description: Any) -> bool:
    """Whether a problem's description (or any problem it wraps) simulates under MuJoCo.

    A biped config names its engine only when it is not pybullet (``SimConfig.to_dict``), so
    a pybullet problem's description, and so its cache key, is what it was before MuJoCo.
    """
    if isinstance(description, dict):
        return description.get("engine") == "mujoco" or any(uses_mujoco(v) for v in description.values())
    if isinstance(description, list):
        return any(uses_mujoco(v) for v in description)
    return False


def mujoco_version_of(recorded: dict[str, Any], description: Any) -> str | None:
    """The MuJoCo version a run's bits depend on, which a machine must match to continue it.

    ``None`` for a run that does not use MuJoCo, and for a MuJoCo run from before the version was
    recorded: nothing can say which made it, so it is taken as any.
    """
    return recorded.get("mujoco") if uses_mujoco(description) else None


def fitness_identity(recorded: dict[str, Any] | None = None, description: Any = None) -> dict[str, Any]:
    """What must match for two evaluations to be the same bits: the packages and the numerics floor.

    ``recorded`` is a run's stored versions (``None``: this process). The floor is named only
    when it is not :data:`landscape.numerics.FMA_FLOOR`, the floor of every store and cache
    written before floors were recorded, so those stay valid as they are. MuJoCo's version is
    named for a problem of ``description`` that uses it, and only then (a pybullet result does not
    depend on it).
    """
    v = versions() if recorded is None else recorded
    out: dict[str, Any] = {k: v.get(k) for k in FITNESS_PACKAGES}
    floor = floor_of(v)
    if floor != FMA_FLOOR:
        out["numerics"] = floor
    if uses_mujoco(description):
        out["mujoco"] = v.get("mujoco")
    return out
