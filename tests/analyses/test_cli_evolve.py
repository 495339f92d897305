"""The evolution commands, end to end on a tiny evolution."""

import json

import pytest

from analyses.cli import main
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


def test_existing_store_is_not_overwritten(capsys, store):
    before = store.read_bytes()
    code, _, err = run(capsys, "evolve", "--db", str(store), "--population", "8", "--generations", "1")
    assert code == 2 and one_line_error(err) and "--force" in err
    assert store.read_bytes() == before


def test_foreign_and_corrupt_files_are_refused_and_untouched(capsys, tmp_path):
    junk = tmp_path / "junk.db"
    junk.write_bytes(b"not a database at all" * 10)
    for argv in (["runs", str(junk)], ["evolve", "--db", str(junk), "--force", "--population", "8"],
                 ["replay", str(junk), "--individual", "0"]):
        code, _, err = run(capsys, *argv)
        assert code == 2 and one_line_error(err) and "not an SQLite database" in err
        assert junk.read_bytes() == b"not a database at all" * 10


def test_unknown_individual_and_missing_store(capsys, store, tmp_path):
    code, _, err = run(capsys, "replay", str(store), "--individual", "100000")
    assert code == 2 and one_line_error(err) and "no individual 100000" in err
    code, _, err = run(capsys, "runs", str(tmp_path / "none.db"))
    assert code == 2 and one_line_error(err) and "does not exist" in err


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
