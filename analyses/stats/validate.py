"""The checks every statistic makes of its input, so that bad input fails in one clear line.

A statistic of fewer than 2 values, of NaN or infinite values, or at a level outside its range has
no honest answer; each raises :class:`landscape.errors.InputError` naming the argument and the fix,
rather than a numpy warning or a NaN that a report would print as a number.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal, get_args

import numpy as np

from landscape.errors import InputError

Alternative = Literal["greater", "less", "two-sided"]
ALTERNATIVES: tuple[str, ...] = get_args(Alternative)


def sample(values: Sequence[float] | np.ndarray, name: str, *, minimum: int = 2) -> np.ndarray:
    """``values`` as a 1-D float array of at least ``minimum`` finite numbers.

    Raises:
        InputError: Not 1-D, too few values, or a NaN or infinite value.
    """
    try:
        x = np.asarray(values, dtype=float)
    except (TypeError, ValueError) as e:
        raise InputError(f"{name} must be a sequence of numbers ({e})") from None
    if x.ndim != 1:
        raise InputError(f"{name} must be a flat sequence of numbers, not an array of shape {x.shape}")
    if len(x) < minimum:
        raise InputError(f"{name} has {len(x)} value(s); a comparison needs at least {minimum}")
    bad = np.flatnonzero(~np.isfinite(x))
    if len(bad):
        raise InputError(f"{name} holds {x[bad[0]]} at position {bad[0]}; drop or replace non-finite values first")
    return x


def probability(value: float, name: str, *, high: float = 1.0) -> float:
    """``value`` checked to lie strictly between 0 and ``high`` (a level, a power, a confidence).

    Raises:
        InputError: Not a number in (0, high).
    """
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a number in (0, {high:g}), not {value!r}") from None
    if not 0.0 < v < high:
        raise InputError(f"{name} must lie strictly between 0 and {high:g}, not {value!r}")
    return v


def alternative(value: str) -> Alternative:
    """``value`` checked to be one of scipy's alternatives.

    Raises:
        InputError: Anything else.
    """
    if value not in ALTERNATIVES:
        raise InputError(f"alternative must be one of {', '.join(ALTERNATIVES)}, not {value!r}")
    return value  # type: ignore[return-value]


def names(value: Sequence[str]) -> tuple[str, str]:
    """Two group names, as given.

    Raises:
        InputError: Not exactly two.
    """
    pair = tuple(str(v) for v in value)
    if len(pair) != 2 or isinstance(value, str):
        raise InputError(f"names must be two group names such as ('set 2', 'set 1'), not {value!r}")
    return pair  # type: ignore[return-value]
