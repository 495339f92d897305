"""The report's cost, counted from the archives before anything is simulated, against what the report then spends."""

from dataclasses import replace

import pytest

from analyses.cli.main import main
from analyses.knockout.matched_null import NullSettings
from analyses.replication.collect import collect
from analyses.replication.plan import plan_lines, replication_plan
from analyses.replication.study_result import replicate
from evolve import SerialExecutor
from evolve.study import run_study
from evolve.study_file import read_study
from tests.small_study import small_study

STUDY = small_study("""
[sets.2]
problem = {factory = "bypass", args = {n_control = 6}}
seeds = "11-13"
[sets.4]
problem = {factory = "bypass", args = {n_control = 5}}
seeds = "41-42"
""")


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    folder = tmp_path_factory.mktemp("plan")
    (folder / "study.toml").write_text(STUDY)
    study = read_study(folder / "study.toml")
    run_study(study, SerialExecutor)
    return study


def test_the_knockouts_count_is_what_they_evaluate_and_the_null_lies_within_its_bounds(study):
    null = NullSettings(draws=4, max_tries=60, batch=10)
    runs = collect(study)
    plan = replication_plan(runs, knockouts=True, null=null)
    assert plan.rescore_evaluations == 0  # not the biped: nothing to score again, as the report does
    done = replicate(study, rescoring=False, knockouts=True, null=null)
    assert plan.knockout_evaluations == done.knockouts.evaluations  # every subset, real and unselected random
    assert plan.improvements == sum(len(s.events) for s in done.knockouts.sets)
    assert plan.paths == 3 * sum(any(e.knockout.morphology_edits for e in s.events) for s in done.knockouts.sets)
    assert plan.null.events == sum(len(s.null.events) for s in done.knockout_null.sets)
    assert plan.null.fewest <= done.knockout_null.evaluations <= plan.null.most
    assert plan.seconds_per_evaluation == pytest.approx(sum(r.seconds for r in runs.runs) /
                                                        sum(r.evaluations for r in runs.runs))
    text = "\n".join(plan_lines(plan))
    assert f"at most {plan.knockout_evaluations:,} evaluations" in text and "matched null: " in text


def test_dry_run_prints_the_plan_writes_nothing_and_refuses_check_beside_it(study, capsys):
    before = sorted(p.name for p in study.path.parent.iterdir())
    assert main(["report-replication", str(study.path), "--dry-run", "--knockouts"]) == 0
    out, err = capsys.readouterr()
    assert out == "" and "landscape report-replication: plan: 5 archived runs" in err and "plan: knockouts: " in err
    assert sorted(p.name for p in study.path.parent.iterdir()) == before
    assert main(["report-replication", str(study.path), "--dry-run", "--check"]) == 2
    err = capsys.readouterr().err
    assert "--dry-run and --check each only read" in err and len(err.strip().splitlines()) == 1


def test_a_dry_run_counts_the_null_journals_lines_and_says_when_they_are_read(study, capsys, tmp_path):
    null = NullSettings(draws=4, max_tries=60, batch=10)
    journal = tmp_path / "null.jsonl"
    replicate(study, rescoring=False, knockouts=True, null=null, null_journal=journal)
    lines = len(journal.read_text().splitlines())
    assert main(["report-replication", str(study.path), "--dry-run", "--knockouts", "--null-draws", "4",
                 "--null-journal", str(journal)]) == 0
    err = capsys.readouterr().err
    assert f"matched null journal {journal}: {lines} runs' null, left out of the count above" in err
    assert "known only once the knockouts are run" in err
    full = replication_plan(collect(study), knockouts=True, null=null).null
    assert f"the null of {lines} runs ({full.events} events) read from the journal" in err


def test_the_runs_a_null_journal_holds_leave_the_nulls_bound_and_the_rest_stay(study):
    null = NullSettings(draws=4, max_tries=60, batch=10)
    runs = collect(study)
    full = replication_plan(runs, knockouts=True, null=null)
    edited = [r.path.name for r in runs.runs
              if replication_plan(replace(runs, runs=(r,)), knockouts=True, null=null).null.events]
    assert len(edited) >= 2  # the study has runs with body-editing events to hold and to leave
    part = replication_plan(runs, knockouts=True, null=null, journaled={edited[0], "not-a-run.lineage"})
    one = replication_plan(replace(runs, runs=tuple(r for r in runs.runs if r.path.name == edited[0])),
                           knockouts=True, null=null).null
    assert (part.null.read, part.null.read_events) == (1, one.events)
    assert part.null.events == full.null.events - one.events and part.null.most == full.null.most - one.most
    assert part.knockout_evaluations == full.knockout_evaluations  # the knockouts are measured all the same
