"""Opening stores: odd paths, malformed files, and one writer at a time."""

import sqlite3

import pytest

from evolve import StoreError, open_store


def test_a_path_with_uri_characters_is_taken_literally(tmp_path):
    odd = tmp_path / "run#1?x.db"
    open_store(odd, mode="create").close()
    assert odd.exists() and sorted(p.name for p in tmp_path.iterdir() if not p.name.endswith((".lock", "-wal",
                                                                                               "-shm"))) == [odd.name]
    open_store(odd, mode="read").close()


def test_a_missing_directory_is_one_clear_error(tmp_path):
    with pytest.raises(StoreError, match="cannot write beside"):
        open_store(tmp_path / "nodir" / "x.db", mode="create")


def test_malformed_meta_is_refused_and_unlocked(tmp_path):
    bad = tmp_path / "bad.db"
    con = sqlite3.connect(bad)
    con.execute("CREATE TABLE meta (a, b, c)")
    con.commit()
    con.close()
    with pytest.raises(StoreError, match="not ours"):
        open_store(bad, mode="append")
    con = sqlite3.connect(bad)
    con.execute("DROP TABLE meta")
    con.execute("CREATE TABLE meta (key TEXT, value TEXT)")
    con.executemany("INSERT INTO meta VALUES (?, ?)", [("application", "landscape-lineage"),
                                                       ("schema_version", "one")])
    con.commit()
    con.close()
    with pytest.raises(StoreError, match="unreadable schema version"):
        open_store(bad, mode="append")  # the refused opens above released their lock


def test_one_writer_per_store_in_a_process(tmp_path):
    path = tmp_path / "s.db"
    con = open_store(path, mode="create")
    with pytest.raises(StoreError, match="already open for writing"):
        open_store(path, mode="overwrite")
    reader = open_store(path, mode="read")  # readers are welcome
    reader.close()
    con.close()
    open_store(path, mode="append").close()
