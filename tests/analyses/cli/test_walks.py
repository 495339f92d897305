"""``landscape walks`` end to end: synthetic problems, stores, executors, and bad input."""

import csv
import json

import pytest

from analyses.cli.main import main
from tests.analyses.helpers import one_line_error, run


def test_walks_on_a_synthetic_problem_in_both_spaces(capsys, tmp_path):
    code, out, _ = run(capsys, "walks", "--problem", "bypass:n_control=4,n_morphology=2", "--walks", "3",
                       "--length", "50", "--csv", str(tmp_path / "w"), "--json")
    data = json.loads(out)
    assert code == 0 and [w["space"] for w in data["walks"]] == ["full"] * 3 + ["control"] * 3
    assert all(w["steps"] == 50 and w["evaluations"] == 51 for w in data["walks"])
    assert data["spread"]["full"]["r1"]["walks"] == 3 and data["settings"]["step"] == {"kind": "replace", "k": 1}
    # twins start from the same genome in both spaces
    assert [w["start_fitness"] for w in data["walks"][:3]] == [w["start_fitness"] for w in data["walks"][3:]]
    with open(tmp_path / "w" / "walk-003-control.csv") as f:
        rows = list(csv.reader(f))
    # whole genomes under the loci's names in both spaces; the control walk's body genes never move
    assert rows[0][:3] == ["index", "tries", "fitness"] and len(rows) == 52 and len(rows[0]) == 3 + 6
    with open(tmp_path / "w" / "walk-000-full.csv") as f:
        assert next(csv.reader(f)) == rows[0]
    body = [i for i, name in enumerate(rows[0]) if name.startswith("m")]
    assert body and all(len({r[i] for r in rows[1:]}) == 1 for i in body)
    assert len((tmp_path / "w" / "walks.csv").read_text().splitlines()) == 7


def test_walks_from_a_store_are_the_same_on_two_workers(capsys, tmp_path):
    db = tmp_path / "s.db"
    assert main(["evolve", "--run-set", "2", "--population", "6", "--generations", "1", "--steps", "60",
                 "--db", str(db)]) == 0
    capsys.readouterr()
    outs = []
    for workers in ("1", "2"):
        code, out, _ = run(capsys, "walks", "--store", str(db), "--final-bests", "--individual", "2", "--length", "6",
                           "--kind", "adaptive", "--patience", "3", "--step", "gaussian:0.05", "--workers", workers,
                           "--json")
        assert code == 0
        outs.append(json.loads(out)["walks"])
    # the same walks; two workers evaluate two candidates at a time, so they may ask for more
    same = [{k: v for k, v in w.items() if k != "evaluations"} for w in outs[0]]
    assert same == [{k: v for k, v in w.items() if k != "evaluations"} for w in outs[1]]
    assert all(b["evaluations"] >= a["evaluations"] for a, b in zip(outs[0], outs[1], strict=True))
    assert [w["start"] for w in outs[0]] == ["run 0 id 2", "run 0 id 8"] * 2


@pytest.mark.parametrize(("argv", "fragment"), [
    (["--problem", "bypass", "--budget", "0"], "--budget 0"),
    (["--problem", "bypass", "--step", "levy:1"], "expected replace:K"),
    (["--run-set", "1", "--space", "control", "--steps", "30"], "no morphological locus"),
    (["--problem", "bypass", "--individual", "3"], "add --store"),
    (["--problem", "bypass", "--kind", "ridge", "--patience", "0"], "patience"),
    (["--problem", "bypass", "--kind", "ridge", "--share", "nan"], "--share"),
    (["--problem", "bypass", "--kind", "ridge", "--share", "-3"], "--share"),
])
def test_bad_walks_are_one_line(capsys, argv, fragment):
    try:
        code = main(["walks", *argv])
    except SystemExit as exc:
        code = exc.code
    err = capsys.readouterr().err
    assert code == 2 and one_line_error(err) and fragment in err, err


def test_bad_stores_and_individuals_are_one_line(capsys, tmp_path):
    junk = tmp_path / "junk.db"
    junk.write_text("not a store")
    code, _, err = run(capsys, "walks", "--store", str(junk), "--final-bests")
    assert code == 2 and one_line_error(err)
    db = tmp_path / "s.db"
    assert main(["evolve", "--problem", "bypass", "--population", "6", "--generations", "1", "--db", str(db)]) == 0
    capsys.readouterr()
    code, _, err = run(capsys, "walks", "--store", str(db), "--individual", "999")
    assert code == 2 and one_line_error(err) and "no individual 999" in err
    code, _, err = run(capsys, "walks", "--store", str(db), "--final-bests", "--problem", "bypass")
    assert code == 2 and one_line_error(err) and "the store's" in err


def test_walks_from_genome_files_and_a_genome_of_the_wrong_length(capsys, tmp_path):
    good, short = tmp_path / "good.txt", tmp_path / "short.txt"
    good.write_text("0.1 -0.2 0.3")
    short.write_text("0.1 0.2")
    code, out, _ = run(capsys, "walks", "--problem", "bypass", "--start", str(good), "--length", "5", "--json")
    data = json.loads(out)
    assert code == 0 and [w["start"] for w in data["walks"]] == [str(good)] * 2
    code, _, err = run(capsys, "walks", "--problem", "bypass", "--start", str(short))
    assert code == 2 and one_line_error(err) and "expects 3" in err
    code, _, err = run(capsys, "walks", "--store", str(tmp_path / "any.db"), "--final-bests", "--start", str(good))
    assert code == 2 and one_line_error(err) and "use one of them" in err
