"""The test-bypass journal: a test killed after any pair resumes from it to the same bits, and reuses no line
made under other settings."""

import json

import pytest

from analyses.bypass.journal import Journal
from analyses.bypass.run_set_test import BypassTestSettings, journaled, plan_bypass_test, run_bypass_test
from analyses.cli.main import main
from landscape.errors import InputError
from tests.analyses.bypass.run_set_stores import peak_store

FAST = BypassTestSettings(budget=400, replicates=2)


def _numbers(result):
    return [(v.name, v.median_relative, v.interval, v.evaluations, v.bound, v.test,
             [(r.choice.label(), r.aligned, r.detection.to_dict()) for r in v.pairs]) for v in result.verdicts]


@pytest.fixture(scope="module")
def whole(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("journal")
    store = str(peak_store(tmp, "ridge"))
    plan = plan_bypass_test([store], FAST, timed=False)
    journal = Journal(tmp / "pairs.jsonl")
    return store, plan, run_bypass_test(plan, journal=journal), tmp / "pairs.jsonl"


def test_a_test_killed_after_its_first_pair_resumes_to_the_same_numbers(whole, tmp_path):
    _, plan, result, path = whole
    lines = path.read_text().splitlines(keepends=True)
    assert len(lines) == 3 and [json.loads(x)["pair"] for x in lines] == [c.label() for c in plan.run_sets[0].pairs]
    cut = tmp_path / "cut.jsonl"
    cut.write_text(lines[0] + lines[1][:40])  # the first pair, and the second's line cut by a kill
    journal = Journal(cut)
    assert journaled(plan, journal) == 1
    resumed = run_bypass_test(plan, journal=journal)
    assert journal.restored == 1 and _numbers(resumed) == _numbers(result)
    assert cut.read_text() == "".join(lines)  # the cut line gone, each pair once, in order: the same journal
    again = Journal(cut)
    assert _numbers(run_bypass_test(plan, journal=again)) == _numbers(result) and again.restored == 3
    assert _numbers(run_bypass_test(plan)) == _numbers(result)  # and the same as a test without a journal


def test_a_line_is_used_only_under_the_settings_it_was_made_with(whole, tmp_path):
    store, _, _, path = whole
    other = plan_bypass_test([store], BypassTestSettings(budget=400, replicates=2, seed=7), timed=False)
    copy = tmp_path / "copy.jsonl"
    copy.write_text(path.read_text())
    assert journaled(other, Journal(copy)) == 0


def test_a_file_that_is_no_journal_is_refused_in_one_line_and_left_alone(whole, tmp_path):
    store, _, _, _ = whole
    bad = tmp_path / "notes.txt"
    bad.write_text("my notes\n")
    with pytest.raises(InputError, match="line 1 is not a test-bypass journal line"):
        Journal(bad)
    out = tmp_path / "report"
    assert main(["test-bypass", store, "--budget", "400", "--replicates", "2", "--journal", str(bad),
                 "--out", str(out)]) == 2
    assert bad.read_text() == "my notes\n" and not out.exists()


def test_the_dry_run_counts_the_pairs_the_journal_holds(whole, capsys):
    store, _, _, path = whole
    assert main(["test-bypass", store, "--budget", "400", "--replicates", "2", "--journal", str(path),
                 "--dry-run"]) == 0
    assert f"journal {path}: 3 of the 3 pairs done" in capsys.readouterr().err


def test_a_journal_may_live_in_the_report_folder_the_test_makes(whole, tmp_path):
    store, _, _, path = whole
    out = tmp_path / "byp"
    copy = out / "journal.jsonl"
    assert main(["test-bypass", store, "--budget", "400", "--replicates", "2", "--journal", str(copy),
                 "--out", str(out)]) == 0
    assert copy.read_text() == path.read_text() and (out / "README.md").exists()  # the same lines, and the report
