"""The evolution commands, end to end on a tiny evolution."""

import itertools
import json

import pytest

from analyses.cli.main import main
from tests.analyses.helpers import one_line_error, run


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    path = tmp_path_factory.mktemp("cli") / "s.db"
    assert main(["evolve", "--run-set", "1", "--runs", "2", "--population", "8", "--generations", "2",
                 "--steps", "80", "--db", str(path)]) == 0
    return path


def test_runs_json(capsys, store):
    code, out, _ = run(capsys, "runs", str(store), "--json")
    rows = json.loads(out)
    assert code == 0 and [r["run"] for r in rows] == [0, 1]
    for r in rows:
        assert {"run", "run_set", "seed", "generations_completed", "best_fitness", "best_individual"} <= set(r)
        assert r["generations_completed"] == 2 and r["status"] == "completed"


def test_replay_matches(capsys, store):
    code, out, _ = run(capsys, "replay", str(store), "--individual", "9", "--json")
    data = json.loads(out)
    assert code == 0 and data["match"] is True and data["logged_fitness"] == data["replayed_fitness"]


def test_lineage_walks_back_to_the_initial_population(capsys, store):
    import sqlite3

    con = sqlite3.connect(store)
    (best,) = con.execute("SELECT MAX(id) FROM individuals").fetchone()  # born in the last generation
    con.close()
    code, out, _ = run(capsys, "lineage", str(store), "--individual", str(best), "--json")
    steps = json.loads(out)
    assert code == 0 and steps[0]["origin"] == "initial" and steps[-1]["individual"] == best and len(steps) >= 2
    assert all(s["run"] == 1 for s in steps)
    for prev, s in itertools.pairwise(steps):
        assert s["parent1"] == prev["individual"] and s["generation"] > prev["generation"]
        assert s["gain"] == s["fitness"] - prev["fitness"]
        assert (s["crossover_point"] is not None) == (s["origin"] == "crossover")
        assert (len(s["mutations"]) > 0) == (s["origin"] == "mutation")
    code, text, _ = run(capsys, "lineage", str(store), "--individual", str(best))
    assert code == 0 and len([x for x in text.splitlines() if x.strip()]) == 1 + len(steps) + sum(
        len(s["mutations"]) for s in steps)


def test_existing_store_is_not_overwritten(capsys, store):
    before = store.read_bytes()
    code, _, err = run(capsys, "evolve", "--db", str(store), "--population", "8", "--generations", "1")
    assert code == 2 and one_line_error(err) and "--force" in err
    assert store.read_bytes() == before


def test_foreign_and_corrupt_files_are_refused_and_untouched(capsys, tmp_path):
    junk = tmp_path / "junk.db"
    junk.write_bytes(b"not a database at all" * 10)
    for argv in (["runs", str(junk)], ["evolve", "--db", str(junk), "--force", "--population", "8"],
                 ["replay", str(junk), "--individual", "0"], ["lineage", str(junk), "--individual", "0"]):
        code, _, err = run(capsys, *argv)
        assert code == 2 and one_line_error(err) and "not an SQLite database" in err
        assert junk.read_bytes() == b"not a database at all" * 10


def test_unknown_individual_and_missing_store(capsys, store, tmp_path):
    code, _, err = run(capsys, "replay", str(store), "--individual", "100000")
    assert code == 2 and one_line_error(err) and "no individual 100000" in err
    code, _, err = run(capsys, "lineage", str(store), "--individual", "100000")
    assert code == 2 and one_line_error(err) and "no individual 100000" in err and "ids run from 0" in err
    code, _, err = run(capsys, "runs", str(tmp_path / "none.db"))
    assert code == 2 and one_line_error(err) and "does not exist" in err


def test_replay_and_lineage_take_a_run_set_filter(capsys, store):
    code, out, _ = run(capsys, "lineage", str(store), "--individual", "3", "--run-set", "1", "--json")
    assert code == 0 and json.loads(out)[-1]["individual"] == 3
    for command in ("replay", "lineage"):
        code, _, err = run(capsys, command, str(store), "--individual", "3", "--run-set", "2")
        assert code == 2 and one_line_error(err) and "--run-set 2 matches no run" in err, err


