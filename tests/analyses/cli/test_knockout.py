"""``landscape knockout`` on a small variable-morphology evolution: adding up, the cache, refusals."""

import json
import sqlite3

import pytest

from analyses.cli.main import main
from tests.analyses.helpers import one_line_error, run


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    path = tmp_path_factory.mktemp("ko") / "s.db"
    assert main(["evolve", "--run-set", "2", "--runs", "2", "--population", "12", "--generations", "4",
                 "--steps", "120", "--mutations", "4", "--db", str(path)]) == 0
    return path


@pytest.fixture(scope="module")
def synthetic_store(tmp_path_factory):
    """The same evolution on a multilinear landscape: knockouts of every mutant cost microseconds."""
    path = tmp_path_factory.mktemp("ko") / "m.db"
    assert main(["evolve", "--problem", "multilinear:n_control=8,n_morphology=3,seed=1", "--runs", "2",
                 "--population", "12", "--generations", "4", "--mutations", "4", "--db", str(path)]) == 0
    return path


def _logged(path):
    con = sqlite3.connect(path)
    out = {i: (f, o, p) for i, f, o, p in con.execute("SELECT id, fitness, origin, parent1 FROM individuals")}
    con.close()
    return out


def test_every_mutant_adds_up_and_replays_its_parent_and_child(capsys, synthetic_store, tmp_path):
    store = synthetic_store
    cache = tmp_path / "c.db"
    code, out, err = run(capsys, "knockout", str(store), "--mutants", "--cache", str(cache), "--json")
    data = json.loads(out)
    logged = _logged(store)
    mutants = [i for i, (_, o, _) in logged.items() if o == "mutation"]
    assert code == 0 and sorted(e["individual"] for e in data["events"]) == sorted(mutants)
    assert any(e["morphology_edits"] and e["control_edits"] for e in data["events"])
    for e in data["events"]:
        assert e["gain"] == pytest.approx(e["morphology_part"] + e["control_part"] + e["interaction"], abs=1e-9)
        assert e["child_fitness"] == logged[e["individual"]][0] and e["parent_fitness"] == logged[e["parent1"]][0]
        assert e["evaluations"] == 2 ** (e["morphology_edits"] + e["control_edits"])
        assert e["label"] in ("none", "magnitude", "sign", "reciprocal sign")
    assert data["cache"]["simulated"] > 0
    # the same knockout again simulates nothing
    code, out, err = run(capsys, "knockout", str(store), "--mutants", "--cache", str(cache), "--json")
    again = json.loads(out)
    assert code == 0 and again["cache"]["simulated"] == 0 and again["events"] == data["events"]
    assert "0 genomes evaluated" in err  # a synthetic problem is evaluated, not simulated


def test_improvements_include_crossovers_and_write_a_table(capsys, store, tmp_path):
    table = tmp_path / "t.csv"
    code, out, _ = run(capsys, "knockout", str(store), "--improvements", "--cache", str(tmp_path / "c.db"),
                       "--out", str(table), "--json")
    data = json.loads(out)
    assert code == 0 and data["events"]
    rows = table.read_text().strip().splitlines()
    assert len(rows) == 1 + len(data["events"]) and rows[0].startswith("store,run_set,run,generation")
    for e in data["events"]:
        assert e["gain"] > 0  # it beats the previous best, which is at least as fit as any elite parent
    s = data["summary"][0]
    assert s["run_set"] == 2 and s["events"] == len(data["events"])
    assert s["total_gain"] == pytest.approx(sum(e["gain"] for e in data["events"]))


