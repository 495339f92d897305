"""What a landscape report concludes, full space against control-only, and whether it holds on every landscape.

Each conclusion is paired: a walk in the full space and its twin with the body frozen start at
the same genome with the same seed, and a bypass verdict compares the two spaces' barriers for
the same pair. So a conclusion is the median over starts (or pairs) of full minus control, with a
95 % percentile-bootstrap interval; it says "full higher" or "control higher" only when the
interval excludes 0, and "no difference shown" otherwise. For the bypass verdicts it is the
one-sided Wilcoxon test of frozen minus free barriers at the 5 % level. A conclusion holds on the
single-start and the smoothed landscape alike when both give the same verdict.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from enum import StrEnum
from typing import Any

import numpy as np

from analyses.bypass.pairs import PairsTest
from analyses.stats.bootstrap import median_interval
from analyses.stats.paired import PairedComparison, compare_pairs
from analyses.walks.study import WalkSummary


class Conclusion(StrEnum):
    """What a finding concludes; its value is the text the README prints."""

    HIGHER_FULL = "full higher"
    HIGHER_CONTROL = "control higher"
    NO_DIFFERENCE = "no difference shown"
    TOO_FEW = "too few to say"
    FREE_LOWER = "free barriers lower"  # the bypass verdicts: freeing the body lowered the barriers
    NO_EVIDENCE = "no evidence"

    @property
    def shown(self) -> bool:
        """Whether the statistics showed a difference (either way, or a bypass)."""
        return self in (Conclusion.HIGHER_FULL, Conclusion.HIGHER_CONTROL, Conclusion.FREE_LOWER)



@dataclass(frozen=True)
class Finding:
    """One comparison of the full space with the control-only space.

    Attributes:
        claim: What is compared (``ridge walks from final bests: max_distance``).
        median: Median over starts or pairs of full minus control (for the bypass verdicts,
            frozen minus free barrier, so positive favours a bypass).
        low: 95 % bootstrap interval of that median, low end (None under 3 pairs).
        high: Its high end.
        n: Starts or pairs compared.
        verdict: A :class:`Conclusion`: ``full higher``, ``control higher``, ``no difference shown``,
            ``too few to say``, or for the bypass verdicts ``free barriers lower`` / ``no evidence``.
        p: The Wilcoxon p of a bypass finding (None for walk findings).
        kind: ``walk`` or ``bypass``: what a reader of findings asks, instead of matching the claim's text.
        test: Its Wilcoxon signed-rank test with r_rb and the detectable effect (two-sided, full
            against control, for a walk finding; one-sided, frozen above free barrier, for the bypass
            verdicts); None under 2 pairs. The landscape study relabels it for its Holm family.
    """

    claim: str
    median: float | None
    low: float | None
    high: float | None
    n: int
    verdict: Conclusion
    p: float | None = None
    kind: str = "walk"
    test: PairedComparison | None = None

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready."""
        return asdict(self)


def paired_finding(claim: str, summaries: Sequence[WalkSummary], measure: str, origin: str, *,
                   seed: int = 0) -> Finding:
    """Full minus control of one walk measure, paired start by start.

    Args:
        claim: The finding's name.
        summaries: Walk summaries of both spaces.
        measure: A :class:`WalkSummary` field.
        origin: Start labels beginning with this are compared (``random``, ``final best``).
        seed: Seed of the bootstrap.
    """
    def by_start(space: str) -> dict[str, float]:
        return {s.start: getattr(s, measure) for s in summaries
                if s.space == space and s.start.startswith(origin) and getattr(s, measure) is not None}

    full, control = by_start("full"), by_start("control")
    paired = [k for k in full if k in control]
    diff = np.array([full[k] - control[k] for k in paired], dtype=float)
    if len(diff) == 0:
        return Finding(claim, None, None, None, 0, Conclusion.TOO_FEW)
    low, high = median_interval(diff, seed)
    if low is None or high is None:
        verdict = Conclusion.TOO_FEW
    else:
        verdict = (Conclusion.HIGHER_FULL if low > 0 else Conclusion.HIGHER_CONTROL if high < 0 else
                   Conclusion.NO_DIFFERENCE)
    test = (compare_pairs([full[k] for k in paired], [control[k] for k in paired], names=("full", "control"),
                          alternative="two-sided", seed=seed, label=claim) if len(paired) >= 2 else None)
    return Finding(claim, float(np.median(diff)), low, high, len(diff), verdict, test=test)


def bypass_finding(claim: str, test: PairsTest, differences: Sequence[float], *, seed: int = 0) -> Finding:
    """The bypass verdicts of some pairs as a finding: frozen minus free barrier, and its Wilcoxon test."""
    low, high = median_interval(np.asarray(differences, dtype=float), seed)
    p = test.wilcoxon_p
    verdict = (Conclusion.TOO_FEW if test.pairs < 2 else Conclusion.FREE_LOWER if p is not None and p < 0.05 else
               Conclusion.NO_EVIDENCE)
    return Finding(claim, test.median_difference if test.pairs else None, low, high, test.pairs, verdict, p,
                   kind="bypass", test=test.comparison)


def _cell(f: Finding) -> str:
    if f.median is None:
        return f.verdict
    ci = "" if f.low is None else f" [{f.low:.3g}, {f.high:.3g}]"
    p = "" if f.p is None else f", p = {f.p:.3g}"
    return f"{f.verdict}: {f.median:.3g}{ci}{p} (n = {f.n})"


def agreement_table(findings: Mapping[str, Sequence[Finding]]) -> tuple[list[str], list[dict[str, Any]]]:
    """Markdown lines and rows: each claim's verdict on every landscape, and whether they agree.

    Args:
        findings: For each landscape's name, its findings (claims matched by name).

    Returns:
        The table's lines and, per claim, ``{"claim", "verdicts": {landscape: verdict}, "same"}``.
    """
    names = list(findings)
    claims = list(dict.fromkeys(f.claim for fs in findings.values() for f in fs))
    lines = ["| conclusion | " + " | ".join(names) + " | same on all |", "|---" * (len(names) + 2) + "|"]
    rows = []
    for claim in claims:
        got = {n: next((f for f in findings[n] if f.claim == claim), None) for n in names}
        verdicts = {n: None if f is None else f.verdict for n, f in got.items()}
        said = [v for v in verdicts.values() if v is not None]
        same = len(said) == len(names) and len(set(said)) == 1 and said[0] != Conclusion.TOO_FEW
        lines.append(f"| {claim} | " + " | ".join("n/a" if f is None else _cell(f) for f in got.values())
                     + f" | {'yes' if same else 'no'} |")
        rows.append({"claim": claim, "verdicts": verdicts, "same": same})
    return lines, rows
