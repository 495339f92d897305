"""The fixed-target expected running time (IOHanalyzer's definition), worked by hand."""

import numpy as np

from analyses.stats.running_time import expected_running_time, hitting_time


def test_worked_by_hand():
    # runs hit at 100 and 300 of 1000; two miss and spend 1000 each: (100 + 1000 + 300 + 1000) / 2
    r = expected_running_time([100, None, 300, None], 1000, name="set 2", target="fitness >= 20")
    assert (r.ert, r.hits, r.runs, r.evaluations, r.success_rate) == (1200.0, 2, 4, 2400.0, 0.5)
    assert r.low <= r.ert <= r.high
    # per-run budgets: a missed run spends its own budget; an infinite time is a miss too
    r = expected_running_time([50, float("inf"), 70], [100, 400, 100])
    assert r.ert == (50 + 400 + 70) / 2 and r.hits == 2


def test_every_run_hitting_is_the_mean_and_none_is_infinite():
    r = expected_running_time([10, 20, 30, 40], 100)
    assert r.ert == 25.0 and 10 <= r.low <= r.high <= 40
    none = expected_running_time([None, None, None], 500)
    assert none.ert == float("inf") and none.low == float("inf") and none.hits == 0


def test_the_interval_reaches_infinity_when_resamples_can_miss_every_hit():
    r = expected_running_time([100] + [None] * 9, 1000, seed=1)
    assert r.ert == 9100.0 and r.high == float("inf") and np.isfinite(r.low)
    assert expected_running_time([100] + [None] * 9, 1000, seed=1) == r


def test_hitting_time_of_a_best_so_far_curve():
    assert hitting_time([300, 600, 900, 1200], [1.0, 5.0, 20.5, 30.0], 20.0) == 900.0
    assert hitting_time([300, 600], [1.0, 5.0], 20.0) is None
    assert hitting_time([300, 600], [20.0, 25.0], 20.0) == 300.0
