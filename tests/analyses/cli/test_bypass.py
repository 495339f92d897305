"""``landscape bypass`` end to end on stores of synthetic problems, and its bad input."""

import json

import pytest

from analyses.cli.main import main
from tests.analyses.helpers import one_line_error, run


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    path = tmp_path_factory.mktemp("bypass") / "b.db"
    assert main(["evolve", "--problem", "bypass", "--runs", "3", "--population", "10", "--generations", "3",
                 "--db", str(path)]) == 0
    return path


def test_final_bests_and_pairs(capsys, store, tmp_path):
    code, out, _ = run(capsys, "bypass", str(store), "--final-bests", "--pair", "0,5", "--replicates", "2",
                       "--budget", "300", "--out", str(tmp_path / "rep"), "--json")
    data = json.loads(out)
    assert code == 0 and len(data["pairs"]) == 1 + 3 and data["test"]["pairs"] == 4
    verdicts = {"bypass", "no bypass (control path high)", "no bypass (barrier in both)"}
    assert all(p["verdict"] in verdicts and len(p["frozen"]) == 2 for p in data["pairs"])
    assert data["evaluations"] == sum(p["evaluations"] for p in data["pairs"]) > 0
    assert not data["pairs"][0]["aligned"]  # not a biped: nothing to relabel
    assert len(list((tmp_path / "rep").glob("pair-*.png"))) == 4
    assert json.loads((tmp_path / "rep" / "summary.json").read_text())["test"] == data["test"]
    code, out, _ = run(capsys, "bypass", str(store), "--pair", "0,5", "--replicates", "1", "--budget", "300")
    assert code == 0 and "bypass in" in out and "one-sided Wilcoxon" in out


@pytest.mark.parametrize(("argv", "fragment"), [
    (["--final-bests", "--budget", "0"], "--budget 0"),
    (["--final-bests", "--budget", "5"], "straight path alone needs"),
    ([], "give --pair"),
    (["--pair", "0,999999"], "no individual 999999"),
])
def test_bad_input_is_one_line(capsys, store, argv, fragment):
    code, _, err = run(capsys, "bypass", str(store), *argv)
    assert code == 2 and one_line_error(err) and fragment in err, err


def test_two_stores_with_pair_and_a_problem_without_a_body(capsys, store, tmp_path):
    code, _, err = run(capsys, "bypass", str(store), str(store), "--pair", "0,1")
    assert code == 2 and one_line_error(err)
    flat = tmp_path / "flat.db"
    assert main(["evolve", "--problem", "rugged:n_morphology=0", "--runs", "2", "--population", "6",
                 "--generations", "1", "--db", str(flat)]) == 0
    capsys.readouterr()
    code, _, err = run(capsys, "bypass", str(flat), "--final-bests")
    assert code == 2 and one_line_error(err) and "no morphological locus" in err
    for bad in (["--pair", "1"], ["--pair", "3,3"], ["--final-bests", "--quantile", "0.7"],
                ["--final-bests", "--seed", "-5"]):
        with pytest.raises(SystemExit):
            main(["bypass", str(store), *bad])
        err = capsys.readouterr().err
        assert one_line_error(err) and ("--pair" in err or "--quantile" in err or "--seed" in err), err


def test_morphological_improvements_and_a_smoothed_biped(capsys, store, tmp_path):
    from evolve import Lineage

    with Lineage(store) as lin:
        steps = [lin.morphological_improvements(r) for r in range(3)]
    best = max((row for df in steps for row in df.itertuples()), key=lambda r: r.gain, default=None)
    if best is not None:  # the largest gain is the one pair --improvements 1 takes
        code, out, _ = run(capsys, "bypass", str(store), "--improvements", "1", "--replicates", "1", "--budget", "100",
                           "--json")
        (pair,) = json.loads(out)["pairs"]
        assert code == 0 and (pair["a"], pair["b"]) == (best.parent, best.child) and best.body_mutations >= 1
    db = tmp_path / "biped.db"
    assert main(["evolve", "--run-set", "2", "--population", "6", "--generations", "1", "--steps", "40",
                 "--db", str(db)]) == 0
    capsys.readouterr()
    code, out, _ = run(capsys, "bypass", str(db), "--pair", "0,8", "--replicates", "1", "--budget", "30",
                       "--starts", "3", "--json")
    data = json.loads(out)
    assert code == 0 and data["settings"]["starts"] == 3 and data["pairs"][0]["aligned"] is True
    assert data["pairs"][0]["distance_after"] <= data["pairs"][0]["distance_before"]
    code, _, err = run(capsys, "bypass", str(store), "--final-bests", "--starts", "3")
    assert code == 2 and one_line_error(err) and "has no starts" in err
