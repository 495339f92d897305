"""The budget pilot: it climbs run 0's first climb as the sample does, and warns when runs reach no optimum."""

from analyses.lon.pilot import Pilot, pilot_climb
from analyses.lon.sample import LonSettings, sample_lon
from analyses.walks.steps import GaussianStep, ReplaceStep
from landscape import funnel_problem

P = funnel_problem(n_control=60, funnels=2)


def test_the_pilot_climbs_as_run_0_does():
    s = LonSettings(runs=1, budget=5000, climb=ReplaceStep(1), patience=30)
    climb = pilot_climb(P, s).climb
    assert climb is not None and 30 < climb < 5000
    # run 0 with exactly that budget ends on its first optimum; one evaluation less, on none
    assert len(sample_lon(P, LonSettings(runs=1, budget=climb, patience=30)).runs[0].optima) == 1
    assert len(sample_lon(P, LonSettings(runs=1, budget=climb - 1, patience=30)).runs[0].optima) == 0


def test_warnings_say_when_runs_reach_no_optimum_or_make_no_move():
    small_steps = pilot_climb(P, LonSettings(budget=300, climb=GaussianStep(0.01)))
    assert small_steps.climb is None and "likely to reach none" in small_steps.warning()
    assert "\n" not in small_steps.warning()
    one = Pilot(climb=250, budget=280, patience=30, dimensions=60).warning()
    assert "make no move" in one and "--budget at least 281" in one  # the climb, a kick, 30 failed tries
    assert Pilot(climb=250, budget=281, patience=30, dimensions=60).warning() is None
