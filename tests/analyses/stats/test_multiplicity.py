"""Holm's correction, against a hand-worked family and statsmodels' multipletests."""

import numpy as np
import pytest
from statsmodels.stats.multitest import multipletests

from analyses.stats.multiplicity import holm, holm_adjust
from analyses.stats.two_groups import compare_groups


def test_worked_by_hand():
    # sorted 0.005, 0.01, 0.03, 0.04, 0.04 times 5, 4, 3, 2, 1 -> 0.025, 0.04, 0.09, 0.08, 0.04, made
    # non-decreasing -> 0.025, 0.04, 0.09, 0.09, 0.09
    f = holm({"a": 0.01, "b": 0.04, "c": 0.03, "d": 0.005, "e": 0.04}, family="five")
    assert f.adjusted == pytest.approx((0.04, 0.09, 0.09, 0.025, 0.09))
    assert f.rejected == (True, False, False, True, False) and f.size == 5 and f.family == "five"
    assert f.adjusted_p("c") == pytest.approx(0.09) and f.is_rejected("d")


def test_agrees_with_statsmodels():
    rng = np.random.default_rng(0)
    for k in (1, 2, 4, 9, 36):
        for _ in range(4):  # statsmodels collects garbage on every call: few calls
            p = np.round(rng.uniform(0, 0.2, k) ** rng.uniform(0.5, 3), 3)  # ties and zeros too
            reject, adjusted, _, _ = multipletests(p, alpha=0.05, method="holm")
            f = holm({str(i): v for i, v in enumerate(p)}, family="random")
            assert np.allclose(f.adjusted, adjusted, atol=1e-12) and f.rejected == tuple(reject)
            assert np.allclose(holm_adjust(p), adjusted, atol=1e-12)


def test_a_family_of_results_keeps_their_labels():
    rng = np.random.default_rng(1)
    tests = [compare_groups(rng.normal(d, 1, 10), rng.normal(0, 1, 10), names=(f"set {i}", "set 1"))
             for i, d in ((2, 1.5), (3, 0.0))]
    f = holm(tests, family="H1-H4")
    assert f.labels == ("set 2 > set 1", "set 3 > set 1")
    assert f.adjusted_p("set 2 > set 1") == pytest.approx(min(1.0, 2 * min(t.p for t in tests)))
