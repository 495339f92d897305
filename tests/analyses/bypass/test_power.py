"""The power curve on a small family, its summary, the validated budget and the budget warning."""

import numpy as np
import pytest

from analyses.bypass.power import DETECTORS, PowerCurve, Trial, family_problem, path_budget, power_curve, summarise
from analyses.bypass.validated import budget_warning
from landscape.errors import InputError

SMALL = {"n_control": 16, "n_morphology": 2, "peak_width": 0.3}


def test_the_new_detector_is_right_on_every_member_of_a_small_family():
    curve = power_curve(SMALL, seeds=[0, 1], budgets=[4000], detectors=["new"], kinds=("ridge", "control", "none"))
    (point,) = curve.points
    assert len(curve.trials) == 6 and point.seeds == 2
    assert point.detection == 1.0 and point.false_bypass == 0.0  # the bypasses found, and no false one
    assert point.right["none"] == 1.0
    assert point.detection_interval[0] > 0.1 and point.detection_interval[1] == 1.0
    assert point.max_evaluations <= 1.25 * 4000 and point.mean_evaluations > 0.5 * 4000  # spent near the nominal
    for t in curve.trials:  # every trial gives its difference and interval
        assert t.low is not None and t.low <= t.relative <= t.high
        assert (t.relative > 0.3) == (t.kind == "ridge")
    data = curve.to_dict()
    assert data["validated"] == {"new": 4000} and len(data["trials"]) == 6


def _trial(detector, budget, kind, seed, right, verdict=None):
    verdict = verdict or ("bypass" if (kind == "ridge") == right else "no bypass (barrier in both)")
    return Trial(detector, budget, kind, seed, verdict, right, budget, 0.0, None, None)


def test_summary_rates_intervals_and_the_validated_budget():
    trials = []
    for budget, found in ((1000, 5), (2000, 10), (4000, 9)):  # of 10 seeds; 2000 reaches 90 %, 4000 falls back
        for seed in range(10):
            trials.append(_trial("new", budget, "ridge", seed, seed < found))
            trials.append(_trial("new", budget, "none", seed, True))
    points = summarise(trials)
    by = {p.budget: p for p in points}
    assert [by[b].detection for b in (1000, 2000, 4000)] == [0.5, 1.0, 0.9]
    lo, hi = by[1000].detection_interval
    assert lo == pytest.approx(0.187, abs=1e-3) and hi == pytest.approx(0.813, abs=1e-3)  # Clopper-Pearson, 5 of 10
    assert PowerCurve({}, tuple(trials), tuple(points)).validated_budget("new") == 2000
    trials.append(_trial("new", 4000, "none", 10, False, verdict="bypass"))  # 1 false bypass of 11: above 5 %
    points = summarise(trials)
    assert PowerCurve({}, tuple(trials), tuple(points)).validated_budget("new") is None
    assert np.isclose(next(p for p in points if p.budget == 4000).false_bypass, 1 / 11)


def test_budgets_and_bad_input():
    assert path_budget(20000, DETECTORS["new"]) > path_budget(20000, DETECTORS["old"])  # 3 replicates against 5
    with pytest.raises(InputError, match="a budget of 100 evaluations a detection"):
        path_budget(100, DETECTORS["old"])
    with pytest.raises(InputError, match="unknown detector or kind 'older'"):
        power_curve(SMALL, seeds=[0], budgets=[4000], detectors=["older"])
    with pytest.raises(InputError, match="kind and seed are what the power curve varies"):
        family_problem({"seed": 3}, "ridge", 0)
    with pytest.raises(InputError):
        family_problem({"n_control": "many"}, "ridge", 0)


def test_a_budget_below_the_validated_one_is_warned_of_in_one_line(monkeypatch):
    import analyses.bypass.validated as validated

    smooth = budget_warning(100, 3, "body", landscape="smooth")
    assert smooth is not None and "\n" not in smooth and "below the 790 x 3" in smooth
    assert budget_warning(100_000, 3, "body", landscape="smooth") is None
    assert budget_warning(2961, 3, "follow", landscape="smooth") is None
    assert "under 90 %" in budget_warning(100_000, 5, "random", landscape="smooth")
    # on the chaotic twin (the default) a budget validated at a smoothing warns below it, at that smoothing only
    monkeypatch.setitem(validated.CHAOTIC_MEASURED, ("follow", 3, 7, 7), {500: ((19, 20), (0, 20))})
    warning = budget_warning(100, 3, "follow", starts=7)
    assert warning is not None and "\n" not in warning and "below the 500 x 3" in warning
    assert "searched on 7 starts" in warning and budget_warning(500, 3, "follow", starts=7) is None
    assert "was not measured on the chaotic twin searched on 6 starts" in budget_warning(500, 3, "follow", starts=6)