def test_pool_workers_give_the_same_knockout(capsys, store, tmp_path):
    con = sqlite3.connect(store)
    (child,) = con.execute("SELECT individual FROM mutations GROUP BY individual HAVING COUNT(*) >= 3").fetchone()
    con.close()
    code, one, _ = run(capsys, "knockout", str(store), "--individual", str(child), "--cache",
                       str(tmp_path / "a.db"), "--json")
    code2, two, _ = run(capsys, "knockout", str(store), "--individual", str(child), "--cache",
                        str(tmp_path / "b.db"), "--workers", "2", "--json")
    a, b = json.loads(one), json.loads(two)
    assert code == code2 == 0 and a.pop("cache")["simulated"] == b.pop("cache")["simulated"] > 0
    assert a == b


def test_refusals_leave_the_store_alone(capsys, store, tmp_path):
    before = store.read_bytes()
    code, _, err = run(capsys, "knockout", str(store), "--individual", "0", "--cache", str(tmp_path / "c.db"))
    assert code == 2 and one_line_error(err) and "initial population" in err
    code, _, err = run(capsys, "knockout", str(store), "--individual", "99999", "--cache", str(tmp_path / "c.db"))
    assert code == 2 and one_line_error(err) and "no individual 99999" in err
    empty = tmp_path / "e.db"
    from evolve import GAConfig, create_runs, open_store
    from landscape import make_problem

    con = open_store(empty, mode="create")
    create_runs(con, 1, seed=0, problem=make_problem(2).describe(), ga=GAConfig.scaled(8))
    con.close()
    code, _, err = run(capsys, "knockout", str(empty), "--improvements")
    assert code == 2 and one_line_error(err) and "holds no individuals" in err
    junk = tmp_path / "junk.db"
    junk.write_bytes(b"x" * 100)
    code, _, err = run(capsys, "knockout", str(junk), "--improvements")
    assert code == 2 and one_line_error(err) and "not an SQLite database" in err
    assert store.read_bytes() == before


def test_report_and_plot_of_the_most_fig5_like_event(capsys, store, tmp_path):
    cache, report, plot = tmp_path / "c.db", tmp_path / "rep", tmp_path / "f5.png"
    code, out, _ = run(capsys, "knockout", str(store), "--improvements", "--cache", str(cache), "--report",
                       str(report), "--plot", str(plot), "--json")
    data = json.loads(out)
    assert code == 0 and plot.read_bytes()[:4] == b"\x89PNG" and (report / "fig5.png").exists()
    summary = json.loads((report / "summary.json").read_text())
    best = max(e["morphology_part"] for e in data["events"])
    assert summary["fig5_like"]["morphology_part"] == best and summary["paper_fig5"]["child_fitness"] == 23.17
    readme = (report / "README.md").read_text()
    assert f"individual {summary['fig5_like']['individual']}" in readme and "| 15.03 |" in readme
    assert len((report / "events.csv").read_text().strip().splitlines()) == 1 + len(data["events"])
    # the paths are cached with the fitnesses, so a second report need not simulate them
    from evolve.cache import EvaluationCache

    c = EvaluationCache(cache)
    (with_paths,) = c._con.execute("SELECT COUNT(*) FROM evaluations WHERE trajectory IS NOT NULL").fetchone()
    c.close()
    assert with_paths >= 2


def test_dry_run_prints_the_studys_plan_and_writes_nothing(capsys, synthetic_store, tmp_path):
    outputs = ["--cache", str(tmp_path / "c.db"), "--report", str(tmp_path / "r"), "--plot", str(tmp_path / "f.png"),
               "--out", str(tmp_path / "e.csv")]
    code, out, err = run(capsys, "knockout", str(synthetic_store), "--mutants", "--workers", "1", "--dry-run",
                         *outputs)
    assert code == 0 and out == "" and not list(tmp_path.iterdir())
    (line,) = [x for x in err.splitlines() if x.startswith("landscape knockout: plan: at most ")]
    planned = int(line.removeprefix("landscape knockout: plan: at most ").split()[0].replace(",", ""))
    code, out, _ = run(capsys, "knockout", str(synthetic_store), "--mutants", "--workers", "1", "--json", *outputs)
    assert code == 0 and planned == sum(e["evaluations"] for e in json.loads(out)["events"])  # every subset counted