def test_newer_schema_is_refused(capsys, tmp_path, store):
    import shutil
    import sqlite3

    newer = tmp_path / "newer.db"
    shutil.copy(store, newer)
    con = sqlite3.connect(newer)
    with con:
        con.execute("UPDATE meta SET value = '99' WHERE key = 'schema_version'")
    con.close()
    code, _, err = run(capsys, "runs", str(newer))
    assert code == 2 and one_line_error(err) and "newer" in err


def test_ga_flags_are_stored_and_resume_extends(capsys, tmp_path):
    path = tmp_path / "g.db"
    code, _, _ = run(capsys, "evolve", "--run-set", "1", "--population", "10", "--generations", "1", "--elites", "4",
                     "--crossover-pairs", "1", "--mutations", "2", "--tournament", "2", "--steps", "60",
                     "--db", str(path))
    assert code == 0
    import sqlite3

    con = sqlite3.connect(path)
    (ga,) = con.execute("SELECT ga FROM runs").fetchone()
    con.close()
    assert json.loads(ga) == {"population": 10, "generations": 1, "elites": 4, "crossover_pairs": 1, "mutants": 4,
                              "tournament": 2, "mutations_mean": 2.0, "reuse_clones": True}
    code, _, err = run(capsys, "evolve", "--db", str(path), "--resume", "--generations", "0")
    assert code == 2 and one_line_error(err) and "only raises" in err
    code, _, _ = run(capsys, "evolve", "--db", str(path), "--resume", "--generations", "3")
    assert code == 0
    rows = json.loads(run(capsys, "runs", str(path), "--json")[1])
    assert rows[0]["generations_completed"] == 3 and rows[0]["status"] == "completed"


def test_a_store_being_written_is_refused_to_a_second_process(store):
    import os
    import subprocess
    import sys

    from evolve import open_store

    con = open_store(store, mode="append")  # this process now writes the store (in WAL mode)
    before = store.read_bytes()
    try:
        for argv in (["--resume"], ["--force", "--population", "8"]):
            out = subprocess.run([sys.executable, "-m", "analyses.cli", "evolve", "--db", str(store), *argv],
                                 capture_output=True, text=True)
            assert out.returncode == 2 and one_line_error(out.stderr)
            assert f"being written by process {os.getpid()}" in out.stderr
        assert store.read_bytes() == before
    finally:
        con.close()
    out = subprocess.run([sys.executable, "-m", "analyses.cli", "evolve", "--db", str(store), "--resume"],
                         capture_output=True, text=True)
    assert out.returncode == 0 and "nothing to resume" in out.stdout


def test_physics_overrides_are_stored_and_bad_ones_refused(capsys, tmp_path):
    path = tmp_path / "p.db"
    code, _, _ = run(capsys, "evolve", "--run-set", "1", "--population", "8", "--generations", "0", "--steps", "40",
                     "--physics", "servo_force=40", "--physics", "self_collision=false", "--db", str(path))
    assert code == 0
    rows = json.loads(run(capsys, "runs", str(path), "--json")[1])
    assert rows[0]["generations_completed"] == 0
    import sqlite3

    con = sqlite3.connect(path)
    config = json.loads(con.execute("SELECT problem FROM runs").fetchone()[0])["args"]["config"]
    con.close()
    assert config["servo_force"] == 40.0 and config["self_collision"] is False and config["max_steps"] == 40
    for bad, says in (("servo=3", "expected KEY=VALUE"), ("servo_force=abc", "expected a number"),
                      ("self_collision=maybe", "true or false"), ("servo_force=-1", "must be positive")):
        code, _, err = run(capsys, "evolve", "--run-set", "1", "--physics", bad, "--db", str(tmp_path / "x.db"))
        assert code == 2 and one_line_error(err) and says in err
    assert not (tmp_path / "x.db").exists()