def test_the_detection_rate_behind_a_share_is_the_bodys(monkeypatch):
    from analyses.bypass.validated import (
        SMOOTH_MEASURED,
        advised_budget,
        budget_warning,
        detection_rate,
        validated_budget,
    )

    # on the smooth family the rate is the body's: 3 loci are found from 790 a path, run set 4's 8 only from 3,290
    def rate(*a):
        return detection_rate(*a, landscape="smooth")

    assert rate(3, 790) == rate(3, 1000) == (19, 20) and rate(3, 289) is None
    assert rate(8, 1000) == (1, 20) and rate(8, 3290) == (19, 20) and rate(5, 790) is None
    assert (validated_budget("body", 8, landscape="smooth") == 3290
            and validated_budget("body", 3, landscape="smooth") == validated_budget("body", landscape="smooth") == 790)
    assert (budget_warning(790, 3, "body", 3, landscape="smooth") is None
            and "below the 3290 x 3 the power curve validated for the body search with 8 body loci"
            in budget_warning(790, 3, "body", 8, landscape="smooth"))
    # a body measured on the smooth family with no budget validated: its best rate is said, and advised
    monkeypatch.setitem(SMOOTH_MEASURED["body"], 8, {790: (1, 20), 3290: (14, 20)})
    assert validated_budget("body", 8, landscape="smooth") is None
    assert advised_budget("body", 8, landscape="smooth") == 3290
    assert "with 8 body loci found at best 14 of 20 bypasses on the smooth family (3290" \
        in budget_warning(790, 3, "body", 8, landscape="smooth")


def test_case_rows_give_detection_on_the_bypass_and_false_bypass_on_the_twins():
    from analyses.bypass.power_cases import case_rows, family_label

    trials = [_trial("follow", 20000, "ridge", s, s < 9) for s in range(10)]
    trials += [_trial("follow", 20000, "split", s, s != 0, verdict="bypass" if s == 0 else None) for s in range(10)]
    curve = {"family": {"bend": 0.3}, "trials": [t.__dict__ for t in trials]}
    ridge, split = case_rows([curve])
    assert (ridge["kind"], ridge["rate"], ridge["n"]) == ("ridge", 0.9, 10)  # detection: right verdicts
    assert (split["kind"], split["rate"]) == ("split", 0.1)  # false bypass: bypass verdicts
    assert ridge["low"] < 0.9 < ridge["high"] and ridge["case"] == "bend=0.3" == family_label({"bend": 0.3})
    assert family_label({}) == "defaults"
    with pytest.raises(InputError, match="without trials"):
        case_rows([{"family": {}, "trials": []}])


def test_the_follow_search_is_warned_of_below_its_share_of_20000():
    warning = budget_warning(1000, 3, "follow", landscape="smooth")
    assert warning is not None and "follow search" in warning and "2961 x 3" in warning
    assert budget_warning(2961, 3, "follow", landscape="smooth") is None
    assert DETECTORS["follow"].search == "follow" and path_budget(20000, DETECTORS["follow"]) == 2961


def test_curves_run_in_pieces_are_pooled_by_family_each_trial_once():
    from analyses.bypass.power_cases import curve_points, family_label, pool_curves

    def trial(seed, budget, right=True):
        return {"detector": "follow", "budget": budget, "kind": "ridge", "seed": seed,
                "verdict": "bypass" if right else "no bypass (barrier in both)", "right": right,
                "evaluations": budget, "relative": 0.5, "low": None, "high": None}

    one = {"family": {"white": 0.2}, "trials": [trial(0, 5000, False), trial(1, 5000)]}
    two = {"family": {"white": 0.2}, "trials": [trial(1, 5000, False), trial(2, 5000), trial(0, 20000)]}
    other = {"family": {}, "trials": [trial(0, 5000)]}
    pooled = pool_curves([one, other, two])
    assert [family_label(c["family"]) for c in pooled] == ["white=0.2", "defaults"]
    assert len(pooled[0]["trials"]) == 4  # seed 1 at 5,000 once: the first curve's
    low, high = curve_points(pooled[0])
    assert (low.budget, low.detection, high.budget, high.detection) == (5000, 2 / 3, 20000, 1.0)
    with pytest.raises(InputError, match="without trials"):
        pool_curves([{"family": {}, "trials": []}])


