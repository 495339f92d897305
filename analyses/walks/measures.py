"""What a walk's fitness series says about the landscape: correlation, neutrality, distance.

Definitions, as the literature gives them:

- **Autocorrelation** (Weinberger 1990): ``r(s) = cov(f_t, f_{t+s}) / var(f)`` over a random
  walk, here estimated as the Pearson correlation of the series with itself ``s`` steps later.
  On a landscape where a step keeps each term of a sum with probability ``1 - k/n``, as random
  replacement of ``k`` of ``n`` loci does on a linear function, ``r(s) = (1 - k/n) ** s``.
- **Correlation length** (Weinberger; Stadler 1996): ``l = -1 / ln |r(1)|``, the number of steps
  over which the correlation falls by ``1/e`` if it decays exponentially (``n / k`` steps, to
  first order, in the example above).
- **Neutrality**: the share of steps whose fitness changes by no more than ``threshold``; and
  the lengths of the runs of consecutive neutral steps (a neutral network's extent along the
  walk).
- **Fitness-distance correlation** (Jones & Forrest 1995): the Pearson correlation between
  fitness and the distance to a reference genome (the known optimum, or a run's best). For a
  maximised fitness, -1 means fitness falls steadily with distance from the reference.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import stats

from landscape.errors import InputError


def autocorrelation(fitness: np.ndarray, max_lag: int) -> np.ndarray:
    """``r(s)`` for ``s = 1 .. max_lag``: the series against itself ``s`` steps later.

    A lag that leaves fewer than 3 pairs, or a constant stretch, gives NaN.

    Raises:
        InputError: On ``max_lag`` below 1.
    """
    if max_lag < 1:
        raise InputError(f"autocorrelation up to lag {max_lag}: expected a lag of 1 or more")
    f = np.asarray(fitness, dtype=float)
    out = np.full(max_lag, np.nan)
    for s in range(1, max_lag + 1):
        a, b = f[:-s], f[s:]
        if len(a) >= 3 and np.ptp(a) > 0 and np.ptp(b) > 0:
            out[s - 1] = float(np.corrcoef(a, b)[0, 1])
    return out


def correlation_length(fitness: np.ndarray) -> float:
    """``-1 / ln |r(1)|``; ``inf`` for a series correlated perfectly, NaN if ``r(1)`` is undefined."""
    (r1,) = autocorrelation(fitness, 1)
    if not np.isfinite(r1):
        return float("nan")
    if abs(r1) >= 1.0:
        return float("inf")
    if r1 == 0.0:
        return 0.0
    return float(-1.0 / np.log(abs(r1)))


@dataclass(frozen=True)
class Neutrality:
    """The neutral steps of a walk.

    Attributes:
        threshold: The largest |change| of fitness counted as neutral.
        share: Share of steps that are neutral.
        runs: Lengths of the runs of consecutive neutral steps, in walk order.
    """

    threshold: float
    share: float
    runs: tuple[int, ...]

    @property
    def longest(self) -> int:
        """The longest neutral run, in steps (0 if there is none)."""
        return max(self.runs, default=0)


def neutrality(fitness: np.ndarray, threshold: float = 0.0) -> Neutrality:
    """The share of steps with ``|f_{t+1} - f_t| <= threshold``, and the neutral runs.

    Raises:
        InputError: On a negative threshold or a series of fewer than 2 values.
    """
    if threshold < 0 or not np.isfinite(threshold):
        raise InputError(f"a neutrality threshold of {threshold}: expected 0 or more")
    f = np.asarray(fitness, dtype=float)
    if len(f) < 2:
        raise InputError("neutrality needs a walk of at least one step")
    neutral = np.abs(np.diff(f)) <= threshold
    runs, n = [], 0
    for x in neutral:
        if x:
            n += 1
        elif n:
            runs.append(n)
            n = 0
    if n:
        runs.append(n)
    return Neutrality(float(threshold), float(neutral.mean()), tuple(runs))


def fitness_distance_correlation(genomes: np.ndarray, fitness: np.ndarray, reference: np.ndarray) -> float:
    """Pearson correlation of fitness with Euclidean distance to ``reference`` (NaN if either is constant).

    Raises:
        InputError: If the reference's length differs from the genomes'.
    """
    g = np.atleast_2d(np.asarray(genomes, dtype=float))
    ref = np.asarray(reference, dtype=float)
    if ref.shape != g.shape[1:]:
        raise InputError(f"a reference genome of {ref.size} genes for genomes of {g.shape[1]}")
    d = np.linalg.norm(g - ref, axis=1)
    f = np.asarray(fitness, dtype=float)
    if len(f) < 3 or np.ptp(d) == 0 or np.ptp(f) == 0:
        return float("nan")
    return float(stats.pearsonr(d, f).statistic)
