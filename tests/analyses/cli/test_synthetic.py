"""A synthetic problem through the whole CLI, as a biped goes: evolve, runs, replay, lineage, knockout, reports."""

import json

import numpy as np
import pytest

from evolve import Lineage, SerialExecutor, create_runs, evolve_run, open_store
from evolve.config import GAConfig
from landscape import SimConfig, freeze_morphology, make_problem
from landscape.synthetic import bypass_problem
from tests.analyses.helpers import one_line_error, run

PROBLEM = "bypass:n_control=60,n_morphology=3"


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    from analyses.cli.main import main

    path = tmp_path_factory.mktemp("syn") / "b.db"
    assert main(["evolve", "--problem", PROBLEM, "--runs", "2", "--population", "20", "--generations", "6",
                 "--seed", "4", "--db", str(path)]) == 0
    return path


def test_the_store_holds_the_problem_and_every_logged_evaluation_replays(capsys, store):
    with Lineage(store) as lin:
        assert lin.problem(0)["factory"] == "bypass" and lin.run_set(0) is None and lin.group(0) == "bypass-60c3m"
        ids = lin.individuals()["id"].tolist()
        twin = bypass_problem(60, 3)
        for i in ids[::17]:
            ind = lin.individual(i)
            assert twin.evaluate(ind.genome).fitness == ind.fitness
    code, out, _ = run(capsys, "replay", str(store), "--individual", str(ids[-1]))
    assert code == 0 and "identical" in out
    code, out, _ = run(capsys, "runs", str(store), "--json")
    rows = json.loads(out)
    assert code == 0 and [r["run_set"] for r in rows] == ["bypass-60c3m"] * 2
    code, out, _ = run(capsys, "lineage", str(store), "--individual", str(rows[1]["best_individual"]), "--json")
    assert code == 0 and json.loads(out)[0]["origin"] == "initial"


def test_knockouts_and_both_reports_work_on_it(capsys, store, tmp_path):
    code, out, _ = run(capsys, "knockout", str(store), "--improvements", "--cache", str(tmp_path / "c.db"),
                       "--report", str(tmp_path / "ko"), "--json")
    data = json.loads(out)
    assert code == 0 and data["events"] and data["summary"][0]["run_set"] == "bypass-60c3m"
    for e in data["events"]:  # the decomposition adds up, on the exact landscape
        assert e["morphology_part"] + e["control_part"] + e["interaction"] == pytest.approx(e["gain"], abs=1e-12)
    readme = (tmp_path / "ko" / "README.md").read_text()
    assert "no body, so there are no paths" in readme and not (tmp_path / "ko" / "fig5.png").exists()
    code, out, _ = run(capsys, "report-evolution", str(store), "--out", str(tmp_path / "evo"), "--json")
    summary = json.loads(out)
    assert code == 0 and summary["run_sets"][0]["run_set"] == "bypass-60c3m"
    assert summary["run_sets"][0]["fall_baseline"] is None and (tmp_path / "evo" / "fitness.png").stat().st_size
    assert "synthetic landscapes): bypass-60c3m" in (tmp_path / "evo" / "README.md").read_text()


@pytest.mark.parametrize(("argv", "message"), [
    (["--problem", "nope"], "unknown problem 'nope'"),
    (["--problem", "bypass:n_control"], "expected KEY=VALUE"),
    (["--problem", "bypass:colour=3"], "bypass has no argument 'colour'; bypass takes n_control"),
    (["--problem", "rugged", "--steps", "40"], "do not apply to --problem"),
])
def test_bad_problems_are_refused_in_one_line(capsys, tmp_path, argv, message):
    from analyses.cli.main import main

    try:
        code = main(["evolve", *argv, "--db", str(tmp_path / "x.db")])
    except SystemExit as exc:
        code = exc.code
    err = capsys.readouterr().err
    assert code == 2 and one_line_error(err) and message in err and not (tmp_path / "x.db").exists()


def test_a_frozen_morphology_biped_round_trips_through_a_store(capsys, tmp_path):
    whole = make_problem(2, SimConfig(max_steps=100))
    body = whole.layout.random(np.random.default_rng(3))
    frozen = freeze_morphology(whole, body)
    path = tmp_path / "f.db"
    con = open_store(path, mode="create")
    for r in create_runs(con, 1, seed=2, problem=frozen.describe(), ga=GAConfig.scaled(8, generations=2)):
        evolve_run(con, r, frozen.layout, SerialExecutor(frozen))
    con.close()
    with Lineage(path) as lin:
        assert lin.run_set(0) == 2 and lin.problem(0)["name"] == "biped-set2/morphology-held"
        best = lin.best(0)
        assert len(best.genome) == 60
    code, out, _ = run(capsys, "replay", str(path), "--individual", str(best.id))
    assert code == 0 and "identical" in out
    assert whole.evaluate(frozen.embed(best.genome)).fitness == best.fitness
