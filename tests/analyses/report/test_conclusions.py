"""Conclusions: full minus control paired start by start, and whether landscapes agree."""

from dataclasses import replace

from analyses.bypass.pairs import PairsTest
from analyses.report.conclusions import (
    Conclusion,
    Finding,
    agreement_table,
    bypass_finding,
    paired_finding,
)
from analyses.walks.study import WalkSummary

BASE = WalkSummary(start="", space="", kind="ridge", steps=10, evaluations=20, ended="length", start_fitness=1.0,
                   end_fitness=1.0, best_fitness=1.0, r1=None, correlation_length=None, h_max=None, eps_s=None,
                   m0=None, neutral_share=None, acceptance=0.5, max_distance=1.0, final_distance=1.0,
                   plane_spread=None, fdc_to_start=None)


def walks(full, control, origin="final best"):
    out = [replace(BASE, start=f"{origin} {i}", space="full", max_distance=v) for i, v in enumerate(full)]
    return out + [replace(BASE, start=f"{origin} {i}", space="control", max_distance=v) for i, v in enumerate(control)]


def test_the_difference_is_paired_start_by_start():
    # every start gains 0.1 in the full space, though the starts differ by far more than that
    f = paired_finding("x", walks([1.1, 5.1, 9.1, 3.1, 7.1], [1, 5, 9, 3, 7]), "max_distance", "final best")
    assert f.verdict == Conclusion.HIGHER_FULL and abs(f.median - 0.1) < 1e-12 and f.n == 5
    f = paired_finding("x", walks([1, 5, 9, 3, 7], [1.1, 5.1, 9.1, 3.1, 7.1]), "max_distance", "final best")
    assert f.verdict == Conclusion.HIGHER_CONTROL
    f = paired_finding("x", walks([1.1, 4.9, 9.2, 2.8, 7], [1, 5, 9, 3, 7]), "max_distance", "final best")
    assert f.verdict == Conclusion.NO_DIFFERENCE and f.low < 0 < f.high
    assert paired_finding("x", walks([2, 2], [1, 1]), "max_distance", "final best").verdict == Conclusion.TOO_FEW
    # other origins and missing values are left out
    assert paired_finding("x", walks([2, 2, 2], [1, 1, 1]), "max_distance", "random").n == 0
    assert paired_finding("x", walks([2, 2, 2], [1, 1, 1]), "plane_spread", "final best").verdict == Conclusion.TOO_FEW


def test_bypass_findings_follow_the_wilcoxon_test():
    assert bypass_finding("b", PairsTest(8, 3, 0.375, 2.0, 0.01), [2.0] * 8).verdict is Conclusion.FREE_LOWER
    assert bypass_finding("b", PairsTest(8, 0, 0.0, -1.0, 0.7), [-1.0] * 8).verdict is Conclusion.NO_EVIDENCE
    assert bypass_finding("b", PairsTest(1, 0, 0.0, -1.0, None), [-1.0]).verdict == Conclusion.TOO_FEW


def test_agreement_needs_the_same_verdict_on_every_landscape():
    c = Conclusion
    a = [Finding("c1", 0.1, 0.05, 0.2, 5, c.HIGHER_FULL), Finding("c2", 0.0, -1, 1, 5, c.NO_DIFFERENCE),
         Finding("c3", 1.0, None, None, 2, c.TOO_FEW)]
    b = [Finding("c1", 0.3, 0.1, 0.5, 5, c.HIGHER_FULL), Finding("c2", 0.2, 0.1, 0.3, 5, c.HIGHER_FULL),
         Finding("c3", 1.0, None, None, 2, c.TOO_FEW)]
    lines, rows = agreement_table({"single start": a, "smoothed over 5 starts": b})
    assert [r["same"] for r in rows] == [True, False, False]  # too few to say on both is no conclusion
    assert len(lines) == 2 + 3 and lines[2].endswith("| yes |")
    _, rows = agreement_table({"single start": a, "smoothed over 5 starts": b[:1]})
    assert [r["same"] for r in rows] == [True, False, False]
