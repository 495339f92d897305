"""The matched null's journal: a run's null read back to the bit, a changed run drawn afresh, a cut line dropped."""

import json

import pytest

from analyses.knockout.matched_null import NullSettings, matched_null
from analyses.knockout.null_journal import NullJournal, null_key
from landscape.errors import InputError
from tests.analyses.knockout.test_matched_null import LAYOUT, PROBLEM, _events, _fitness

SETTINGS = NullSettings(draws=5, max_tries=200, batch=20, seed=3)


def test_a_runs_null_comes_back_from_its_journal_to_the_bit(tmp_path):
    imps = _events(1, runs=1, per_run=3)
    null = matched_null(imps, LAYOUT, _fitness, SETTINGS)
    key = null_key(PROBLEM, imps, SETTINGS)
    journal = NullJournal(tmp_path / "null.jsonl")
    assert journal.get(key, SETTINGS) is None
    journal.add(key, "run0", null)
    again = NullJournal(tmp_path / "null.jsonl").get(key, SETTINGS)
    assert again is not None and again == null  # every measure's float, every try count, the evaluations
    assert [e.kept for e in again.events] == [e.kept for e in null.events] and again.evaluations == null.evaluations


def test_another_setting_threshold_or_parent_is_another_key():
    imps = _events(1, runs=1, per_run=2)
    key = null_key(PROBLEM, imps, SETTINGS)
    assert key == null_key(PROBLEM, list(imps), SETTINGS)
    assert key != null_key(PROBLEM, imps, NullSettings(draws=6, max_tries=200, batch=20, seed=3))
    moved = [imps[0].__class__(**{**imps[0].__dict__, "threshold": imps[0].threshold + 1e-12}), imps[1]]
    assert key != null_key(PROBLEM, moved, SETTINGS)
    parent = imps[0].parent.copy()
    parent[0] = float(parent[0]) + 1e-15 if parent[0] < 0.5 else float(parent[0]) - 1e-15
    assert key != null_key(PROBLEM, [imps[0].__class__(**{**imps[0].__dict__, "parent": parent}), imps[1]], SETTINGS)


def test_a_line_cut_by_a_kill_is_dropped_and_a_foreign_file_refused(tmp_path):
    imps = _events(2, runs=2, per_run=2)
    by_run = [[i for i in imps if i.run == r] for r in ("run0", "run1")]
    path = tmp_path / "null.jsonl"
    journal = NullJournal(path)
    first = matched_null(by_run[0], LAYOUT, _fitness, SETTINGS)
    journal.add(null_key(PROBLEM, by_run[0], SETTINGS), "run0", first)
    whole = path.read_bytes()
    path.write_bytes(whole + b'{"version": 1, "key": "half a li')  # killed while writing the second run
    resumed = NullJournal(path)
    assert len(resumed.lines) == 1
    second = matched_null(by_run[1], LAYOUT, _fitness, SETTINGS)
    resumed.add(null_key(PROBLEM, by_run[1], SETTINGS), "run1", second)
    lines = path.read_text().splitlines()
    assert len(lines) == 2 and all(json.loads(x)["version"] == 1 for x in lines)
    assert path.read_bytes().startswith(whole)
    other = tmp_path / "other.jsonl"
    other.write_text('{"version": 1, "key": "k", "detection": {}, "aligned": true}\n')  # a test-bypass line
    with pytest.raises(InputError, match="is not a matched-null journal line"):
        NullJournal(other)


def test_a_journal_that_could_not_be_written_is_refused_before_any_work(tmp_path):
    (tmp_path / "afile").write_text("a file\n")
    with pytest.raises(InputError, match="is not a writable folder"):
        NullJournal(tmp_path / "afile" / "null.jsonl")  # its first line would fail hours in
    assert not NullJournal(tmp_path / "new" / "deeper" / "null.jsonl").lines  # missing folders are made at the first
