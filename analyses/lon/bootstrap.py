"""The uncertainty of a LON's metrics: a bootstrap over its runs.

The runs of a sample are independent, so the sampling distribution of a metric is estimated by
drawing as many runs with replacement, rebuilding the network from the drawn runs' transitions,
and recomputing every metric. A run drawn twice stands for two runs: the optima only it reached
are renamed in its second copy (the nodes it shares with other runs keep their names; see
:func:`analyses.lon.identity.trace_of`), since a second fresh run would have found optima of its
own; copied as they are, a repeated run would add none and every count would be biased low. The
95 % interval is the percentile interval of the resampled values; a difference between two
spaces whose interval excludes 0 is one the runs support.
"""

from __future__ import annotations

from dataclasses import fields
from typing import Any

import numpy as np

from analyses.lon.identity import Naming, trace_of
from analyses.lon.metrics import LonMetrics, lon_metrics
from analyses.lon.sample import LonSample


def resampled_metrics(sample: LonSample, identity: int | Naming, *, fitness_precision: int | None = None,
                      maximize: bool = True, resamples: int = 200, seed: int = 0) -> tuple[list[LonMetrics], int]:
    """The metrics of ``resamples`` resamples of the runs, and how many reached no optimum."""
    rng = np.random.default_rng(seed)
    values: list[LonMetrics] = []
    skipped = 0
    n = len(sample.runs)
    for _ in range(resamples):
        draw = rng.integers(0, n, n)
        if not any(len(sample.runs[i].optima) for i in draw):
            skipped += 1
            continue
        values.append(lon_metrics(trace_of(sample, identity, fitness_precision=fitness_precision,
                                           maximize=maximize, draw=draw), maximize=maximize))
    return values, skipped


def _interval(x: np.ndarray) -> tuple[float | None, float | None]:
    return (float(np.percentile(x, 2.5)), float(np.percentile(x, 97.5))) if len(x) else (None, None)


def bootstrap_metrics(sample: LonSample, identity: int | Naming, *, fitness_precision: int | None = None,
                      maximize: bool = True, resamples: int = 200, seed: int = 0) -> dict[str, dict[str, Any]]:
    """Each metric's value on the sample and its 95 % percentile interval over resampled runs.

    ``identity`` is a precision (rounded genes) or a :class:`~analyses.lon.identity.Naming` (basins,
    found once on the whole sample and kept for every resample). Resamples whose runs reached no
    optimum are skipped (and counted).

    Returns:
        ``{metric: {"value", "low", "high"}}`` and ``{"resamples": {"used", "skipped"}}``.
    """
    base = lon_metrics(trace_of(sample, identity, fitness_precision=fitness_precision, maximize=maximize),
                       maximize=maximize)
    values, skipped = resampled_metrics(sample, identity, fitness_precision=fitness_precision, maximize=maximize,
                                        resamples=resamples, seed=seed)
    out: dict[str, dict[str, Any]] = {}
    for f in fields(LonMetrics):
        low, high = _interval(np.array([getattr(v, f.name) for v in values], dtype=float))
        out[f.name] = {"value": getattr(base, f.name), "low": low, "high": high}
    out["resamples"] = {"used": len(values), "skipped": skipped}
    return out


def bootstrap_difference(a: LonSample, b: LonSample, identity: int | Naming, *, identity_b: int | Naming | None = None,
                         fitness_precision: int | None = None, maximize: bool = True, resamples: int = 200,
                         seed: int = 0) -> dict[str, dict[str, Any]]:
    """Each metric's difference ``a - b`` between two samples, with its 95 % interval.

    The samples are independent (two spaces, each its own runs), so each resample draws the runs
    of both anew, independently, and the interval is the percentile interval of the differences.
    ``shown`` says whether it excludes 0: a difference the runs support. ``identity`` names the
    optima of ``a``, and of ``b`` too unless ``identity_b`` is given (basins are found per sample).
    """
    other = identity if identity_b is None else identity_b
    ma = lon_metrics(trace_of(a, identity, fitness_precision=fitness_precision, maximize=maximize), maximize=maximize)
    mb = lon_metrics(trace_of(b, other, fitness_precision=fitness_precision, maximize=maximize), maximize=maximize)
    va, _ = resampled_metrics(a, identity, fitness_precision=fitness_precision, maximize=maximize,
                              resamples=resamples, seed=seed)
    vb, _ = resampled_metrics(b, other, fitness_precision=fitness_precision, maximize=maximize,
                              resamples=resamples, seed=seed + 1)
    n = min(len(va), len(vb))
    out: dict[str, dict[str, Any]] = {}
    for f in fields(LonMetrics):
        d = np.array([getattr(x, f.name) - getattr(y, f.name) for x, y in zip(va[:n], vb[:n], strict=True)],
                     dtype=float)
        low, high = _interval(d)
        out[f.name] = {"difference": getattr(ma, f.name) - getattr(mb, f.name), "low": low, "high": high,
                       "shown": low is not None and high is not None and (low > 0 or high < 0)}
    return out