def test_a_run_under_another_solver_stores_it_and_replays_under_it(capsys, tmp_path):
    path = tmp_path / "solver.db"
    assert main(["evolve", "--run-set", "2", "--population", "6", "--generations", "1", "--steps", "60",
                 "--physics", "solver_iterations=10", "--physics", "solver_inner_iterations=4",
                 "--physics", "global_cfm=none", "--db", str(path)]) == 0
    capsys.readouterr()
    from evolve import Lineage

    with Lineage(path) as lin:
        physics = lin.physics(0)
    assert (physics["solver_iterations"], physics["solver_inner_iterations"], physics["global_cfm"]) == (10, 4, None)
    code, out, _ = run(capsys, "replay", str(path), "--individual", "8", "--json")
    assert code == 0 and json.loads(out)["match"] is True
    code, _, err = run(capsys, "evolve", "--run-set", "2", "--physics", "solver=ode", "--db", str(tmp_path / "x.db"))
    assert code == 2 and one_line_error(err) and "solver" in err and not (tmp_path / "x.db").exists()


def test_a_half_made_store_has_a_way_out_through_force(capsys, tmp_path):
    import sqlite3

    db = tmp_path / "h.db"
    con = sqlite3.connect(db)  # what older versions left when killed while creating: tables, no rows
    con.execute("CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)")
    con.close()
    argv = ["evolve", "--problem", "rugged", "--population", "8", "--generations", "1", "--db", str(db)]
    code, _, err = run(capsys, *argv)
    assert code == 2 and one_line_error(err) and "pass --resume to continue it or --force to replace it" in err
    code, _, err = run(capsys, "evolve", "--db", str(db), "--resume")
    assert code == 2 and one_line_error(err) and "holds no data" in err and "pass --force to make it again" in err
    code, _, _ = run(capsys, *argv, "--force")
    assert code == 0
    rows = json.loads(run(capsys, "runs", str(db), "--json")[1])
    assert [r["status"] for r in rows] == ["completed"]


def test_a_store_whose_creation_stopped_before_its_runs_says_so(capsys, tmp_path):
    from evolve import open_store

    db = tmp_path / "e.db"
    open_store(db, mode="create").close()  # an API user's store, or one made before runs were part of creation
    code, _, err = run(capsys, "evolve", "--db", str(db), "--resume")
    assert code == 2 and one_line_error(err) and "holds no runs" in err and "--force" in err


@pytest.mark.parametrize(("flag", "value", "bound"), [
    ("--population", "1000000000", r"--population 1000000000 would hold about 4\.1 TB, over half .* expected at "
                                   r"most [0-9,]+$"),
    ("--runs", "1000000000", r"is above 100,000 runs a store"),
    ("--seed", str(10**30), r"2\*\*63 - 1"),
])
def test_numbers_beyond_a_store_or_memory_are_refused_before_any_work(capsys, tmp_path, flag, value, bound):
    import re

    for command in (["evolve", "--problem", "rugged", "--generations", "1"], ["compare", "--generations", "1"]):
        code, _, err = run(capsys, *command, flag, value, "--db", str(tmp_path / "new.db"))
        assert code == 2 and one_line_error(err) and re.search(bound, err.strip()), err
        assert list(tmp_path.iterdir()) == []


def test_a_second_writer_through_a_hard_link_is_named_a_second_writer(store, tmp_path):
    import os
    import subprocess
    import sys

    from evolve import open_store

    link = tmp_path / "link.db"
    os.link(store, link)
    con = open_store(store, mode="append")
    try:
        out = subprocess.run([sys.executable, "-m", "analyses.cli", "evolve", "--db", str(link), "--resume"],
                             capture_output=True, text=True)
    finally:
        con.close()
    assert out.returncode == 2 and one_line_error(out.stderr)
    assert f"being written by process {os.getpid()} under another name (a hard link)" in out.stderr
