"""What every report's ``summary.json`` says about how it was made: command, machine, versions, stores.

A report is read long after it was made, often on another machine, so each summary carries the
facts a reader needs to make it again or to doubt it: the command line, the machine, the versions
of the packages the analysis ran on, and the lineage stores it read with their runs' seeds and GA.
The command and the stores are recorded as the command runs (:func:`running`, :func:`read_stores`,
called by the CLI), so no report writer has to pass them down; :class:`ReportFolder` adds them to
any summary that does not state them itself.
"""

from __future__ import annotations

import os
import platform
import shlex
import sqlite3
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from contextvars import ContextVar
from importlib import metadata
from pathlib import Path
from typing import Any

ANALYSIS_PACKAGES = ("landscape", "pybullet", "numpy", "scipy", "pandas", "matplotlib", "networkx", "scikit-learn",
                     "statsmodels", "cma")
"""The packages whose versions a report states (those that decide a fitness, and those that analyse it)."""

_command: ContextVar[tuple[str, ...] | None] = ContextVar("command", default=None)
_stores: ContextVar[tuple[str, ...]] = ContextVar("stores", default=())


@contextmanager
def running(argv: Sequence[str]) -> Iterator[None]:
    """Records the command line (after ``landscape``) while the command runs; forgets its stores after."""
    command, stores = _command.set(tuple(argv)), _stores.set(())
    try:
        yield
    finally:
        _command.reset(command)
        _stores.reset(stores)


def read_stores(paths: Sequence[str | Path]) -> None:
    """Notes the lineage stores the running command reads (each once, in order)."""
    held = _stores.get()
    _stores.set(held + tuple(str(p) for p in dict.fromkeys(map(str, paths)) if str(p) not in held))


def machine() -> str:
    """The machine in one line: cores, system, Python."""
    return f"{os.cpu_count()} cores, {platform.system()} {platform.machine()}, Python {platform.python_version()}"


def package_versions() -> dict[str, str]:
    """Versions of Python and of :data:`ANALYSIS_PACKAGES` (``not installed`` for one that is not)."""
    out = {"python": platform.python_version()}
    for name in ANALYSIS_PACKAGES:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "not installed"
    return out


def _simulated(description: dict[str, Any]) -> bool | None:
    """Whether a run's problem is a simulation (``None``: it cannot be rebuilt here to ask)."""
    from landscape.errors import InputError
    from landscape.problem import Simulated
    from landscape.registry import physics_of, rebuild

    if physics_of(description) is not None:  # the biped, known without building it
        return True
    try:
        return isinstance(rebuild(description), Simulated)
    except (InputError, ValueError, TypeError):
        return None


def _store_facts(paths: Sequence[str]) -> tuple[list[dict[str, Any]], dict[str, Any] | None]:
    """Each store's runs (run, seed, problem) and the one GA they share (None when they differ)."""
    from evolve.lineage import Lineage

    stores, gas = [], []
    for p in paths:
        try:
            with Lineage(p) as lin:
                runs = lin.runs()
                stores.append({"store": p, "runs": [{"run": int(r.run), "seed": int(r.seed), "problem": r.problem,
                                                     "simulated": _simulated(lin.problem(int(r.run)))}
                                                    for r in runs.itertuples()]})
                gas += [lin.ga(int(r)) for r in runs["run"]]
        except (sqlite3.Error, OSError, ValueError):  # a store gone or changed since it was read: stated, not fatal
            stores.append({"store": p, "runs": "could not be read when the report was written"})
    shared = gas[0] if gas and all(g == gas[0] for g in gas) else None
    return stores, shared


def provenance() -> dict[str, Any]:
    """The facts of the running command: ``command``, ``machine``, ``versions``, and its ``stores`` and ``ga``."""
    out: dict[str, Any] = {"machine": machine(), "versions": package_versions()}
    argv = _command.get()
    if argv is not None:
        out["command"] = "landscape " + shlex.join(argv)
    paths = _stores.get()
    if paths:
        stores, ga = _store_facts(paths)
        out["stores"] = [s["store"] for s in stores]
        out["store_runs"] = stores
        if ga is not None:
            out["ga"] = ga
    return out


def with_provenance(summary: Any) -> Any:
    """The summary with the provenance keys it does not state itself added after its own (a non-dict is kept)."""
    if not isinstance(summary, dict):
        return summary
    return {**summary, **{k: v for k, v in provenance().items() if k not in summary}}
