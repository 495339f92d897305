"""``landscape stn``: per run set and merged STNs of stores, the sensitivity, and bad input."""

import json

import networkx as nx
import pytest

from analyses.cli.main import main
from tests.analyses.helpers import one_line_error, run


@pytest.fixture(scope="module")
def stores(tmp_path_factory):
    d = tmp_path_factory.mktemp("stn")
    paths = []
    for n in (1, 2):
        paths.append(str(d / f"set{n}.db"))
        assert main(["evolve", "--run-set", str(n), "--runs", "2", "--population", "6", "--generations", "3",
                     "--physics", "max_steps=40", "--db", paths[-1]]) == 0
    return paths


def test_two_run_sets_and_their_merged_network(capsys, stores, tmp_path):
    out = tmp_path / "stn"
    code, text, _ = run(capsys, "stn", *stores, "--out", str(out), "--precision", "1", "--precisions", "0,2",
                        "--grids", "4", "--json")
    data = json.loads(text)
    nets = data["networks"]
    assert code == 0 and data["runs"] == 4 and set(nets) == {"run set 1", "run set 2", "merged"}
    assert nets["merged"]["nodes"] == nets["run set 1"]["nodes"] + nets["run set 2"]["nodes"] - \
        nets["merged"]["shared_nodes"]
    assert [s["partition"] for s in data["sensitivity"]] == ["hypercube, 0 decimals", "hypercube, 2 decimals",
                                                             "PCA grid 4x4"]
    g = nx.read_graphml(out / "stn-merged.graphml")
    assert g.number_of_nodes() == nets["merged"]["nodes"] and (out / "stn.png").stat().st_size > 10_000
    code, text, _ = run(capsys, "stn", stores[1], "--out", str(tmp_path / "pca"), "--pca-grid", "5", "--json")
    assert code == 0 and json.loads(text)["partition"] == "PCA grid 5x5"


def test_a_budget_cuts_every_run_at_that_many_evaluations(capsys, stores, tmp_path):
    # population 6 (3 elites): generation 0 spends 6 evaluations and each generation after it 3 more
    code, text, _ = run(capsys, "stn", *stores, "--out", str(tmp_path / "b"), "--precision", "6", "--budget", "12",
                        "--json")
    data = json.loads(text)
    assert code == 0 and data["budget"] == 12
    # generations 0-2 a run (6 + 3 + 3), so at most three locations and two moves each, over 4 runs
    assert data["networks"]["merged"]["edges"] <= 8 and 4 < data["networks"]["merged"]["nodes"] <= 12
    code, text, _ = run(capsys, "stn", *stores, "--out", str(tmp_path / "w"), "--precision", "6", "--json")
    assert json.loads(text)["networks"]["merged"]["nodes"] > data["networks"]["merged"]["nodes"]


@pytest.mark.parametrize(("argv", "fragment"), [
    (["--budget", "0"], "--budget 0"),
    (["--budget", "5"], "spent 6 evaluations on its first generation"),
    (["--precision", "16"], "precision 16"),
    (["--pca-grid", "1"], "--pca-grid 1"),
    (["--pca-grid", "5", "--precision", "2"], "choose one"),
])
def test_bad_input_is_one_line(capsys, stores, tmp_path, argv, fragment):
    code, _, err = run(capsys, "stn", *stores, *argv, "--out", str(tmp_path / "o"))
    assert code == 2 and one_line_error(err) and fragment in err, err
    assert not (tmp_path / "o").exists()
