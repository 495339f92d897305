"""The uncertainty of a LON's metrics: a bootstrap over its runs.

The runs of a sample are independent, so the sampling distribution of a metric is estimated by
drawing as many runs with replacement, rebuilding the network from the drawn runs' transitions
(a run drawn twice counts twice, as two runs), and recomputing every metric. The 95 % interval
is the percentile interval of the resampled values. A metric whose interval for one space
excludes the other space's value is a difference the sample supports.
"""

from __future__ import annotations

from dataclasses import fields
from typing import Any

import numpy as np

from analyses.lon.identity import trace_of
from analyses.lon.metrics import LonMetrics, lon_metrics
from analyses.lon.sample import LonSample


def bootstrap_metrics(sample: LonSample, precision: int, *, fitness_precision: int | None = None,
                      maximize: bool = True, resamples: int = 200, seed: int = 0) -> dict[str, dict[str, Any]]:
    """Each metric's value on the sample and its 95 % percentile interval over resampled runs.

    Resamples whose runs hold no transition are skipped (and counted).

    Returns:
        ``{metric: {"value", "low", "high"}}`` and ``{"resamples": {"used", "skipped"}}``.
    """
    base = lon_metrics(trace_of(sample, precision, fitness_precision=fitness_precision, maximize=maximize),
                       maximize=maximize)
    rng = np.random.default_rng(seed)
    values: list[LonMetrics] = []
    skipped = 0
    n = len(sample.runs)
    for _ in range(resamples):
        drawn = LonSample(sample.settings, sample.problem, tuple(sample.runs[i] for i in rng.integers(0, n, n)))
        if not any(r.transitions for r in drawn.runs):
            skipped += 1
            continue
        values.append(lon_metrics(trace_of(drawn, precision, fitness_precision=fitness_precision,
                                           maximize=maximize), maximize=maximize))
    out: dict[str, dict[str, Any]] = {}
    for f in fields(LonMetrics):
        x = np.array([getattr(v, f.name) for v in values], dtype=float)
        low, high = (float(np.percentile(x, 2.5)), float(np.percentile(x, 97.5))) if len(x) else (None, None)
        out[f.name] = {"value": getattr(base, f.name), "low": low, "high": high}
    out["resamples"] = {"used": len(values), "skipped": skipped}
    return out
