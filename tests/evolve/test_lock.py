"""The writer lock: one writer per store, under any of its names."""

import os
import subprocess
import sys

import pytest

from evolve import open_store
from evolve.lock import being_written
from landscape import InputError


def test_a_writer_through_a_hard_link_is_refused_as_a_second_writer(tmp_path):
    store, link = tmp_path / "s.db", tmp_path / "other-name.db"
    open_store(store, mode="create").close()
    os.link(store, link)
    con = open_store(store, mode="append")
    try:
        before = store.read_bytes()
        with pytest.raises(InputError, match=rf"other-name.db is the same file as a store being written by "
                                             rf"process {os.getpid()} under another name \(a hard link\)"):
            open_store(link, mode="append")
        code = ("from evolve import open_store\n"
                f"open_store({str(link)!r}, mode='append')")
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
        assert out.returncode != 0 and f"being written by process {os.getpid()} under another name" in out.stderr
        assert "malformed" not in out.stderr
        assert store.read_bytes() == before
    finally:
        con.close()
    assert not being_written(store)
    open_store(link, mode="append").close()  # once the first writer is done, either name may write


def test_force_through_a_hard_link_does_not_replace_a_store_being_written(tmp_path):
    store, link = tmp_path / "s.db", tmp_path / "t.db"
    open_store(store, mode="create").close()
    os.link(store, link)
    con = open_store(store, mode="append")
    try:
        before = store.read_bytes()
        with pytest.raises(InputError, match="under another name"):
            open_store(link, mode="overwrite")
        assert store.read_bytes() == before and os.path.samefile(store, link)
    finally:
        con.close()
