"""One verdict a run set, on stores whose answer is known: the family's peaks as final bests and as an improvement."""

import numpy as np
import pytest

from analyses.bypass.run_set_pairs import read_run_sets
from analyses.bypass.run_set_test import BypassTestSettings, plan_bypass_test, run_bypass_test
from landscape.bypass_family import BypassVerdict
from landscape.errors import InputError
from tests.analyses.bypass.run_set_stores import member, peak_store

FAST = BypassTestSettings(budget=800, replicates=2)


@pytest.fixture(scope="module")
def stores(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("run-set-test")
    return {kind: peak_store(tmp, kind) for kind in ("ridge", "control")}


def test_the_pairs_join_the_peaks_and_interleave_the_kinds(stores):
    (rs,) = read_run_sets([str(stores["ridge"])])
    a, b = (member("ridge").config.parameters[k] for k in ("a", "b"))
    assert [p.kind for p in rs.candidates(10, 5)] == ["improvement", "final bests", "final bests"]
    assert [p.kind for p in rs.candidates(0, 1)] == ["final bests"]
    improvement = rs.improvements[0]
    assert (improvement.a.id, improvement.b.id) == (2, 3) and improvement.b.fitness > improvement.a.fitness
    assert [(p.a.run, p.b.run) for p in rs.finals] == [(0, 1), (2, 3)]  # each final best in one pair
    for p in rs.candidates(10, 5):
        ends = sorted([p.a.genome, p.b.genome], key=lambda g: float(np.linalg.norm(g - np.array(a))))
        assert np.allclose(ends[0], a) and np.allclose(ends[1], b, atol=0.011)


def test_a_ridge_through_the_body_is_found_in_every_pair_and_a_control_ridge_in_none(stores):
    plan = plan_bypass_test([str(stores["control"]), str(stores["ridge"])], FAST, timed=False)
    result = run_bypass_test(plan)
    by = {v.plan.run_set.problem.config.parameters["kind"]: v for v in result.verdicts}
    ridge, control = by["ridge"], by["control"]
    assert [r.detection.verdict for r in ridge.pairs] == [BypassVerdict.BYPASS] * 3
    assert BypassVerdict.BYPASS not in [r.detection.verdict for r in control.pairs]
    assert ridge.bound.shown and not control.bound.shown
    assert ridge.median_relative > 0.5 and control.median_relative == 0
    assert result.evaluations == sum(r.detection.evaluations for v in result.verdicts for r in v.pairs) > 0
    c = result.comparison
    assert c is not None and {c.first, c.second} == {ridge.name, control.name}
    from analyses.bypass.run_set_report import summary_lines

    lines = summary_lines(result)  # the control twin's barriers are equal in every pair: a test with no p
    assert control.test.wilcoxon_p is None and control.test.comparison is not None
    assert f"{control.name}: frozen minus free barrier over the lower end, median 0 [0.00, 0.00]; one-sided " \
           "Wilcoxon p = none: frozen and free equal in every pair" in lines, lines


def test_the_plan_counts_and_cuts(stores, monkeypatch):
    plan = plan_bypass_test([str(stores["ridge"])], BypassTestSettings(budget=400, replicates=2, finals=1),
                            timed=False)
    (p,) = plan.run_sets
    assert len(p.pairs) == 2 and p.budget == 400 and p.rate is None  # no rate measured for 2 body loci
    assert plan.advice.evaluations == 2 * sum(p.per_pair) and p.seconds is None
    validated = plan_bypass_test([str(stores["ridge"])], BypassTestSettings(), timed=False).run_sets[0]
    # the follow search's budget validated on the chaotic twin (by default), no rate measured at 2 loci
    assert validated.budget == 2961 and validated.rate is None
    import analyses.bypass.run_set_plan as study

    monkeypatch.setattr(study, "time_problem", lambda problem, genomes: (0.01, 3))  # 10 ms an evaluation
    monkeypatch.setattr(study, "_overhead", lambda plans, s: 0.001)  # and 1 ms of the detector's own work
    pair = sum(p.per_pair) * 0.011 / 60  # minutes a pair
    cut = plan_bypass_test([str(stores["ridge"])], BypassTestSettings(budget=400, replicates=2, minutes=2.5 * pair))
    assert cut.cut == 2 and len(cut.run_sets[0].pairs) == 2 and cut.advice.overhead == 0.001
    assert cut.advice.estimate == pytest.approx(2 * pair * 60)
    with pytest.raises(InputError, match="one pair of each run set takes about"):
        plan_bypass_test([str(stores["ridge"])], BypassTestSettings(budget=400, replicates=2, minutes=0.5 * pair))


def test_a_run_set_of_two_problems_and_a_fixed_body_are_refused(stores, tmp_path):
    other = peak_store(tmp_path, "ridge", name="wider", peak_width=0.35)  # same name, another landscape
    with pytest.raises(InputError, match="two problems"):
        plan_bypass_test([str(stores["ridge"]), str(other)], FAST, timed=False)
    from analyses.cli.main import main

    flat = tmp_path / "flat.db"
    assert main(["evolve", "--problem", "rugged:n_morphology=0", "--runs", "2", "--population", "6",
                 "--generations", "1", "--db", str(flat)]) == 0
    with pytest.raises(InputError, match="no morphological locus"):
        plan_bypass_test([str(flat)], FAST, timed=False)


@pytest.mark.parametrize(("field", "value", "fragment"), [
    ("starts", 0, "--starts 0"), ("starts", 1001, "1 to 1,000"), ("measure_starts", 0, "--measure-starts 0"),
    ("replicates", 0, "--replicates"), ("confidence", 1.0, "--confidence"), ("quantile", 0.7, "quantile"),
    ("detection", (3, 2), "--detection"), ("improvements", 0, "at least one pair"), ("minutes", 0.0, "--minutes"),
])
def test_settings_out_of_range_are_refused(field, value, fragment):
    more = {"finals": 0} if field == "improvements" else {}
    with pytest.raises(InputError, match=fragment):
        BypassTestSettings(**{field: value}, **more)


def test_the_detector_s_own_work_is_timed_on_a_free_problem(stores, monkeypatch):
    import analyses.bypass.run_set_plan as study
    from analyses.budget.free import FreeProblem

    plans = plan_bypass_test([str(stores["ridge"])], FAST, timed=False).run_sets
    seen = []
    import analyses.bypass.bypass_study as trial  # the trial detection, shared with landscape bypass's plan

    real = trial.detect

    def spy(ev, *args, **kwargs):
        seen.append(ev.problem)
        return real(ev, *args, **kwargs)

    monkeypatch.setattr(trial, "detect", spy)
    overhead = study._overhead(plans, FAST)
    assert overhead > 0 and len(seen) == 1 and isinstance(seen[0], FreeProblem)


def test_the_replicates_are_by_default_the_power_curves_for_the_search():
    from analyses.bypass.validated import VALIDATED_REPLICATES

    for search, n in VALIDATED_REPLICATES.items():
        assert BypassTestSettings(search=search).replicates == n  # the budgets validated hold at these
    assert BypassTestSettings(search="random").replicates == 5 and BypassTestSettings(replicates=2).replicates == 2


def test_a_biped_is_searched_over_5_starts_and_profiled_over_15_by_default_and_warned_on_one(tmp_path, monkeypatch):
    import analyses.bypass.run_set_plan as study
    from analyses.cli.main import main

    db = tmp_path / "biped.db"
    assert main(["evolve", "--run-set", "2", "--runs", "2", "--population", "6", "--generations", "1",
                 "--steps", "60", "--db", str(db)]) == 0

    def plan(**more):
        return plan_bypass_test([str(db)], BypassTestSettings(replicates=3, **more), timed=False)

    (default,) = plan().run_sets
    assert (default.starts, default.measure_starts) == (5, 15) and default.rate == (18, 20) and default.budget == 1460
    assert default.searched.physics()["starts"] == 5 and default.measured.physics()["starts"] == 15
    (one,) = plan(starts=1).run_sets
    assert (one.starts, one.measure_starts, one.rate) == (1, 15, None) and one.searched.physics()["starts"] == 1
    warned = " ".join(plan(starts=1, measure_starts=5).advice.warnings)
    assert "found at best 3 of 20 bypasses on the chaotic twin searched on one start, profiled over 5" in warned
    # no budget validated there at its defaults (18, 18, 16 of 20): the best rate measured is said
    assert any("found at best 18 of 20" in w for w in plan().advice.warnings)
    monkeypatch.setattr(study, "time_problem", lambda problem, genomes: (0.01, 3))
    monkeypatch.setattr(study, "_overhead", lambda plans, s: 0.0)
    timed = plan_bypass_test([str(db)], BypassTestSettings(replicates=3))  # timing keeps the smoothing (a bug did not)
    assert (timed.run_sets[0].starts, timed.run_sets[0].measure_starts) == (5, 15)
    assert "profiled over 15" in " ".join(plan(budget=1000).advice.warnings)  # warned at any budget there
    assert sum("profiled over 15" in w for w in timed.advice.warnings) == 1  # the best rate's line, once
    synthetic = plan_bypass_test([str(peak_store(tmp_path, "ridge"))], FAST, timed=False)
    assert (synthetic.run_sets[0].starts, synthetic.run_sets[0].measure_starts) == (1, None)
    assert not any("searched on one start" in w for w in synthetic.advice.warnings)  # a synthetic landscape is not


def test_each_run_set_may_have_its_own_budget(tmp_path):
    # 3 body loci and 8 were validated at different budgets: a test of sets 2 and 4 gives each its own
    from analyses.cli.main import main

    stores = []
    for run_set in (2, 4):
        db = tmp_path / f"set{run_set}.db"
        assert main(["evolve", "--run-set", str(run_set), "--runs", "2", "--population", "6", "--generations", "1",
                     "--steps", "60", "--db", str(db)]) == 0
        stores.append(str(db))
    plan = plan_bypass_test(stores, BypassTestSettings(budget=700, budgets=((4, 2961),)), timed=False)
    assert {p.run_set.key: p.budget for p in plan.run_sets} == {2: 700, 4: 2961}
    with pytest.raises(InputError, match="no run set 3"):
        plan_bypass_test(stores, BypassTestSettings(budgets=((3, 2961),)), timed=False)
    with pytest.raises(InputError, match="--budget 4=0"):
        BypassTestSettings(budgets=((4, 0),))


def test_a_pair_that_repeats_one_searched_counts_once_searched_and_once_done(tmp_path):
    """Runs A, B, A, B: two pairs of final bests with one journal key; the second is read from the line the first
    wrote, and the progress still counts it done, so that a bar ends at its total."""
    import json

    from analyses.bypass.journal import Journal
    from analyses.cli.main import main
    from landscape.synthetic import bypass_family_peaks
    from tests.analyses.bypass.run_set_stores import spec

    problem = member("ridge")
    a, b = bypass_family_peaks(problem)
    fa, fb = (float(problem.evaluate(g).fitness) for g in (a, b))
    rows = [{"id": i, "run": i, "generation": 0, "genome": g.tolist(), "fitness": f, "populations": [0]}
            for i, (g, f) in enumerate([(a, fa), (b, fb), (a, fa), (b, fb)])]
    (tmp_path / "twice.jsonl").write_text("".join(json.dumps(r) + "\n" for r in rows))
    db = tmp_path / "twice.db"
    assert main(["import", str(tmp_path / "twice.jsonl"), "--problem", spec("ridge"), "--db", str(db)]) == 0
    plan = plan_bypass_test([str(db)], BypassTestSettings(budget=800, replicates=2, improvements=0, finals=2),
                            timed=False)
    assert len(plan.run_sets[0].pairs) == 2
    calls = []
    journal = Journal(tmp_path / "journal.jsonl")
    result = run_bypass_test(plan, progress=lambda what, n: calls.append(n), journal=journal)
    assert calls == [0, 1, 1]  # the first searched (started, done), the second read and done
    assert len((tmp_path / "journal.jsonl").read_text().splitlines()) == 1
    first, second = (r.detection for r in result.verdicts[0].pairs)
    assert first.verdict == second.verdict and first.evaluations == second.evaluations
