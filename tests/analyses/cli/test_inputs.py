"""Every input is checked before any work: stores, stores given twice, filters that match nothing, outputs."""

import pytest

from tests.analyses.helpers import one_line_error, run


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    from analyses.cli.main import main

    path = tmp_path_factory.mktemp("inputs") / "s.db"
    assert main(["evolve", "--problem", "bypass:n_control=8,n_morphology=2", "--population", "12",
                 "--generations", "3", "--db", str(path)]) == 0
    return path


def test_a_bad_second_store_is_refused_before_the_first_is_simulated(capsys, store, tmp_path):
    junk = tmp_path / "junk.db"
    junk.write_bytes(b"x" * 200)
    cache = tmp_path / "c.db"
    code, _, err = run(capsys, "knockout", str(store), str(junk), "--improvements", "--cache", str(cache))
    assert code == 2 and one_line_error(err) and str(junk) in err and not cache.exists()


@pytest.mark.parametrize("command", [["report-evolution", "--out", "{tmp}/r"], ["robustness"],
                                     ["knockout", "--improvements"]])
def test_the_same_store_twice_is_refused(capsys, store, tmp_path, command):
    name, *rest = command
    rest = [a.format(tmp=tmp_path) for a in rest]
    other = store.parent / "." / store.name  # the same file by another path
    code, _, err = run(capsys, name, str(store), str(other), *rest)
    assert code == 2 and one_line_error(err) and "are the same store; give each store once" in err
    assert not (tmp_path / "r").exists()


def test_a_run_set_filter_that_matches_nothing_says_so(capsys, store):
    code, _, err = run(capsys, "knockout", str(store), "--improvements", "--run-set", "3")
    assert code == 2 and one_line_error(err) and "--run-set 3 matches no run" in err and "bypass-8c2m" in err


def test_outputs_that_cannot_be_written_are_refused_before_any_work(capsys, store, tmp_path):
    afile = tmp_path / "a-file"
    afile.write_text("mine")
    code, _, err = run(capsys, "report-evolution", str(store), "--out", str(afile))
    assert code == 2 and one_line_error(err) and "it is a file" in err and afile.read_text() == "mine"
    cache = tmp_path / "c.db"
    code, _, err = run(capsys, "knockout", str(store), "--improvements", "--cache", str(cache), "--plot",
                       str(tmp_path / "no" / "f.png"))
    assert code == 2 and one_line_error(err) and "does not exist" in err and not cache.exists()
