"""The bootstrap interval of a median, as every landscape measure on the biped reports it.

One definition for every report: scipy's percentile bootstrap (2000 resamples, seeded) of the
median. Under 3 values there is no interval; when all values are equal the interval is that
value (scipy would fail on a degenerate sample).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from scipy import stats

RESAMPLES = 2000


def median_interval(values: Sequence[float] | np.ndarray, seed: int = 0,
                    confidence: float = 0.95) -> tuple[float | None, float | None]:
    """The ``confidence`` percentile-bootstrap interval of the median of ``values``.

    Returns:
        ``(low, high)``, or ``(None, None)`` with fewer than 3 values.
    """
    x = np.asarray(values, dtype=float)
    if len(x) < 3:
        return None, None
    if np.ptp(x) == 0:
        return float(x[0]), float(x[0])
    ci = stats.bootstrap((x,), np.median, n_resamples=RESAMPLES, method="percentile", confidence_level=confidence,
                         random_state=np.random.default_rng(seed)).confidence_interval
    return float(ci.low), float(ci.high)
