"""Empirical distribution functions of a measure per group (final bests per run set, say).

An ECDF shows every run rather than a median: ``F(t)`` is the share of a group's values at or below
``t``. The values come from scipy's ``ecdf``; the band is Dvoretzky-Kiefer-Wolfowitz's,
``sqrt(ln(2 / (1 - confidence)) / (2 n))`` either side, which holds for the whole curve at once (a
pointwise interval would not, and scipy's is undefined at the ends).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
from scipy import stats

from analyses.stats import validate


@dataclass(frozen=True)
class ECDF:
    """The empirical distribution of one group's values.

    Attributes:
        name: The group.
        n: Its number of values.
        values: The distinct values, ascending.
        probabilities: ``F`` at each of them (the share of values at or below).
        band: Half-width of the simultaneous ``confidence`` band (DKW).
        confidence: Level of the band.
    """

    name: str
    n: int
    values: tuple[float, ...]
    probabilities: tuple[float, ...]
    band: float
    confidence: float

    def at(self, t: float | Sequence[float] | np.ndarray) -> np.ndarray:
        """``F(t)``: the share of values at or below each ``t``."""
        i = np.searchsorted(np.asarray(self.values), np.asarray(t, dtype=float), side="right")
        return np.concatenate([[0.0], self.probabilities])[i]

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready."""
        return asdict(self)


def ecdf(values: Sequence[float] | np.ndarray, *, name: str = "", confidence: float = 0.95) -> ECDF:
    """The ECDF of ``values`` with its DKW band.

    Raises:
        InputError: Fewer than 2 values, a non-finite value, or a confidence outside (0, 1).
    """
    x = validate.sample(values, f"group {name!r}" if name else "values")
    level = validate.probability(confidence, "confidence")
    cdf = stats.ecdf(x).cdf
    return ECDF(name=name, n=len(x), values=tuple(float(v) for v in cdf.quantiles),
                probabilities=tuple(float(v) for v in cdf.probabilities),
                band=float(np.sqrt(np.log(2 / (1 - level)) / (2 * len(x)))), confidence=level)


def ecdfs(groups: Mapping[str, Sequence[float] | np.ndarray], *, confidence: float = 0.95) -> tuple[ECDF, ...]:
    """The ECDF of each group, in the order given."""
    return tuple(ecdf(v, name=k, confidence=confidence) for k, v in groups.items())
