"""The main job, ``landscape compare``, end to end on a tiny comparison."""

import json
import sqlite3

import numpy as np
import pytest

from analyses.cli.main import main
from landscape.evaluation import WALK_MIN_DISTANCE
from tests.analyses.helpers import one_line_error, run

ARGS = ["--runs", "2", "--population", "8", "--generations", "2", "--steps", "80", "--workers", "1"]


@pytest.fixture(scope="module")
def compared(tmp_path_factory):
    path = tmp_path_factory.mktemp("compare") / "c.db"
    assert main(["compare", "--db", str(path), *ARGS, "--json"]) == 0
    return path


def test_compare_reports_each_run_and_the_median(capsys, compared):
    code, out, _ = run(capsys, "compare", "--db", str(compared), "--resume", "--json")
    sets = json.loads(out)
    assert code == 0 and [s["run_set"] for s in sets] == [1, 2]
    con = sqlite3.connect(compared)
    for s in sets:
        assert len(s["runs"]) == 2 and all(r["run_set"] == s["run_set"] for r in s["runs"])
        assert s["median_best"] == float(np.median([r["fitness"] for r in s["runs"]]))
        for r in s["runs"]:
            (top,) = con.execute("SELECT MAX(i.fitness) FROM populations p JOIN individuals i ON i.id = p.individual "
                                 "WHERE p.run = ? AND p.generation = 2", (r["run"],)).fetchone()
            assert r["fitness"] == top and r["generations_completed"] == 2 and r["status"] == "completed"
            assert r["walker"] == (r["steps"] == r["max_steps"] == 80 and r["steps_upright"] == r["steps"]
                                   and r["alternating_touchdowns"] >= 4 and r["fitness"] >= WALK_MIN_DISTANCE)
            assert r["walker_evaluations"] == 0 and r["best_walker"] is None  # nothing walks in 80 steps
    con.close()
    assert sets[0]["mann_whitney_p"] is None and 0 < sets[1]["mann_whitney_p"] <= 1


def test_compare_never_overwrites(capsys, compared):
    before = compared.read_bytes()
    code, _, err = run(capsys, "compare", "--db", str(compared), *ARGS)
    assert code == 2 and one_line_error(err) and "--resume" in err and "--force" in err
    assert compared.read_bytes() == before


def test_compare_rejects_bad_run_sets(capsys, tmp_path):
    for bad in ("1,5", "1,1", "one"):
        with pytest.raises(SystemExit) as exit_:
            main(["compare", "--db", str(tmp_path / "x.db"), "--run-sets", bad])
        assert exit_.value.code == 2 and one_line_error(capsys.readouterr().err)
    assert not (tmp_path / "x.db").exists()
