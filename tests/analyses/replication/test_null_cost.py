"""The matched null's cost is estimated from a sample of events, as the null would draw them."""

from analyses.knockout.matched_null import NullSettings
from analyses.replication.collect import collect
from analyses.replication.null_cost import cost_lines, null_cost
from evolve import SerialExecutor
from evolve.study import run_study
from evolve.study_file import read_study
from tests.small_study import small_study

STUDY = small_study("""
[sets.2]
problem = {factory = "bypass", args = {n_control = 6}}
seeds = "11-13"
""")


def test_the_estimate_extrapolates_the_sampled_acceptance_to_every_event(tmp_path):
    (tmp_path / "study.toml").write_text(STUDY)
    study = read_study(tmp_path / "study.toml")
    run_study(study, SerialExecutor)
    runs = collect(study)
    cost = null_cost(runs, labels=("2",), tries=10, events=3, settings=NullSettings(draws=4, max_tries=50))
    (s,) = cost.sets
    assert s.sampled == min(3, s.events) and cost.evaluations == 10 * s.sampled and 0 <= s.kept <= cost.evaluations
    assert s.none_kept * 50 <= s.tries_needed / s.events * s.sampled <= 50 * s.sampled  # between the cap's bounds
    assert cost.needed == s.tries_needed + s.parts_needed and s.parts_needed <= 2 * 4 * s.events
    assert f"{s.events} body-editing events need about" in cost_lines(cost)[0]
    every = {r.path.name for r in runs.runs}
    held = null_cost(runs, labels=("2",), tries=10, events=3, settings=NullSettings(draws=4, max_tries=50),
                     journaled=every)
    assert held.sets == () and held.evaluations == 0  # a journal holding every run leaves nothing to sample
    assert cost_lines(held) == ["nothing to sample: no body-editing event left to draw"]
