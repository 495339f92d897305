"""The evolution report is computed once and written from its result: no store needed to write it."""

import json

import pytest

from analyses.cli.main import main
from analyses.evolution.render import write_report
from analyses.evolution.report import evolution_report
from evolve.evaluator import Evaluator
from evolve.lineage import Lineage
from landscape.errors import InputError


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    path = tmp_path_factory.mktemp("evo") / "m.db"
    assert main(["evolve", "--problem", "multilinear:n_control=6,n_morphology=2,seed=3", "--runs", "2",
                 "--population", "10", "--generations", "3", "--workers", "1", "--db", str(path)]) == 0
    return path


def test_a_result_renders_twice_alike_after_its_store_is_gone(store, tmp_path, monkeypatch):
    report = evolution_report([store])
    assert [len(c.runs) for c in report.sets] == [2] and report.synthetic == ("multilinear-8-seed3",)
    assert report.robustness == () and report.physics == ()  # a synthetic landscape has no body to lean
    assert len(report.curves) == 2 * 4 and len(report.costs) == 2
    moved = tmp_path / "moved.db"
    store.rename(moved)

    def refuse(*_, **__):
        raise AssertionError("the renderer read a store or evaluated a genome")

    monkeypatch.setattr(Lineage, "__init__", refuse)
    monkeypatch.setattr(Evaluator, "__init__", refuse)
    try:
        one = write_report(report, tmp_path / "a", title="T", command="landscape report-evolution m.db")
        write_report(report, tmp_path / "b", title="T", command="landscape report-evolution m.db")
    finally:
        moved.rename(store)
    a = {p.name: p.read_bytes() for p in sorted((tmp_path / "a").iterdir())}
    assert a == {p.name: p.read_bytes() for p in sorted((tmp_path / "b").iterdir())}
    assert sorted(a) == ["README.md", "fitness.png", "summary.json"]
    summary = json.loads(a["summary.json"])
    assert summary["run_sets"] == json.loads(json.dumps([c.to_dict() for c in report.sets]))
    assert one["run_sets"] == [c.to_dict() for c in report.sets]  # what it returns, it wrote
    assert summary["time_estimate"]["seconds_per_step"] == report.estimate.seconds_per_step
    readme = a["README.md"].decode()
    assert readme.startswith("# T\n") and "landscape report-evolution m.db" in readme
    assert "synthetic landscapes): multilinear-8-seed3." in readme and readme.count("| `m.db` |") == 2


def test_a_store_without_an_evaluated_generation_is_refused_before_anything_is_written(tmp_path):
    from evolve import GAConfig, create_runs, open_store
    from landscape import make_problem

    db = tmp_path / "e.db"
    con = open_store(db, mode="create")
    create_runs(con, 1, seed=0, problem=make_problem(1).describe(), ga=GAConfig.scaled(8))
    con.close()
    with pytest.raises(InputError, match="no evaluated generation"):
        evolution_report([db])
