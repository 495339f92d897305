"""LON sampling: the same bits for any batch or executor; validations on landscapes of known structure."""

import numpy as np
import pytest

from analyses.lon.identity import node_name, precision_sensitivity, trace_of
from analyses.lon.metrics import lon_metrics
from analyses.lon.sample import LonSettings, sample_lon
from analyses.walks.steps import GaussianStep
from evolve.executors import Where
from landscape import bypass_problem, freeze_morphology, funnel_problem, rugged_problem
from landscape.errors import InputError
from landscape.synthetic import Bypass, rugged_optima

SMALL = {"climb": GaussianStep(0.01), "kick": GaussianStep(0.1), "patience": 30}


def same(a, b):
    return all(np.array_equal(x.optima, y.optima) and np.array_equal(x.fitness, y.fitness)
               and x.transitions == y.transitions and x.evaluations == y.evaluations for x, y in zip(a.runs, b.runs,
                                                                                                    strict=True))


def test_the_sample_is_the_same_for_any_batch_and_executor():
    p = funnel_problem(n_control=3, funnels=2)
    one = sample_lon(p, LonSettings(runs=3, budget=400, **SMALL))
    assert same(one, sample_lon(p, LonSettings(runs=3, budget=400, batch=7, **SMALL)))
    assert same(one, sample_lon(p, LonSettings(runs=3, budget=400, batch=4, **SMALL), where=Where(workers=2)))
    assert all(r.evaluations == 400 for r in one.runs) and one.evaluations == 1200
    # one candidate at a time, every one is consumed; seven at once, those after an improvement are dropped
    assert one.candidates == 1200 < sample_lon(p, LonSettings(runs=3, budget=400, batch=7, **SMALL)).candidates
    assert not same(one, sample_lon(p, LonSettings(runs=3, budget=400, seed=1, **SMALL)))


def test_every_transition_starts_where_the_run_stood_and_acceptance_is_equal_or_better():
    s = sample_lon(funnel_problem(n_control=2, funnels=2), LonSettings(runs=4, budget=600, **SMALL))
    for run in s.runs:
        stand = 0
        for a, b, accepted in run.transitions:
            assert a == stand and b > a and accepted == (run.fitness[b] >= run.fitness[a])
            if accepted:
                stand = b


def test_on_the_rugged_landscape_the_optima_found_approach_the_planted_number():
    p = rugged_problem(n_control=3, n_morphology=0, k=3)  # 27 optima
    # every optimum found, accepted or not: the LON of all escape attempts
    found = [lon_metrics(trace_of(sample_lon(p, LonSettings(runs=10, budget=b, climb=GaussianStep(0.005),
                                                            kick=GaussianStep(0.5), patience=40)), 1,
                                  rejected=True)).optima for b in (600, 3000)]
    assert found[0] < found[1] <= 27 and found[1] >= 22
    # each node found sits at a planted optimum (precision 1 names them apart)
    planted = {node_name(o, 1) for o in rugged_optima(p)}
    s = sample_lon(p, LonSettings(runs=10, budget=3000, climb=GaussianStep(0.005), kick=GaussianStep(0.5),
                                  patience=40))
    assert {node_name(o, 1) for r in s.runs for o in r.optima} <= planted


@pytest.mark.parametrize("n", [2, 8])
def test_one_funnel_and_two_funnels_come_out_as_designed(n):
    for seed in range(3):
        one = lon_metrics(trace_of(sample_lon(funnel_problem(n_control=n, funnels=1),
                                              LonSettings(runs=8, budget=1200, seed=seed, **SMALL)), 1,
                                   fitness_precision=1))
        two = lon_metrics(trace_of(sample_lon(funnel_problem(n_control=n, funnels=2),
                                              LonSettings(runs=8, budget=1200, seed=seed, **SMALL)), 1,
                                   fitness_precision=1))
        assert (one.funnels, one.local_funnels, one.global_funnel_proportion) == (1, 0, 1.0)
        assert (two.funnels, two.global_sinks, two.local_funnels) == (2, 1, 1) and two.global_funnel_proportion < 1


@pytest.mark.parametrize("n_control", [2, 4])
def test_on_the_bypass_landscape_the_body_removes_the_local_funnel(n_control):
    p = bypass_problem(n_control=n_control, n_morphology=1, bypass=Bypass(peak_width=0.3))
    for seed in range(3):
        full = lon_metrics(trace_of(sample_lon(p, LonSettings(runs=8, budget=1200, seed=seed, **SMALL)), 1,
                                    fitness_precision=1))
        control = lon_metrics(trace_of(sample_lon(freeze_morphology(p), LonSettings(runs=8, budget=1200, seed=seed,
                                                                                    **SMALL)), 1, fitness_precision=1))
        # freed, every funnel is at B's fitness; frozen, peak A (fitness 1) is a funnel of its own
        assert full.local_funnels == 0 and full.global_funnel_proportion == 1.0
        assert control.local_funnels == 1 and control.sink_fitness < full.sink_fitness


