"""Opening stores: odd paths, malformed files, and one writer at a time."""

import sqlite3

import pytest

from evolve import open_store
from landscape import InputError


def test_a_path_with_uri_characters_is_taken_literally(tmp_path):
    odd = tmp_path / "run#1?x.db"
    open_store(odd, mode="create").close()
    assert odd.exists() and sorted(p.name for p in tmp_path.iterdir() if not p.name.endswith((".lock", "-wal",
                                                                                               "-shm"))) == [odd.name]
    open_store(odd, mode="read").close()


def test_a_missing_directory_is_one_clear_error(tmp_path):
    with pytest.raises(InputError, match="cannot write beside"):
        open_store(tmp_path / "nodir" / "x.db", mode="create")


def test_malformed_meta_is_refused_and_unlocked(tmp_path):
    bad = tmp_path / "bad.db"
    con = sqlite3.connect(bad)
    con.execute("CREATE TABLE meta (a, b, c)")
    con.commit()
    con.close()
    with pytest.raises(InputError, match="not ours"):
        open_store(bad, mode="append")
    con = sqlite3.connect(bad)
    con.execute("DROP TABLE meta")
    con.execute("CREATE TABLE meta (key TEXT, value TEXT)")
    con.executemany("INSERT INTO meta VALUES (?, ?)", [("application", "landscape-lineage"),
                                                       ("schema_version", "one")])
    con.commit()
    con.close()
    with pytest.raises(InputError, match="unreadable schema version"):
        open_store(bad, mode="append")  # the refused opens above released their lock


def test_one_writer_per_store_in_a_process(tmp_path):
    path = tmp_path / "s.db"
    con = open_store(path, mode="create")
    with pytest.raises(InputError, match="already open for writing"):
        open_store(path, mode="overwrite")
    reader = open_store(path, mode="read")  # readers are welcome
    reader.close()
    con.close()
    open_store(path, mode="append").close()


def _to_schema_1(path):
    """Rewrites a store as version 1 wrote it: a run_set column, and the biped's problem without a factory."""
    import json

    con = sqlite3.connect(path)
    with con:
        con.execute("ALTER TABLE runs ADD COLUMN run_set INTEGER")
        for run, text in con.execute("SELECT run, problem FROM runs").fetchall():
            d = json.loads(text)
            legacy = {"name": d["name"], "run_set": d["args"]["run_set"], "genome_length": d["genome_length"],
                      "config": d["args"]["config"]}
            con.execute("UPDATE runs SET problem = ?, run_set = ? WHERE run = ?",
                        (json.dumps(legacy), legacy["run_set"], run))
        con.execute("UPDATE meta SET value = '1' WHERE key = 'schema_version'")
    con.close()


def test_a_schema_1_store_is_read_replayed_and_resumed_as_it_is(tmp_path):
    from dataclasses import replace

    from evolve import Lineage, SerialExecutor, evolve_run, extend_runs
    from tests.evolve.helpers import BIPED, GA, dump, evolve_store

    old = tmp_path / "old.db"
    evolve_store(old, SerialExecutor(BIPED), ga=replace(GA, generations=2))
    _to_schema_1(old)
    with Lineage(old) as lin:
        assert lin.runs()["run_set"].tolist() == [2] and lin.run_set(0) == 2
        assert lin.problem(0)["factory"] == "biped"
        ind = lin.individual(int(lin.individuals(0)["id"].iloc[-1]))
        assert lin.rebuild(0).evaluate(ind.genome).fitness == ind.fitness
    con = open_store(old, mode="append")
    assert extend_runs(con, [0], GA.generations) == [0]
    evolve_run(con, 0, BIPED.layout, SerialExecutor(BIPED))
    con.close()
    assert sqlite3.connect(old).execute("SELECT value FROM meta WHERE key = 'schema_version'").fetchone() == ("1",)
    whole = tmp_path / "whole.db"
    evolve_store(whole, SerialExecutor(BIPED))
    a, b = dump(old), dump(whole)
    assert a["individuals"] == b["individuals"] and a["populations"] == b["populations"] and a["mutations"]
    assert a["mutations"] == b["mutations"]


def test_a_store_of_another_schema_is_refused(tmp_path):
    path = tmp_path / "s.db"
    open_store(path, mode="create").close()
    con = sqlite3.connect(path)
    with con:
        con.execute("UPDATE meta SET value = '3' WHERE key = 'schema_version'")
    con.close()
    with pytest.raises(InputError, match="newer than this landscape's 2; upgrade landscape"):
        open_store(path, mode="read")
