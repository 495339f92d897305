"""Opening stores: odd paths, malformed files, and one writer at a time."""

import sqlite3
from contextlib import closing

import pytest

from evolve import FileKind, open_store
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


def _create_killed_at(path, kill_at, *, runs=2, ga=None):
    """Creates a store with its runs in a forked child, SIGKILLed at its ``kill_at``-th step.

    The steps are every SQL statement the child runs (on every connection) and the moments just
    before and just after the new file takes its name. Returns how many steps the child took, or
    ``None`` if it was killed.
    """
    import os
    import signal

    from evolve import create_runs
    from tests.evolve.helpers import GA, SYNTHETIC

    read, write = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: count the steps, die at the chosen one
        try:
            os.close(read)
            steps = [0]

            def step(*_):
                steps[0] += 1
                if steps[0] == kill_at:
                    os.kill(os.getpid(), signal.SIGKILL)

            connect, replace = sqlite3.connect, os.replace

            def traced(*args, **kwargs):
                con = connect(*args, **kwargs)
                con.set_trace_callback(step)
                return con

            def replaced(*args):
                step()
                replace(*args)
                step()

            sqlite3.connect, os.replace = traced, replaced
            con = open_store(path, mode="create", setup=lambda c: create_runs(
                c, runs, seed=3, problem=SYNTHETIC.describe(), ga=ga or GA))
            con.close()
            os.write(write, str(steps[0]).encode())
        finally:
            os._exit(0)
    os.close(write)
    with os.fdopen(read) as f:
        text = f.read()
    os.waitpid(pid, 0)
    return int(text) if text else None


def _finish(path, executor):
    from evolve import evolve_run, resume_targets
    from tests.evolve.helpers import SYNTHETIC

    con = open_store(path, mode="append")
    for r in resume_targets(con):
        evolve_run(con, r, SYNTHETIC.layout, executor)
    con.close()


def test_a_store_killed_at_any_step_of_its_creation_is_absent_or_whole_with_a_way_out(tmp_path):
    from evolve import SerialExecutor, create_runs
    from evolve.store import content_digest
    from tests.evolve.helpers import GA, SYNTHETIC

    serial = SerialExecutor(SYNTHETIC)
    whole = tmp_path / "whole.db"
    steps = _create_killed_at(whole, kill_at=0)
    _finish(whole, serial)
    with closing(sqlite3.connect(whole)) as con:
        want = content_digest(con)
    assert steps is not None and steps > 15  # every statement of the creation, and the rename
    outcomes = {"absent": 0, "whole": 0}
    for k in range(1, steps + 1):
        path = tmp_path / f"k{k}" / "s.db"
        path.parent.mkdir()
        assert _create_killed_at(path, kill_at=k) is None
        if not path.exists():  # absent: a plain rerun makes it (over any .creating left behind)
            outcomes["absent"] += 1
            with pytest.raises(InputError, match="does not exist"):
                open_store(path, mode="append")
            open_store(path, mode="create", setup=lambda c: create_runs(
                c, 2, seed=3, problem=SYNTHETIC.describe(), ga=GA)).close()
        else:  # whole: every run is in it, a rerun is refused with both ways out, --resume continues it
            outcomes["whole"] += 1
            with closing(open_store(path, mode="read")) as con:
                assert con.execute("SELECT COUNT(*) FROM runs").fetchone() == (2,)
                assert FileKind.damage(con) is None
            with pytest.raises(InputError, match="pass --resume to continue it or --force to replace it"):
                open_store(path, mode="create")
            open_store(path, mode="overwrite").close()  # --force replaces it too
            path.unlink()
            open_store(path, mode="create", setup=lambda c: create_runs(
                c, 2, seed=3, problem=SYNTHETIC.describe(), ga=GA)).close()
        _finish(path, serial)
        with closing(sqlite3.connect(path)) as con:
            assert content_digest(con) == want, f"kill at step {k}"
        assert sorted(p.name for p in path.parent.iterdir()) == ["s.db"]  # no lock file outlives its writer
    assert outcomes["absent"] > 0 and outcomes["whole"] > 0, outcomes


