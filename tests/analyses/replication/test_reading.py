"""Each claim's verdict at a stage, and what this stage and the planned counts could have detected."""

from types import SimpleNamespace

import numpy as np
import pytest

from analyses.replication.claims import Claims
from analyses.replication.reading import Verdict, read_claims
from analyses.stats import (
    compare_groups,
    detectable_a12,
    detectable_margin,
    equivalence_test,
    holm,
    mann_whitney_power,
)
from analyses.stats.sequential import simulate_looks

PLANNED = SimpleNamespace(planned={"1": 30, "2": 30, "3": 20, "4": 20, "1t": 30})


def _planned(n):
    """A study whose every set is planned at n runs: a stage of n runs a set is its final look."""
    return SimpleNamespace(planned={x: n for x in ("1", "2", "3", "4", "1t")})


def _claims(h1=None, h3=None, h4=None):
    present = [t for t in (h1, h3, h4) if t is not None]
    return Claims(h1=h1, h1_smoothed=None, h3=h3, h4=h4, families=(holm(present, family="test claims"),),
                  missing=())


def test_a_clear_effect_is_shown_and_the_others_are_told_apart():
    rng = np.random.default_rng(3)
    low, high = rng.normal(0, 1, 10), rng.normal(3, 1, 10)
    h1 = compare_groups(high, low, names=("set 2", "set 1"))  # set 2 far above set 1
    h3 = compare_groups(low, high, names=("set 2", "set 1t"))  # set 2 far below set 1t
    h4 = equivalence_test(rng.normal(0, 1, 10), rng.normal(0, 1, 10), names=("set 4", "set 3"),
                          primary="non-superiority")
    interim = {r.name: r for r in read_claims(_claims(h1, h3, h4), PLANNED)}  # 10 of 30: no verdicts
    assert all(interim[x].verdict is Verdict.INTERIM for x in ("H1", "H3", "H4"))
    assert interim["H1"].a12 == h1.a12.estimate and interim["H1"].detectable_planned == pytest.approx(
        detectable_a12(30, 30, alpha=0.05 / 3))
    by_name = {r.name: r for r in read_claims(_claims(h1, h3, h4), _planned(10))}
    assert by_name["H1"].verdict is Verdict.SHOWN and by_name["H1"].a12 == h1.a12.estimate
    assert by_name["H3"].verdict is Verdict.OPPOSITE  # its A12 interval lies wholly below 0.5
    assert by_name["H1 smoothed"].verdict is Verdict.NOT_TESTED
    level = 0.05 / 3  # Holm's strictest step over the 3 tests present
    assert by_name["H1"].detectable == pytest.approx(detectable_a12(10, 10, alpha=level))
    assert by_name["H1"].level == by_name["H4"].level == pytest.approx(level)  # this family holds all 3
    h4_reading = by_name["H4"]
    assert h4_reading.planned == (10, 10) and h4_reading.margin == h4.margin
    assert h4_reading.detectable_planned == pytest.approx(detectable_margin(10, 10, alpha=level))
    simulated = simulate_looks("non-superiority", [(10, 10)], a12=0.5, alpha=level, margin=h4.margin, draws=4000)
    assert h4_reading.power_planned == simulated.final < 0.8  # its primary's power, simulated for equal sets
    assert h4_reading.tost_power_planned <= h4_reading.power_planned
    assert by_name["H1"].power_planned == mann_whitney_power(h1.a12.estimate, 10, 10, alpha=level) > 0.9
    assert by_name["H3"].power_planned is None  # an effect below 0.5 has no power to be found in this direction
    # its primary, non-superiority, decides: Holm's p is the upper test's
    assert h4_reading.holm_p >= h4.p_upper and h4_reading.p_upper == h4.p_upper
    assert h4_reading.verdict is (Verdict.SHOWN if h4_reading.holm_p <= 0.05 else Verdict.NOT_SHOWN)


def test_too_few_runs_to_reject_is_called_underpowered_not_no_effect():
    h1 = compare_groups([2.0, 3.0], [0.0, 1.0], names=("set 2", "set 1"))  # every x above every y
    (reading,) = [r for r in read_claims(_claims(h1=h1), _planned(2)) if r.name == "H1"]
    assert h1.a12.estimate == 1.0 and reading.verdict is Verdict.UNDERPOWERED
    assert reading.detectable is None and reading.detectable_planned is None


def test_an_effect_this_size_could_find_but_did_not_is_not_shown():
    rng = np.random.default_rng(5)
    a, b = rng.normal(0, 1, 12), rng.normal(0, 1, 12)
    h1 = compare_groups(a, b, names=("set 2", "set 1"))
    (reading,) = [r for r in read_claims(_claims(h1=h1), _planned(12)) if r.name == "H1"]
    assert not h1.rejected and h1.a12.low < 0.5 < h1.a12.high
    assert reading.verdict is Verdict.NOT_SHOWN and 0.5 < reading.detectable_planned == reading.detectable < 1


def test_the_effect_seen_is_given_its_power_at_the_planned_counts():
    rng = np.random.default_rng(11)
    h1 = compare_groups(rng.normal(0.2, 1, 12), rng.normal(0, 1, 12), names=("set 2", "set 1"))
    (reading,) = [r for r in read_claims(_claims(h1=h1), PLANNED) if r.name == "H1"]
    assert 0.5 < h1.a12.estimate < reading.detectable_planned
    power = reading.power_planned
    assert power == mann_whitney_power(h1.a12.estimate, 30, 30, alpha=reading.level) and 0.05 < power < 0.8
