"""The detector over many pairs: the share of bypass verdicts, and a paired test of the barriers."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict, dataclass

import numpy as np

from analyses.bypass.detector import Detection
from analyses.stats.paired import PairedComparison, compare_pairs
from landscape.bypass_family import BypassVerdict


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
        comparison: That test in full (:func:`analyses.stats.paired.compare_pairs`): the effect
            (matched-pairs rank-biserial r with its interval) and, beside a non-rejection, the smallest
            effect these pairs could have detected with power 0.8; ``None`` under 2 pairs.
    """

    pairs: int
    bypasses: int
    share: float
    median_difference: float
    wilcoxon_p: float | None
    comparison: PairedComparison | None = None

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
    comparison = (compare_pairs(frozen, free, names=("frozen barrier", "free barrier"), alternative="greater")
                  if len(diff) >= 2 else None)
    p = comparison.p if comparison is not None and np.any(diff != 0) else None
    bypasses = sum(d.verdict == BypassVerdict.BYPASS for d in detections)
    return PairsTest(len(detections), bypasses, bypasses / len(detections) if detections else 0.0,
                     float(np.median(diff)) if len(diff) else 0.0, p, comparison)