def test_precision_sensitivity_coarse_to_fine():
    s = sample_lon(rugged_problem(n_control=2, n_morphology=0, k=3), LonSettings(runs=6, budget=800, **SMALL))
    rows = precision_sensitivity(s, [6, 0, 1, 3])
    assert [p for p, _ in rows] == [0, 1, 3, 6]
    sizes = [m.optima for _, m in rows]
    # rounding grids are not nested (0.0499 and 0.0501 are apart at 1 decimal, one at 2), so only
    # the ends are compared: 0 decimals merges optima that 6 decimals keeps apart
    assert sizes[0] < sizes[-1] and sizes[-1] == lon_metrics(trace_of(s, 6)).optima


def test_bad_settings_and_precisions_are_refused():
    for bad in ({"runs": 0}, {"budget": 1}, {"patience": 0}):
        with pytest.raises(InputError):
            LonSettings(**bad)
    s = sample_lon(funnel_problem(), LonSettings(runs=1, budget=200, **SMALL))
    for p in (-1, 16, 2.5, True):
        with pytest.raises(InputError, match="precision"):
            trace_of(s, p)
    with pytest.raises(InputError, match="no run of the sample reached a local optimum"):
        trace_of(sample_lon(funnel_problem(), LonSettings(runs=1, budget=5, **SMALL)), 2)


def test_the_trace_keeps_accepted_moves_and_a_run_that_never_moved():
    s = sample_lon(funnel_problem(n_control=2, funnels=2), LonSettings(runs=4, budget=600, **SMALL))
    accepted = sum(a for r in s.runs for _, _, a in r.transitions)
    every = sum(len(r.transitions) for r in s.runs)
    assert len(trace_of(s, 3)) == accepted + sum(not any(a for *_, a in r.transitions) for r in s.runs)
    assert len(trace_of(s, 3, rejected=True)) >= every and every > accepted


def test_the_bootstrap_over_runs():
    from analyses.lon.bootstrap import bootstrap_metrics

    s = sample_lon(funnel_problem(n_control=2, funnels=2), LonSettings(runs=8, budget=800, **SMALL))
    b = bootstrap_metrics(s, 1, fitness_precision=1, resamples=50)
    assert b["resamples"] == {"used": 50, "skipped": 0}
    assert b["funnels"]["value"] == 2 and b["funnels"]["low"] <= 2 <= b["funnels"]["high"]
    assert 0 <= b["success"]["low"] <= b["success"]["value"] <= b["success"]["high"] <= 1
    assert b == bootstrap_metrics(s, 1, fitness_precision=1, resamples=50)  # seeded


def test_the_difference_between_two_spaces():
    from analyses.lon.bootstrap import bootstrap_difference

    p = bypass_problem(n_control=2, n_morphology=1, bypass=Bypass(peak_width=0.3))
    full = sample_lon(p, LonSettings(runs=8, budget=1200, **SMALL))
    control = sample_lon(freeze_morphology(p), LonSettings(runs=8, budget=1200, **SMALL))
    d = bootstrap_difference(full, control, 1, fitness_precision=1, resamples=100)
    # freed, no local funnel: 0 - 1 in every resample where the frozen runs found both peaks
    assert d["local_funnels"]["difference"] == -1 and d["local_funnels"]["high"] <= 0
    # freed, every plateau drains to B, frozen only half: full minus control is positive and shown
    assert d["global_funnel_proportion"]["difference"] > 0 and d["global_funnel_proportion"]["shown"]


def test_a_run_drawn_twice_counts_as_a_fresh_run():
    from analyses.lon.bootstrap import bootstrap_metrics
    from analyses.lon.sample import LonRun, LonSample

    # ten runs that never meet, each climbing from its own optimum to a better one
    runs = tuple(LonRun(np.array([[i, 0.0], [i, 1.0]]), np.array([1.0, 2.0 + i]), ((0, 1, True),), 10)
                 for i in range(10))
    b = bootstrap_metrics(LonSample(LonSettings(runs=10, budget=10), "hand", runs), 1, resamples=100)
    # every resample has 10 runs, so 20 optima, 10 edges and 10 funnels: plain copies would give fewer
    for metric, value in (("optima", 20), ("edges", 10), ("funnels", 10)):
        assert b[metric] == {"value": value, "low": value, "high": value}, metric
    # two runs meeting at a shared optimum keep meeting in every copy
    shared = (*runs[:2], LonRun(np.array([[0, 1.0], [5, 5.0]]), np.array([2.0, 9.0]), ((0, 1, True),), 10))
    t = trace_of(LonSample(LonSettings(runs=3, budget=10), "hand", shared), 1, draw=[2, 2, 0])
    assert len(set(t.rows.node1) | set(t.rows.node2)) == 4  # shared, 5.0 twice apart, and run 0's start
