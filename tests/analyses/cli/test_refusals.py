"""Every input checked before any work, flags that mean nothing refused, and outputs that say where they went.

Issue 23, items 6, 8 and 14: a refusal leaves no folder, no cache and no half report; a flag ignored
in its context is an error; knockouts print both morphology shares in words and where they wrote.
"""

import shutil
import sqlite3

import pytest

from analyses.cli.knockout import summary_line
from tests.analyses.helpers import one_line_error, run


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    from analyses.cli.main import main

    path = tmp_path_factory.mktemp("refusals") / "good.db"
    assert main(["evolve", "--problem", "bypass:n_control=4", "--population", "12", "--generations", "3",
                 "--workers", "1", "--db", str(path)]) == 0
    return path


def files(folder):
    return sorted(p.name for p in folder.iterdir())


def test_knockout_of_an_unknown_individual_makes_no_cache(capsys, store):
    before = files(store.parent)
    code, _, err = run(capsys, "knockout", str(store), "--individual", "99999")
    assert code == 2 and one_line_error(err) and "no individual 99999" in err and files(store.parent) == before


def test_a_bad_cache_leaves_no_report_folder(capsys, store, tmp_path):
    (tmp_path / "notes.txt").write_text("not a cache\n")
    code, _, err = run(capsys, "report-landscape", str(store), "--out", str(tmp_path / "rep"), "--cache",
                       str(tmp_path / "notes.txt"))
    assert code == 2 and one_line_error(err) and "--cache" in err and files(tmp_path) == ["notes.txt"]


def test_a_corrupt_store_for_the_networks_is_refused_before_any_sampling(capsys, store, tmp_path):
    corrupt = tmp_path / "corrupt.db"
    shutil.copy(store, corrupt)
    with sqlite3.connect(corrupt) as con:
        con.execute("DROP TABLE individuals")
    code, out, err = run(capsys, "report-networks", "--problem", "bypass", "--stores", str(corrupt), "--runs", "2",
                         "--budget", "50", "--out", str(tmp_path / "rep"))
    assert code == 2 and one_line_error(err) and "individuals" in err and str(corrupt) in err and out == ""
    assert not (tmp_path / "rep").exists()


@pytest.mark.parametrize(("argv", "says"), [
    (["walks", "--problem", "bypass", "--share", "0.5"], "--share is a ridge walk's threshold"),
    (["walks", "--problem", "bypass", "--patience", "5"], "--patience ends an adaptive or ridge walk"),
    (["walks", "--problem", "bypass", "--step", "gaussian"], "needs its size, e.g. gaussian:0.01"),
    (["walks", "--problem", "bypass", "--step", "uniform"], "needs its size, e.g. uniform:0.1"),
])
def test_flags_that_mean_nothing_in_their_context_are_refused(capsys, argv, says):
    code, _, err = run(capsys, *argv, "--length", "2")
    assert code == 2 and one_line_error(err) and says in err


def test_project_refuses_plane_flags_without_a_plane(capsys, store, tmp_path):
    code, _, err = run(capsys, "project", str(store), "--axis", "0", "--grid", "5", "--out", str(tmp_path / "p"))
    assert code == 2 and one_line_error(err) and "--axis, --grid apply to a --plane" in err
    assert not (tmp_path / "p").exists()


def test_knockout_says_where_it_wrote_and_gives_both_shares(capsys, store, tmp_path):
    code, out, err = run(capsys, "knockout", str(store), "--improvements", "--plot", str(tmp_path / "f5.png"),
                         "--report", str(tmp_path / "rep"), "--cache", str(tmp_path / "c.db"))
    assert code == 0, err
    assert f"report written to {tmp_path / 'rep'}" in out and f"Fig. 5 written to {tmp_path / 'f5.png'}" in out
    assert "morphology share" in out and "the paper's, child minus morphology undone" in out
    assert "{" not in out and "n/a" not in out
    assert (tmp_path / "f5.png").exists() and (tmp_path / "rep" / "README.md").exists()


def test_a_summary_without_events_of_both_kinds_reads_as_words():
    line = summary_line({"run_set": 1, "events": 1, "total_gain": 0.0, "morphology_share": None,
                         "paper_morphology_share": None, "events_with_both": 0, "positive_interaction_share": None,
                         "labels": {}})
    assert line == ("run set 1: 1 event, total gain 0.00 ul, morphology share n/a (no total gain) (the paper's, child "
                    "minus morphology undone: n/a (no total gain)); none with both kinds of edit")
