"""An STN study is written from its result alone: no store read, no PCA fitted, the numbers the result's."""

import json

import networkx as nx
import pytest

from analyses.cli.main import main
from analyses.stn import study as stn
from analyses.stn.render import write_stn_report
from analyses.stn.study import Partition, stn_study


def _refuse(*args, **kwargs):
    raise AssertionError("the renderer computed")


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    db = tmp_path_factory.mktemp("stn") / "b.db"
    assert main(["evolve", "--problem", "bypass", "--population", "8", "--generations", "3", "--runs", "2",
                 "--workers", "1", "--db", str(db)]) == 0
    return str(db)


def test_the_files_are_the_result_s_and_nothing_is_read_again(store, tmp_path, monkeypatch):
    result = stn_study([store], Partition("hypercube", 1), [Partition("pca", 4)])
    for name in ("read_lineages", "open_lineage", "fit_pca", "stn_graph", "stn_metrics"):
        monkeypatch.setattr(stn, name, _refuse)
    path = write_stn_report(result, tmp_path / "o")
    summary = json.loads(path.read_text())
    assert {k: summary[k] for k in ("partition", "runs", "best", "budget", "networks", "sensitivity")} == \
        json.loads(json.dumps(result.to_dict()))
    assert summary["runs"] == 2 and summary["sensitivity"][0]["partition"] == "PCA grid 4x4"
    (name,) = result.networks
    g = nx.read_graphml(tmp_path / "o" / f"stn-{name}.graphml")
    assert set(g) == set(result.networks[name]) == set(result.layout.pos)
    assert (tmp_path / "o" / "stn.png").stat().st_size > 0