def _half_made(path, tables):
    """A file as older versions left it when killed while creating: some of the schema's tables, no rows."""
    from evolve.sqlite_file import layout_of
    from evolve.store import LINEAGE_STORE

    statements = [s for s in LINEAGE_STORE.schema.split(";") if s.strip()]
    con = sqlite3.connect(path)
    for s in statements:
        if any(f"TABLE {t} " in s for t in tables):
            con.execute(s)
    con.commit()
    con.close()
    assert set(tables) <= set(layout_of(LINEAGE_STORE.schema))


@pytest.mark.parametrize("tables", [(), ("meta",), ("meta", "runs", "individuals")])
def test_force_replaces_a_half_made_store_and_resume_says_so(tmp_path, tables):
    path = tmp_path / "s.db"
    _half_made(path, tables)
    for mode in ("read", "append"):
        with pytest.raises(InputError, match=r"holds no data .* pass --force to make it again"):
            open_store(path, mode=mode)
    with pytest.raises(InputError, match="already exists"):
        open_store(path, mode="create")
    with closing(open_store(path, mode="overwrite")) as con:
        assert con.execute("SELECT COUNT(*) FROM meta").fetchone() == (2,)


def test_force_never_replaces_another_programs_file(tmp_path):
    other = tmp_path / "other.db"
    con = sqlite3.connect(other)
    con.execute("CREATE TABLE runs (x)")  # a name of ours, but another program's table, with data
    con.execute("INSERT INTO runs VALUES (1)")
    con.commit()
    con.close()
    text = tmp_path / "notes.db"
    text.write_text("my notes\n")
    for path in (other, text):
        before = path.read_bytes()
        with pytest.raises(InputError, match=r"not .*; pass another --db|not replaced"):
            open_store(path, mode="overwrite")
        assert path.read_bytes() == before


def _damaged(path):
    """A finished store with the root page of its individuals table overwritten (its runs stay readable)."""
    from evolve import SerialExecutor
    from tests.evolve.helpers import SYNTHETIC, evolve_store

    evolve_store(path, SerialExecutor(SYNTHETIC), problem=SYNTHETIC)
    with closing(sqlite3.connect(path)) as con:
        (root,) = con.execute("SELECT rootpage FROM sqlite_master WHERE name = 'individuals'").fetchone()
        (size,) = con.execute("PRAGMA page_size").fetchone()
    with path.open("r+b") as f:
        f.seek((root - 1) * size)
        f.write(b"\xa5" * 64)
    return path


def test_a_damaged_store_is_never_written_nor_backed_up(tmp_path):
    from evolve.backup import backup

    path = _damaged(tmp_path / "s.db")
    before = path.read_bytes()
    with closing(open_store(path, mode="read")) as con:  # a reader still sees its runs
        assert con.execute("SELECT status FROM runs").fetchone() == ("completed",)
    with pytest.raises(InputError, match=r"s.db is damaged \(SQLite: .*\); it was left as it is"):
        open_store(path, mode="append")
    with pytest.raises(InputError, match=r"is damaged .*no copy was made"):
        backup(path, tmp_path / "copy.db")
    assert path.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.db"]


def test_a_store_without_its_tables_is_refused_in_one_place(tmp_path):
    from evolve import Lineage
    from evolve.backup import backup

    path = tmp_path / "s.db"
    open_store(path, mode="create").close()
    with closing(sqlite3.connect(path)) as con:
        con.execute("DROP TABLE populations")
        con.execute("DROP TABLE mutations")
    before = path.read_bytes()
    message = "s.db is a landscape lineage store of schema 2 without its tables mutations, populations"
    for attempt in (lambda: Lineage(path), lambda: open_store(path, mode="append"),
                    lambda: backup(path, tmp_path / "copy.db")):
        with pytest.raises(InputError, match=message):
            attempt()
    assert path.read_bytes() == before and not (tmp_path / "copy.db").exists()
