"""Bounds: every number a user gives is checked before any work, and a refusal states the bound.

Argument types (:func:`seed`, :func:`count`, :func:`workers`) refuse at parse time; :func:`check_memory`
refuses what the numbers together would hold, once the problem is known. Workers default to every core
(``$LANDSCAPE_WORKERS`` sets another default) and are at most the cores unless
``$LANDSCAPE_MAX_WORKERS`` allows more: the one rule of every command that evaluates.
"""

from __future__ import annotations

import argparse
import os
from collections.abc import Callable

from landscape.bounds import MAX_SEED, MAX_STARTS, MAX_STEPS
from landscape.errors import InputError

__all__ = ["MAX_SEED", "MAX_STARTS", "MAX_STEPS", "check_memory", "count", "cpu_count", "default_workers",
           "max_workers", "memory_bytes", "seed", "size_text", "workers"]


def _whole(value: str) -> int | None:
    try:
        return int(value)
    except ValueError:
        return None


def cpu_count() -> int:
    """This machine's cores (the default workers of every command)."""
    return os.cpu_count() or 1



WORKERS_ENV, MAX_WORKERS_ENV = "LANDSCAPE_WORKERS", "LANDSCAPE_MAX_WORKERS"
"""Environment variables: the default number of workers, and the most a command may start."""

WORKERS_HELP = (f"local worker processes (default: this machine's cores, or ${WORKERS_ENV}; at most the cores unless "
                f"${MAX_WORKERS_ENV} allows more; results do not depend on it)")


def seed(value: str) -> int:
    """A seed: a whole number from 0 to 2**63 - 1."""
    n = _whole(value)
    if n is None or not 0 <= n <= MAX_SEED:
        raise argparse.ArgumentTypeError(f"seed {value!r}: expected a whole number from 0 to 2**63 - 1")
    return n


def count(what: str, maximum: int, *, minimum: int | None = 1) -> Callable[[str], int]:
    """An argument type for a whole number from ``minimum`` to ``maximum`` (the bound is in the message).

    Args:
        what: What is counted, for the message (``walks``).
        maximum: The most allowed: what memory or time can hold before any work.
        minimum: The least allowed, or ``None`` where the command checks it with its own remedy.
    """
    def parse(value: str) -> int:
        n = _whole(value)
        if n is None:
            raise argparse.ArgumentTypeError(f"{value!r} is not a whole number")
        if minimum is not None and n < minimum:
            raise argparse.ArgumentTypeError(f"{value!r} is not a whole number of at least {minimum}")
        if n > maximum:
            raise argparse.ArgumentTypeError(f"{n:,} {what} is above the {maximum:,} allowed; pass at most {maximum:,}")
        return n

    return parse


def _env_count(name: str) -> int | None:
    n = _whole(os.environ.get(name, ""))
    return n if n is not None and n >= 1 else None


def max_workers() -> int:
    """The most workers a command may start: the cores, or ``$LANDSCAPE_MAX_WORKERS`` (asked for explicitly)."""
    return _env_count(MAX_WORKERS_ENV) or cpu_count()


def default_workers() -> int:
    """The default of ``--workers`` everywhere: ``$LANDSCAPE_WORKERS`` if set, else every core (capped)."""
    return min(_env_count(WORKERS_ENV) or cpu_count(), max_workers())


def workers(value: str) -> int:
    """Worker processes: at least 1, at most :func:`max_workers`."""
    n = _whole(value)
    if n is None or n < 1:
        raise argparse.ArgumentTypeError(f"{value!r} is not a positive whole number of workers")
    most = max_workers()
    if n > most:
        raise argparse.ArgumentTypeError(f"{n} workers is more than the {most} this machine allows (its cores); "
                                         f"set {MAX_WORKERS_ENV}={n} to start more anyway")
    return n


def memory_bytes() -> int | None:
    """This machine's physical memory, or ``None`` where the system does not say."""
    try:
        return os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):
        return None


def check_memory(what: str, needed: float, fix: str) -> None:
    """Refuses work whose results would hold more than half this machine's memory, before it starts.

    Args:
        what: The flags that ask for it, for the message (``--walks 1000000 x --length 200``).
        needed: The bytes it would hold.
        fix: How to ask for less (``pass fewer --walks``).

    Raises:
        InputError: Stating the memory it would take and the bound.
    """
    memory = memory_bytes()
    if memory is not None and needed > memory // 2:
        raise InputError(f"{what} would hold about {size_text(needed)}, over half this machine's "
                         f"{size_text(memory)}; {fix}")


def size_text(n: float) -> str:
    """Bytes as a short human size (``4.1 TB``)."""
    units = ("B", "kB", "MB", "GB", "TB", "PB", "EB")
    i = 0
    while n >= 1000 and i < len(units) - 1:
        n, i = n / 1000, i + 1
    return f"{n:.3g} {units[i]}"