def test_on_the_chaotic_twin_the_budgets_come_from_its_measurements_at_their_smoothing(monkeypatch):
    from analyses.bypass import validated
    from analyses.bypass.validated import (
        CHAOTIC_FAMILY,
        CHAOTIC_MEASURED,
        SIMULATED_SMOOTHING,
        advised_budget,
        detection_rate,
        validated_budget,
    )

    # the twin as chaotic as today's biped; the follow search there, searched over 5 starts and profiled over 15
    assert CHAOTIC_FAMILY == {"white": 0.5} and SIMULATED_SMOOTHING == (5, 15)
    assert CHAOTIC_MEASURED[("follow", 3, 5, 15)][2961] == ((18, 20), (0, 20))
    five = {"starts": 5, "measure_starts": 15}
    assert detection_rate(3, 5960, search="follow", **five) == (16, 20)
    assert detection_rate(3, 5000, search="follow", **five) == (18, 20)  # the largest budget measured below it
    assert detection_rate(3, 1000, search="follow", **five) is None
    assert detection_rate(3, 2961, 5, search="follow", **five) is None  # another replicate count: not measured
    assert detection_rate(3, 2961, search="follow") is None  # one start, profiled on it: not measured
    assert detection_rate(3, 2961, search="follow", starts=1, measure_starts=5) == (3, 20)
    assert detection_rate(8, 2961, search="follow", **five) == (17, 20)
    assert detection_rate(3, 2961, search="body", **five) is None  # the body curve: not measured on this twin
    # 18, 18 and 16 of 20 at 1,460, 2,961 and 5,960 a path: 90 % at the first two, not at the largest, so none is
    # validated (a budget needs 90 % at itself and every larger one), and the smallest at the best rate is advised
    assert validated_budget("follow", 3, **five) is None and advised_budget("follow", 3, **five) == 1460
    assert validated_budget("follow", 2, **five) is None  # a body measured nowhere reads the 3-locus twin
    assert "found at best 18 of 20" in budget_warning(1460, 3, "follow", 3, **five)
    assert "but 16 of 20 at 5960, so no budget is validated" in budget_warning(2961, 3, "follow", 3, **five)
    # the rule on a table of 18, 17 and 19: validated from the largest, a dip of one seed is enough to move it
    monkeypatch.setitem(validated.CHAOTIC_MEASURED, ("follow", 3, 5, 15),
                        {1460: ((18, 20), (0, 20)), 2961: ((17, 20), (0, 20)), 5960: ((19, 20), (0, 20))})
    assert validated_budget("follow", 3, **five) == advised_budget("follow", 3, **five) == 5960
    assert budget_warning(5960, 3, "follow", 3, **five) is None
    assert "below the 5960 x 3 the power curve validated on the chaotic twin searched on 5 starts, profiled over 15" \
        in budget_warning(1460, 3, "follow", 3, **five)
    monkeypatch.undo()
    # 8 loci: 17 of 20 at every budget, short of 90 %: none validated, the smallest at the best rate advised
    assert validated_budget("follow", 8, **five) is None and advised_budget("follow", 8, **five) == 1460
    assert "with 8 body loci found at best 17 of 20" in budget_warning(2961, 3, "follow", 8, **five)
    assert validated_budget("follow", 3, starts=1, measure_starts=5) is None  # 1 of 20: the smallest at it
    assert advised_budget("follow", 3, starts=1, measure_starts=5) == 2961
    one = budget_warning(2961, 3, "follow", 3)
    assert "not measured on the chaotic twin searched on one start" in one and "18 of 20 searched on 5 starts" in one
    assert "nothing measured there" in budget_warning(790, 3, "body")
    # not measured on the twin: the smooth family's advice
    assert advised_budget("body") == 790 and advised_budget("body", 8) == 3290 and advised_budget("random") is None
    with pytest.raises(InputError, match="landscape 'rough'"):
        validated_budget("body", landscape="rough")
