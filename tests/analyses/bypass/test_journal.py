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
    seen = []
    resumed = run_bypass_test(plan, journal=journal, progress=lambda what, done: seen.append((what, done)))
    assert journal.restored == 1 and _numbers(resumed) == _numbers(result)
    searched = [f"pair {k} of 3 ({c.label()})" for k, c in enumerate(plan.run_sets[0].pairs[1:], 2)]
    assert [(w.split(": ", 1)[1], d) for w, d in seen] == [(w, d) for w in searched for d in (0, 1)]  # pair 1 read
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


def _report(folder):
    """Every file of a test-bypass report, its wall times (a restored pair takes none) and command left out."""
    out = {}
    for p in sorted(folder.iterdir()):
        if p.name == "summary.json":
            s = json.loads(p.read_text())
            del s["minutes"], s["command"]
            for v in s["run_sets"].values():
                del v["minutes"]
            out[p.name] = s
        elif p.name == "README.md":
            text = p.read_text()
            head, cost = text.split("## Cost")
            out[p.name] = (head, [row.rsplit("|", 2)[0] for row in cost.splitlines()])  # the minutes column
        else:
            out[p.name] = p.read_bytes()
    return out


def test_a_report_from_restored_pairs_is_the_report_of_fresh_ones(whole, tmp_path):
    store, _, _, path = whole
    args = ["test-bypass", store, "--budget", "400", "--replicates", "2", "--workers", "1"]
    assert main([*args, "--out", str(tmp_path / "fresh")]) == 0
    copy = tmp_path / "copy.jsonl"
    copy.write_text(path.read_text())
    assert main([*args, "--journal", str(copy), "--out", str(tmp_path / "restored")]) == 0
    assert copy.read_text() == path.read_text()  # every pair read, none searched again
    fresh, restored = _report(tmp_path / "fresh"), _report(tmp_path / "restored")
    assert sum(name.endswith(".png") for name in fresh) == 3 and fresh == restored  # the figures too, byte for byte


def test_a_drawn_pair_whose_line_lacks_its_paths_is_searched_again(whole, tmp_path):
    _, plan, result, path = whole
    lines = [json.loads(x) for x in path.read_text().splitlines()]
    assert ["figure" in x["detection"] for x in lines] == [True, True, False]  # the report draws the first two
    del lines[0]["detection"]["figure"]
    thin = tmp_path / "thin.jsonl"
    thin.write_text("".join(json.dumps(x, sort_keys=True) + "\n" for x in lines))
    journal = Journal(thin)
    assert journaled(plan, journal) == 2
    assert _numbers(run_bypass_test(plan, journal=journal)) == _numbers(result) and journal.restored == 2
    assert "figure" in json.loads(thin.read_text().splitlines()[-1])["detection"]  # its fuller line added


def test_a_caller_that_draws_no_pair_reads_lines_without_figures_and_writes_them(whole, tmp_path):
    from analyses.bypass.journal import FIGURES

    _, plan, result, _ = whole
    bare = Journal(tmp_path / "bare.jsonl")
    assert _numbers(run_bypass_test(plan, journal=bare, figures=False)) == _numbers(result)
    lines = [json.loads(x) for x in (tmp_path / "bare.jsonl").read_text().splitlines()]
    assert len(lines) == 3 and not any("figure" in x["detection"] for x in lines)  # report-engines' lines
    again = Journal(tmp_path / "bare.jsonl")
    assert journaled(plan, again, figures=False) == 3 and journaled(plan, again) == 3 - min(FIGURES, 3)
    assert _numbers(run_bypass_test(plan, journal=again, figures=False)) == _numbers(result) and again.restored == 3


def test_a_setting_that_cannot_act_on_a_pair_does_not_change_its_key(whole, tmp_path, monkeypatch):
    # the end-dip line acts from 4 body loci: on this store's body the lines of a journal made with it off
    # (as every line was before the setting existed) serve; with 8 body loci they would not
    from dataclasses import replace

    from analyses.bypass import run_set_test
    from analyses.bypass.follow_settings import FollowSettings

    _, plan, _, path = whole
    assert plan.run_sets[0].searched.layout.morphology_loci.size < FollowSettings().along_loci
    copy = tmp_path / "copy.jsonl"
    copy.write_text(path.read_text())
    monkeypatch.setattr(run_set_test, "FollowSettings", lambda: replace(FollowSettings(), along_smooth=False))
    assert journaled(plan, Journal(copy)) == 3
    wide = str(peak_store(tmp_path, "ridge", name="wide", n_morphology=8))
    wide_plan = plan_bypass_test([wide], FAST, timed=False)
    lines = tmp_path / "wide-pairs.jsonl"
    run_bypass_test(wide_plan, journal=Journal(lines))
    monkeypatch.undo()
    assert journaled(wide_plan, Journal(lines)) == 0  # keyed with the line off: refused where it acts
