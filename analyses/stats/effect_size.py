"""An effect size with its bootstrap interval, the form every comparison reports its effect in.

One interval for every effect: scipy's BCa bootstrap (2000 resamples, seeded), which covered the
true A12 nearer its nominal 95 % than the percentile bootstrap did at 5 to 30 runs a group
(``docs/statistics.md`` gives the coverages measured). When every resample gives the same value
(complete separation, A12 = 0 or 1), BCa is undefined and the interval is that value, marked
``degenerate``: a reader then knows the interval says nothing about the effect's uncertainty. Should
BCa be undefined on resamples that still vary (a flat jackknife), the percentile interval is given.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
from scipy import stats

RESAMPLES = 2000


@dataclass(frozen=True)
class EffectSize:
    """An effect's estimate and its bootstrap interval.

    Attributes:
        name: ``A12`` (Vargha-Delaney, two groups) or ``r_rb`` (matched-pairs rank-biserial).
        estimate: The effect on the sample.
        low: Low end of the interval.
        high: High end of the interval.
        confidence: The interval's level (0.95).
        method: ``BCa``; ``degenerate`` when every resample gave the estimate; ``percentile`` when
            BCa was undefined on resamples that varied.
    """

    name: str
    estimate: float
    low: float
    high: float
    confidence: float
    method: str

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready."""
        return asdict(self)


def bootstrap_effect(name: str, data: tuple[np.ndarray, ...], statistic: Callable[..., Any], *,
                     confidence: float, seed: int) -> EffectSize:
    """The BCa interval of ``statistic`` over ``data`` (each array resampled on its own).

    Args:
        name: The effect's name.
        data: The samples; ``statistic(*data, axis=-1)`` must be vectorised over resamples.
        statistic: The effect.
        confidence: Level of the interval.
        seed: Seed of the resampling.
    """
    estimate = float(statistic(*data, axis=-1))
    with warnings.catch_warnings():
        # scipy warns when BCa is undefined on a degenerate bootstrap distribution; that case is handled below
        warnings.simplefilter("ignore", category=stats.DegenerateDataWarning)
        warnings.simplefilter("ignore", category=RuntimeWarning)
        result = stats.bootstrap(data, statistic, n_resamples=RESAMPLES, method="BCa", vectorized=True,
                                 confidence_level=confidence, rng=np.random.default_rng(seed))
    low, high = float(result.confidence_interval.low), float(result.confidence_interval.high)
    if np.isfinite(low) and np.isfinite(high):
        return EffectSize(name, estimate, low, high, confidence, "BCa")
    resampled = result.bootstrap_distribution
    if np.ptp(resampled) == 0:
        return EffectSize(name, estimate, estimate, estimate, confidence, "degenerate")
    # BCa undefined on a distribution that still varies (the jackknife is flat): its percentile interval
    tail = (1 - confidence) / 2
    low, high = np.quantile(resampled, [tail, 1 - tail])
    return EffectSize(name, estimate, float(low), float(high), confidence, "percentile")
