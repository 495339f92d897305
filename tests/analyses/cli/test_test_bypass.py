"""``landscape test-bypass`` end to end on stores whose answer is known, its dry run, and its bad input."""

import json

import pytest

from analyses.cli.main import main
from tests.analyses.bypass.run_set_stores import peak_store
from tests.analyses.helpers import one_line_error, run


@pytest.fixture(scope="module")
def ridge(tmp_path_factory):
    return peak_store(tmp_path_factory.mktemp("test-bypass"), "ridge")


def test_a_report_of_one_verdict(capsys, ridge, tmp_path):
    out = tmp_path / "rep"
    code, stdout, _ = run(capsys, "test-bypass", str(ridge), "--improvements", "1", "--final-pairs", "1", "--budget",
                          "400", "--replicates", "2", "--out", str(out))
    assert code == 0 and "bypass in 2 of 2 pairs" in stdout and "some pairs hold a bypass" in stdout
    summary = json.loads((out / "summary.json").read_text())
    (verdict,) = summary["run_sets"].values()
    assert verdict["test"]["bypasses"] == 2 and verdict["bound"]["shown"] and verdict["pairs"] == 2
    assert summary["evaluations"] == verdict["evaluations"] > 0
    rows = (out / "pairs.csv").read_text().splitlines()
    assert len(rows) == 3 and rows[1].split(",")[1] == "improvement" and "final bests" in rows[2]
    assert len((out / "replicates.csv").read_text().splitlines()) == 1 + 2 * 2
    assert (out / "verdicts.png").stat().st_size > 0 and "![verdicts](verdicts.png)" in (out / "README.md").read_text()


def test_a_dry_run_plans_and_writes_nothing(capsys, ridge, tmp_path):
    code, stdout, err = run(capsys, "test-bypass", str(ridge), "--dry-run", "--measure-starts", "3",
                            "--out", str(tmp_path / "rep"))
    assert code == 0 and stdout == "" and not (tmp_path / "rep").exists()
    assert "3 pairs (1 of 1 improvements, 2 of 2 pairs of final bests), 2961 evaluations a path x 3" in err
    assert "landscape test-bypass: plan: about" in err


def test_bad_input_is_one_line_and_writes_nothing(capsys, ridge, tmp_path):
    out = tmp_path / "rep"
    other = peak_store(tmp_path, "ridge", name="wider", peak_width=0.35)
    flat = tmp_path / "flat.db"
    assert main(["evolve", "--problem", "rugged:n_morphology=0", "--runs", "2", "--population", "6",
                 "--generations", "1", "--db", str(flat)]) == 0
    plain = tmp_path / "plain.db"
    assert main(["evolve", "--problem", "bypass", "--runs", "2", "--population", "6", "--generations", "1",
                 "--db", str(plain)]) == 0
    capsys.readouterr()
    cases = [([str(ridge), str(other)], "two problems"), ([str(flat)], "no morphological locus"),
             ([str(plain), "--starts", "3"], "has no starts"), ([str(ridge), "--detection", "5/4"], "--detection"),
             ([str(ridge), "--quantile", "0.6"], "quantile"), ([str(ridge), "--run-sets", "2"], "--run-sets 2: no"),
             ([str(ridge), "--budget", "2=500"], "no run set 2")]
    for argv, fragment in cases:
        code, _, err = run(capsys, "test-bypass", *argv, "--out", str(out))
        assert code == 2 and one_line_error(err) and fragment in err and not out.exists(), (argv, err)
    for flag, k in (("--starts", "0"), ("--starts", "1001"), ("--measure-starts", "0"), ("--measure-starts", "2000"),
                    ("--budget", "2=x"), ("--budget", "2=100,2=200"), ("--budget", "4=0")):
        with pytest.raises(SystemExit) as stop:
            main(["test-bypass", str(ridge), flag, k, "--out", str(out)])
        err = capsys.readouterr().err
        assert stop.value.code == 2 and one_line_error(err) and flag in err and not out.exists(), err
