"""Every number a user gives has a bound checked before any work, and the refusal states it (issue 23: 5, 8, 13)."""

import argparse
import json

import pytest

from analyses.cli import bounds
from analyses.cli.problem_args import check_problem_args
from tests.analyses.helpers import one_line_error, run


def refused(capsys, *argv):
    """Runs a command that argparse refuses; returns its one line."""
    with pytest.raises(SystemExit) as exc:
        run(capsys, *argv)
    err = capsys.readouterr().err
    assert exc.value.code == 2 and one_line_error(err), err
    return err


def test_workers_are_at_most_the_cores_unless_the_environment_allows_more(capsys, monkeypatch):
    monkeypatch.setattr(bounds, "cpu_count", lambda: 2)
    monkeypatch.delenv(bounds.MAX_WORKERS_ENV, raising=False)
    with pytest.raises(argparse.ArgumentTypeError, match=r"more than the 2 this machine allows .*MAX_WORKERS"):
        bounds.workers("3")
    assert bounds.workers("2") == 2
    monkeypatch.setenv(bounds.MAX_WORKERS_ENV, "8")
    assert bounds.workers("8") == 8
    err = refused(capsys, "walks", "--problem", "bypass", "--workers", "1000")
    assert "1000 workers is more than the 8" in err


def test_the_default_workers_are_the_cores_or_the_environment(monkeypatch):
    monkeypatch.setattr(bounds, "cpu_count", lambda: 4)
    monkeypatch.delenv(bounds.MAX_WORKERS_ENV, raising=False)
    monkeypatch.delenv(bounds.WORKERS_ENV, raising=False)
    assert bounds.default_workers() == 4
    monkeypatch.setenv(bounds.WORKERS_ENV, "1")
    assert bounds.default_workers() == 1
    monkeypatch.setenv(bounds.WORKERS_ENV, "99")  # never above the cap
    assert bounds.default_workers() == 4


@pytest.mark.parametrize(("argv", "says"), [
    (["walks", "--problem", "bypass", "--walks", "1000000000"], "above the 100,000 allowed"),
    (["walks", "--problem", "bypass", "--seed", str(2**64)], "from 0 to 2**63 - 1"),
    (["agents", "--seed", str(2**64)], "from 0 to 2**63 - 1"),
    (["evolve", "--problem", "bypass", "--db", "x.db", "--steps", "99999999"], "above the 1,000,000 allowed"),
    (["project", "s.db", "--out", "o", "--grid", "1000000"], "above the 10,000 allowed"),
    (["report-landscape", "s.db", "--out", "o", "--grid", "1"], "at least 2"),
    (["knockout", "s.db", "--improvements", "--max-subset-edits", "40"], "above the 16 allowed"),
    (["smoothing", "s.db", "--starts", "1,100000"], "above the 1,000"),
    (["stn", "s.db", "--out", "o", "--pca-grid", "1000000"], "above the 10,000 allowed"),
])
def test_counts_beyond_their_bound_are_refused_at_parse_time(capsys, argv, says):
    assert says in refused(capsys, *argv)


def test_a_walk_study_beyond_memory_is_refused_with_the_memory_it_needs(capsys, tmp_path):
    code, out, err = run(capsys, "walks", "--problem", "bypass", "--walks", "100000", "--length", "1000000",
                         "--budget", "1000000", "--csv", str(tmp_path / "w"))
    assert code == 2 and one_line_error(err) and "over half this machine's" in err and "fewer --walks" in err
    assert not (tmp_path / "w").exists() and out == ""


@pytest.mark.parametrize(("spec", "says"), [
    ("multilinear:order=0", "order=0 is out of range; expected 2"),
    ("bypass:n_control=abc", "n_control=\"abc\" is not a whole number; bypass takes n_control"),
    ("bypass:bypass=3", "bypass=3 is not a JSON object of its settings"),
    ("bypass:n_control=true", "n_control=true is not a whole number"),
    ("bypass:n_control=1000000000", "expected 0 to 1,000"),
    ("bypass:n_control=600,n_morphology=600", "1,200 loci, above the 1,000 allowed"),
    ("bypass:foo=1", "bypass has no argument 'foo'"),
])
def test_problem_arguments_are_checked_against_the_factory(spec, says):
    name, _, rest = spec.partition(":")
    args = {}
    for item in rest.split(","):
        key, _, text = item.partition("=")
        try:
            args[key] = json.loads(text)
        except json.JSONDecodeError:
            args[key] = text
    with pytest.raises(argparse.ArgumentTypeError) as exc:
        check_problem_args(name, args)
    assert says in str(exc.value) and "Traceback" not in str(exc.value)


def test_what_a_factory_refuses_itself_gets_its_defaults_beside_it(capsys):
    code, _, err = run(capsys, "walks", "--problem", "bypass:n_control=0", "--length", "2")
    assert code == 2 and one_line_error(err)
    assert "needs at least one control" in err and "defaults n_control=2" in err


def test_a_tournament_larger_than_the_elites_is_refused(capsys, tmp_path):
    code, _, err = run(capsys, "evolve", "--problem", "bypass", "--population", "10", "--tournament", "6",
                       "--db", str(tmp_path / "s.db"))
    assert code == 2 and one_line_error(err) and "--tournament 6 is above the 5 elites" in err
    assert not (tmp_path / "s.db").exists()
