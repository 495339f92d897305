"""``landscape robustness`` and :mod:`analyses.start_robustness` on a tiny evolution."""

import json

import numpy as np
import pytest

from analyses.cli.main import main
from analyses.evolution.robustness import leaned_evaluations, start_robustness
from evolve.lineage import Lineage
from landscape import StartPose, bypass_problem
from tests.analyses.helpers import one_line_error, run


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    path = tmp_path_factory.mktemp("robust") / "s.db"
    assert main(["evolve", "--run-set", "2", "--runs", "2", "--population", "8", "--generations", "2",
                 "--steps", "300", "--seed", "4", "--db", str(path)]) == 0
    return path


def test_leaned_starts_are_the_problem_evaluated_from_those_starts(store):
    with Lineage(store) as lin:
        best = lin.best(1)
        r = start_robustness(lin, best.id, leans=(0.002, -0.002, 0.01))
        problem = lin.rebuild(1)
    direct = [problem.evaluate(best.genome, start=StartPose(lean=x)) for x in (0.002, -0.002, 0.01)]
    assert r.leaned_fitness == tuple(e.fitness for e in direct)
    assert r.leaned_steps == tuple(e.steps for e in direct)
    assert (r.run, r.individual, r.fitness) == (1, best.id, best.fitness)
    assert r.median == float(np.median(r.leaned_fitness)) and r.kept == r.median / best.fitness
    assert len(set(r.leaned_fitness)) == 3  # the leans really change the trajectory


def test_a_problem_without_a_body_is_refused():
    with pytest.raises(ValueError, match="no start to lean"):
        leaned_evaluations(bypass_problem(), np.zeros(3))


def test_cli_gives_every_runs_final_best(capsys, store):
    code, out, _ = run(capsys, "runs", str(store), "--json")
    bests = {r["run"]: r["best_individual"] for r in json.loads(out)}
    code, out, _ = run(capsys, "robustness", str(store), "--json", "--lean", "0.001")
    rows = json.loads(out)
    assert code == 0 and {r["run"]: r["individual"] for r in rows} == bests
    assert all(r["leans"] == [0.001] and len(r["leaned_fitness"]) == 1 for r in rows)
    code, out, _ = run(capsys, "robustness", str(store), "--individual", "3", "--json")
    assert code == 0 and [r["individual"] for r in json.loads(out)] == [3]


def test_a_lean_that_a_multi_start_run_scores_itself_is_refused(capsys, tmp_path):
    db = tmp_path / "m.db"
    assert main(["evolve", "--run-set", "1", "--population", "8", "--generations", "1", "--steps", "80",
                 "--physics", "starts=3", "--db", str(db)]) == 0
    capsys.readouterr()
    code, _, err = run(capsys, "robustness", str(db), "--lean", "0.001")
    assert code == 2 and one_line_error(err) and "scores itself" in err
    code, out, _ = run(capsys, "robustness", str(db), "--json")  # the default leans are other starts
    assert code == 0 and len(json.loads(out)) == 1


def test_a_store_of_a_function_problem_or_without_generations_is_refused(capsys, tmp_path):
    from evolve import GAConfig, SerialExecutor, create_runs, evolve_run, open_store

    fn = tmp_path / "f.db"
    con = open_store(fn, mode="create")
    problem = bypass_problem()
    ga = GAConfig.scaled(8, generations=1)
    for r in create_runs(con, 1, seed=1, problem=problem.describe(), ga=ga):
        evolve_run(con, r, problem.layout, SerialExecutor(problem))
    con.close()
    code, _, err = run(capsys, "robustness", str(fn))
    assert code == 2 and one_line_error(err) and "not a biped run" in err
    empty = tmp_path / "e.db"
    con = open_store(empty, mode="create")
    create_runs(con, 1, seed=1, problem={"run_set": 1, "config": {}}, ga=GAConfig.scaled(8))
    con.close()
    code, _, err = run(capsys, "robustness", str(empty))
    assert code == 2 and one_line_error(err) and "evolve first" in err


@pytest.mark.parametrize("argv", [["--lean", "0"], ["--lean", "x"], ["--individual", "10000"]])
def test_cli_refuses_bad_input_in_one_line(capsys, store, argv):
    code, _, err = run_safely(capsys, "robustness", str(store), *argv)
    assert code == 2 and one_line_error(err)


def test_cli_refuses_a_missing_store_and_one_individual_of_two_stores(capsys, store, tmp_path):
    code, _, err = run(capsys, "robustness", str(tmp_path / "none.db"))
    assert code == 2 and one_line_error(err) and "does not exist" in err
    code, _, err = run(capsys, "robustness", str(store), str(store), "--individual", "1")
    assert code == 2 and one_line_error(err) and "exactly one store" in err


def run_safely(capsys, *argv):
    """Like ``run``, but argparse's usage errors (SystemExit) count as an exit code too."""
    try:
        return run(capsys, *argv)
    except SystemExit as exc:
        out, err = capsys.readouterr()
        return exc.code, out, err
