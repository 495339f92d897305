"""The detector over many pairs: the share of bypass verdicts, and a paired test of the barriers."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict, dataclass

import numpy as np
from scipy import stats

from analyses.bypass.detector import Detection


@dataclass(frozen=True)
class PairsTest:
    """What many pairs say together.

    Attributes:
        pairs: Pairs tested.
        bypasses: Pairs whose verdict is ``bypass``.
        share: ``bypasses / pairs``.
        median_difference: Median over pairs of frozen minus free barrier, each under its
            detection's rule (the best replicates, or the medians).
        wilcoxon_p: One-sided Wilcoxon signed-rank p that the frozen barriers exceed the free ones
            (``None`` under 2 pairs, or when every difference is 0).
    """

    pairs: int
    bypasses: int
    share: float
    median_difference: float
    wilcoxon_p: float | None

    def to_dict(self) -> dict[str, object]:
        """JSON-ready."""
        return asdict(self)


def pairs_test(detections: Sequence[Detection]) -> PairsTest:
    """The share of bypasses and the paired test over the detections (one per pair), on the barriers of each verdict."""
    used = [(d.decision.frozen, d.decision.free) if d.decision is not None else (d.frozen_median, d.free_median)
            for d in detections]
    frozen = np.array([f for f, _ in used], dtype=float)
    free = np.array([g for _, g in used], dtype=float)
    diff = frozen - free
    p = None
    if len(diff) >= 2 and np.any(diff != 0):
        p = float(stats.wilcoxon(frozen, free, alternative="greater", zero_method="wilcox").pvalue)
    bypasses = sum(d.verdict == "bypass" for d in detections)
    return PairsTest(len(detections), bypasses, bypasses / len(detections) if detections else 0.0,
                     float(np.median(diff)) if len(diff) else 0.0, p)
