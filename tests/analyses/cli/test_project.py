"""``landscape project``: the PCA of lineages and fitness on planes through stored genomes."""

import json

import numpy as np
import pytest

from analyses.cli.main import main
from tests.analyses.helpers import one_line_error, run


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    path = tmp_path_factory.mktemp("project") / "b.db"
    assert main(["evolve", "--problem", "bypass", "--runs", "2", "--population", "10", "--generations", "4",
                 "--db", str(path)]) == 0
    return path


def test_the_pca_of_the_lineages(capsys, store, tmp_path):
    code, out, _ = run(capsys, "project", str(store), "--out", str(tmp_path / "pca"), "--json")
    data = json.loads(out)
    assert code == 0 and data["runs"] == 2 and data["genomes"] == 10 and sum(data["explained"]) <= 1
    assert (tmp_path / "pca" / "pca.png").stat().st_size > 10_000
    rows = (tmp_path / "pca" / "pca.csv").read_text().splitlines()
    assert rows[0] == "chain,group,kind,generation,fitness,pc1,pc2" and len(rows) == 11


def test_the_pca_of_chosen_populations(capsys, store, tmp_path):
    code, out, _ = run(capsys, "project", str(store), "--generations", "0,4", "--out", str(tmp_path / "pop"),
                       "--json")
    data = json.loads(out)
    # fitted on 2 runs x 2 generations x 10 individuals; the chains are drawn in that frame
    assert code == 0 and data["genomes"] == 40 and "generations 0,4" in data["fitted"]
    rows = [r.split(",") for r in (tmp_path / "pop" / "pca.csv").read_text().splitlines()[1:]]
    assert sum(r[2] == "population" for r in rows) == 40 and sum(r[2] == "best" for r in rows) == 10
    assert {r[3] for r in rows if r[2] == "population"} == {"0", "4"}
    code, _, err = run(capsys, "project", str(store), "--generations", "0,9", "--out", str(tmp_path / "bad"))
    assert code == 2 and one_line_error(err) and "no generation 9" in err and not (tmp_path / "bad").exists()


def test_planes_through_three_genomes_and_along_an_axis(capsys, store, tmp_path):
    code, out, _ = run(capsys, "project", str(store), "--plane", "0,3,7", "--grid", "9", "--out",
                       str(tmp_path / "p3"), "--json")
    three = json.loads(out)
    assert code == 0 and three["grid"] == [9, 9] and 0 < three["evaluations"] <= 81
    code, out, _ = run(capsys, "project", str(store), "--plane", "0,3", "--axis", "m0", "--grid", "9",
                       "--workers", "2", "--out", str(tmp_path / "p2"), "--json")
    along = json.loads(out)
    assert code == 0 and along["axis"] == "m0"
    fitness = [r.split(",")[2] for r in (tmp_path / "p2" / "plane.csv").read_text().splitlines()[1:]]
    # outside the genome box is blank, inside is evaluated: as many numbers as evaluations
    assert len(fitness) == 81 and sum(f != "" for f in fitness) == along["evaluations"]
    assert all(np.isfinite(float(f)) for f in fitness if f)


@pytest.mark.parametrize(("argv", "fragment"), [
    (["--plane", "0,0,3"], "same genome"),
    (["--plane", "0,3"], "needs --axis"),
    (["--plane", "0,3", "--axis", "ankle"], "not a locus"),
    (["--plane", "0,3,999999"], "no individual 999999"),
    (["--plane", "0,3,5", "--grid", "1"], "--grid 1"),
])
def test_bad_planes_are_one_line(capsys, store, tmp_path, argv, fragment):
    code, _, err = run(capsys, "project", str(store), *argv, "--out", str(tmp_path / "x"))
    assert code == 2 and one_line_error(err) and fragment in err, err


def test_bad_plane_ids_and_heights_are_refused_by_the_parser(capsys, store, tmp_path):
    for bad in (["--plane", "1"], ["--plane", "0,3,5", "--height", "inf"], ["--plane", "0,3,5", "--height", "0"],
                ["--plane", "0,3,5", "--height", "nan"]):
        with pytest.raises(SystemExit):
            main(["project", str(store), *bad, "--out", str(tmp_path / "x")])
        err = capsys.readouterr().err
        assert one_line_error(err) and ("--plane" in err or "--height" in err), err


def test_a_plane_over_its_budget_is_refused_before_any_evaluation(capsys, store, tmp_path):
    code, _, err = run(capsys, "project", str(store), "--plane", "0,3,7", "--grid", "9", "--budget", "50",
                       "--out", str(tmp_path / "b"))
    assert code == 2 and one_line_error(err) and "over --budget 50" in err and not (tmp_path / "b").exists()
    code, _, err = run(capsys, "project", str(store), "--plane", "0,3,7", "--budget", "0", "--out", str(tmp_path / "b"))
    assert code == 2 and one_line_error(err) and "--budget 0" in err


def test_run_sets_1_and_2_share_one_frame(capsys, tmp_path):
    stores = []
    for n in (1, 2):
        stores.append(str(tmp_path / f"set{n}.db"))
        assert main(["evolve", "--run-set", str(n), "--population", "6", "--generations", "1", "--physics",
                     "max_steps=40", "--db", stores[-1]]) == 0
    capsys.readouterr()
    code, out, _ = run(capsys, "project", *stores, "--generations", "1", "--out", str(tmp_path / "both"), "--json")
    data = json.loads(out)
    assert code == 0 and data["runs"] == 2 and data["genomes"] == 12
    groups = {r.split(",")[1] for r in (tmp_path / "both" / "pca.csv").read_text().splitlines()[1:]}
    assert groups == {"run set 1", "run set 2"}
    rugged = str(tmp_path / "rugged.db")
    assert main(["evolve", "--problem", "rugged", "--population", "4", "--generations", "1", "--db", rugged]) == 0
    capsys.readouterr()
    code, _, err = run(capsys, "project", stores[0], rugged, "--out", str(tmp_path / "bad"))
    assert code == 2 and one_line_error(err) and "different problems" in err
