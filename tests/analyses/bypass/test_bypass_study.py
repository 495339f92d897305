"""The bypass study of pairs and the power study, each as five steps, on members of the synthetic bypass family."""

import json

import numpy as np
import pytest

from analyses.bypass.bypass_study import BypassSettings, BypassStudy, bypass_summary, write_bypass
from analyses.bypass.path import detection_evaluations
from analyses.bypass.power import DETECTORS, path_budget
from analyses.bypass.validated import VALIDATED_REPLICATES, advised_budget, validated_budget
from evolve.executors import Where
from evolve.lineage import Individual
from landscape.errors import InputError
from landscape.registry import rebuild
from landscape.synthetic import bypass_family_peaks

SMALL = {"n_control": 16, "n_morphology": 2, "peak_width": 0.3}


def _member(kind, seed=0):
    return rebuild({"factory": "bypass_family", "args": {**SMALL, "kind": kind, "seed": seed}})


def _pair(problem):
    a, b = bypass_family_peaks(problem)
    return tuple(Individual(i, 0, 0, "initial", None, None, None, g, problem.evaluate(g).fitness, 0, "none", None, ())
                 for i, g in ((1, a), (2, b)))


def test_each_default_lives_once():
    from analyses.bypass.run_set_plan import FALLBACK_BUDGET

    # by default the follow search at its advised budget, filled in by the study for the problem, body and
    # smoothing: on a simulation over 5 starts the matched twin's advised 1,460 (none validated there; test-bypass's
    # too); on a problem that is not a simulation the smooth family's: 2,961 for follow, 790 for the body search,
    # none for random
    assert validated_budget("follow", starts=5, measure_starts=15) is None and validated_budget("follow") is None
    assert advised_budget("follow", starts=5, measure_starts=15) == 1460
    assert (BypassSettings().search, BypassSettings().budget) == ("follow", None)
    ridge = _member("ridge")
    pair = _pair(ridge)
    assert BypassStudy(ridge, (pair,)).settings.budget == 2961
    assert BypassStudy(ridge, (pair,), BypassSettings(search="body")).settings.budget == 790
    assert BypassStudy(ridge, (pair,), BypassSettings(search="random")).settings.budget == FALLBACK_BUDGET == 1000
    assert BypassStudy(ridge, (pair,), BypassSettings(budget=700)).settings.budget == 700  # given: kept
    for search, n in VALIDATED_REPLICATES.items():  # 5 random, 3 body and follow, unless told
        assert BypassSettings(search=search).searches == n and BypassSettings(search=search, replicates=2).searches == 2
    assert {s.search: s.replicates for s in DETECTORS.values()} == VALIDATED_REPLICATES


@pytest.mark.parametrize(("settings", "fragment"), [
    ({"budget": 0}, "--budget 0: expected at least 1"),
    ({"budget": 5}, "the straight path alone needs"),
    ({"search": "sideways"}, "--search 'sideways'"),
    ({"rule": "mean"}, "--rule 'mean'"),
    ({"replicates": 0}, "--replicates 0"),
    ({"quantile": 0.7}, "quantile"),
    ({"alpha": 1.0}, "alpha"),
])
def test_settings_out_of_range_are_refused(settings, fragment):
    with pytest.raises(InputError, match=fragment):
        BypassSettings(**settings)


def test_the_study_refuses_a_problem_without_a_body_no_pair_and_starts_it_lacks():
    ridge = _member("ridge")
    with pytest.raises(InputError, match="no pair to test"):
        BypassStudy(ridge, ())
    flat = rebuild({"factory": "rugged", "args": {"n_morphology": 0}})
    g = flat.layout.random(np.random.default_rng(0))
    one = Individual(1, 0, 0, "initial", None, None, None, g, 0.0, 0, "none", None, ())
    with pytest.raises(InputError, match="no morphological locus"):
        BypassStudy(flat, ((one, one),))
    with pytest.raises(InputError, match="has no starts"):
        BypassStudy(flat, ((one, one),), BypassSettings(starts=3))  # the starts first, as the command always did


