"""The power curve as a study (settings, plan, run, writer, table) and earlier curves collected into cases."""

import json

import pytest

from analyses.bypass.path import detection_evaluations
from analyses.bypass.power import DETECTORS, path_budget
from analyses.bypass.power_cases import cases_table, read_cases, write_cases
from analyses.bypass.power_study import PowerSettings, PowerStudy, power_table, write_power
from landscape.errors import InputError
from landscape.synthetic import RIGHT_VERDICT

SMALL = {"n_control": 16, "n_morphology": 2, "peak_width": 0.3}


def test_the_plan_counts_every_detection_and_a_bad_family_is_refused_before_any_trial():
    s = PowerSettings(family=SMALL, seeds=2, budgets=(3000, 4000), detectors=("new", "old"), kinds=("ridge", "none"))
    assert s.detections == 2 * 2 * 2 * 2 and s.nominal == 2 * 2 * 2 * 7000 and s.seed_list == [0, 1]
    plan = PowerStudy(s).plan()
    each = [sum(detection_evaluations(path_budget(b, DETECTORS[d]), DETECTORS[d].replicates))
            for d in s.detectors for b in s.budgets]
    assert plan.evaluations == 2 * 2 * sum(each) and plan.bound == "about" and plan.overhead > 0
    assert PowerStudy(PowerSettings(family=SMALL, detectors=("old",))).plan().bound == "at most"  # random steps
    for bad, fragment in (({"family": {"seed": 3}}, "kind and seed"), ({"family": {"colour": 3}}, "colour"),
                          ({"budgets": (100,)}, "a budget of 100 evaluations a detection"),
                          ({"detectors": ("older",)}, "unknown detector"), ({"seeds": 0}, "at least one seed")):
        with pytest.raises(InputError, match=fragment):
            PowerStudy(PowerSettings(**({"family": SMALL} | bad)))


def test_a_small_curve_is_run_written_and_collected(tmp_path):
    s = PowerSettings(family=SMALL, seeds=1, first_seed=1, budgets=(1000,), detectors=("old",),
                      kinds=("ridge", "none"))  # issue 13's random steps: the cheapest detector (its rates: test_power)
    seen = []
    result = PowerStudy(s).run(progress=seen.append)
    assert [(t.kind, t.seed, t.budget) for t in seen] == [("ridge", 1, 1000), ("none", 1, 1000)]
    assert all(t.right == (t.verdict == RIGHT_VERDICT[t.kind]) for t in seen)
    data = result.to_dict()
    assert data["seeds"] == [1] and data["evaluations"] == result.evaluations == sum(t.evaluations for t in seen)
    assert data["validated"] == {"old": result.curve.validated_budget("old")} and data["budgets"] == [1000]
    write_power(result, tmp_path / "one")
    assert json.loads((tmp_path / "one" / "power.json").read_text())["trials"] == data["trials"]
    assert len((tmp_path / "one" / "trials.csv").read_text().splitlines()) == 1 + 2
    assert "right_ridge" in (tmp_path / "one" / "power.csv").read_text().splitlines()[0]
    text = power_table(result)
    assert text.splitlines()[-1].startswith("old: ") and "1 seeds x ridge, none" in text
    cases = read_cases([tmp_path / "one"])
    ridge, none = seen
    assert [(r["kind"], r["n"], r["rate"]) for r in cases.rows] == [  # detection on the ridge, false bypass else
        ("ridge", 1, float(ridge.right)), ("none", 1, float(none.verdict == "bypass"))]
    assert f"right  {int(ridge.right)}/1" in cases_table(cases)
    write_cases(cases, tmp_path / "cases")
    assert sorted(p.name for p in (tmp_path / "cases").iterdir()) == ["cases.csv", "cases.json", "cases.png"]
    with pytest.raises(InputError, match=r"no power\.json there"):
        read_cases([tmp_path])