def test_a_ridge_through_the_body_is_planned_found_written_and_summed_up(tmp_path):
    problem = _member("ridge")
    settings = BypassSettings(budget=path_budget(4000, DETECTORS["new"]), replicates=1)
    study = BypassStudy(problem, (_pair(problem),), settings)
    plan = study.plan(Where())
    assert plan.evaluations == sum(detection_evaluations(settings.budget, 1)) and plan.bound == "about"
    assert plan.overhead > 0 and plan.timed_on == "the pairs' stored genomes"
    result = study.run(Where(), progress=lambda n: None)
    (pair,) = result.pairs
    assert pair.detection.verdict == "bypass" and not pair.aligned  # not the biped: nothing to relabel
    assert result.test.bypasses == 1 and result.evaluations == pair.detection.evaluations > 0
    data = result.to_dict()
    assert data["settings"]["replicates"] == 1 and data["settings"]["rule"] == "best"
    assert data["pairs"][0]["a"] == 1 and data["pairs"][0]["verdict"] == "bypass"
    write_bypass(result, tmp_path)
    assert (tmp_path / "pair-1-2.png").stat().st_size > 0
    assert json.loads((tmp_path / "summary.json").read_text())["test"]["bypasses"] == 1
    text = bypass_summary(result)
    assert "1 pair, 1 searches a space" in text and "bypass in 1 of 1 pairs" in text
    again = BypassStudy(problem, (_pair(problem),), settings).run(Where())
    assert again.pairs[0].detection.to_dict() == pair.detection.to_dict()  # the same bits for the same seed


def test_a_measuring_problem_is_planned_apart_and_a_random_search_is_a_bound():
    problem = _member("none")
    pair = _pair(problem)
    plan = BypassStudy(problem, (pair, pair), BypassSettings(budget=300, search="random")).plan(Where())
    assert plan.bound == "at most" and plan.evaluations == 2 * sum(detection_evaluations(300, 5))
    measured = BypassStudy(problem, (pair, pair), BypassSettings(budget=300, search="random", measure_starts=2))
    assert measured.measured is not None and measured.searched is problem
    assert measured.plan(Where()).evaluations == 2 * sum(detection_evaluations(300, 5, measured=True))
    assert any("below 5 pairs" in w for w in plan.warnings) and any("random search" in w for w in plan.warnings)


def test_a_simulation_is_searched_over_5_starts_and_profiled_over_15_unless_told():
    from landscape.biped.problem import make_problem

    biped = make_problem(2)
    g = biped.layout.random(np.random.default_rng(0))
    one = Individual(1, 0, 0, "initial", None, None, None, g, 0.0, 0, "none", None, ())
    default = BypassStudy(biped, ((one, one),))
    assert default.smoothing == (5, 15) and default.settings.budget == 1460  # test-bypass's budget for run set 2
    assert default.searched.physics()["starts"] == 5 and default.measured.physics()["starts"] == 15
    assert "found at best 18 of 20" in default.warning  # no budget validated over 5 starts, profiled over 15
    assert BypassStudy(biped, ((one, one),), BypassSettings(starts=3)).smoothing == (3, 15)
    # profiled over no fewer starts than searched
    assert BypassStudy(biped, ((one, one),), BypassSettings(starts=20)).smoothing == (20, None)
    told = BypassStudy(biped, ((one, one),), BypassSettings(starts=1, measure_starts=5))
    assert told.smoothing == (1, 5) and told.searched.physics()["starts"] == 1
    assert "found at best 3 of 20 bypasses on the chaotic twin searched on one start, profiled over 5" in told.warning
    ridge = _member("ridge")  # not a simulation: its own landscape, the smooth family's word on the budget
    a, b = _pair(ridge)
    own = BypassStudy(ridge, ((a, b),))
    assert own.smoothing == (1, None) and own.searched is ridge and own.measured is None and own.warning is None
