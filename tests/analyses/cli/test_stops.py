"""The real CLI on 2 workers: Ctrl-C stops it in seconds and leaves nothing behind; a killed worker changes nothing."""

import os
import signal
import sqlite3
import subprocess
import sys
import time

import psutil

from evolve.store import content_digest

EVOLVE = [sys.executable, "-m", "analyses.cli", "evolve", "--run-set", "2", "--steps", "300", "--population", "24"]


def _generation(db):
    try:
        con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
        row = con.execute("SELECT MIN(generations_completed) FROM runs").fetchone()
        con.close()
        return -1 if row is None or row[0] is None else row[0]
    except sqlite3.Error:
        return -1


def _wait_for_generation(db, g, proc, timeout=60):
    t = time.monotonic()
    while _generation(db) < g:
        assert proc.poll() is None and time.monotonic() - t < timeout, "the run ended or stalled before generation g"
        time.sleep(0.05)


def _workers(pid):
    return [c for c in psutil.Process(pid).children(recursive=True)]


def _gone(processes, timeout=5.0):
    t = time.monotonic()
    while time.monotonic() - t < timeout:
        alive = [p for p in processes if p.is_running() and p.status() != psutil.STATUS_ZOMBIE]
        if not alive:
            return True
        time.sleep(0.1)
    return False


def _as_from_a_terminal():
    """The child starts as a terminal's command does: SIGINT at its default and not blocked.

    A child inherits both from the test process, and in the full suite (only there, twice, under
    load) the run went on to its end after the Ctrl-C, as a process started with SIGINT ignored does.
    """
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})


def test_ctrl_c_stops_within_seconds_marks_the_run_and_leaves_no_worker(tmp_path):
    db = tmp_path / "s.db"
    inherited = (signal.getsignal(signal.SIGINT), signal.SIGINT in signal.pthread_sigmask(signal.SIG_BLOCK, set()))
    proc = subprocess.Popen([*EVOLVE, "--generations", "40", "--workers", "2", "--db", str(db)], start_new_session=True,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=_as_from_a_terminal)
    _wait_for_generation(db, 1, proc)
    children = _workers(proc.pid)
    assert len(children) >= 2
    t = time.monotonic()
    os.killpg(proc.pid, signal.SIGINT)  # as a terminal's Ctrl-C does: to the whole process group
    _, err = proc.communicate(timeout=30)
    # a bound on hanging, not a speed (speed is the crash bench's): a loaded 2-core machine took 10 s
    assert time.monotonic() - t < 25 and proc.returncode == 130, f"the test's SIGINT (handler, blocked): {inherited}"
    assert [line for line in err.splitlines() if line.strip() and ": plan: " not in line] == [
        f"stopped; continue with: landscape evolve --db {db} --resume"]  # one line (after the plan), no traceback
    assert _gone(children)
    con = sqlite3.connect(db)
    assert con.execute("SELECT status FROM runs").fetchone() == ("stopped",)
    con.close()


def test_a_killed_worker_is_replaced_and_the_store_is_the_serial_one(tmp_path):
    serial, pooled = tmp_path / "serial.db", tmp_path / "pool.db"
    subprocess.run([*EVOLVE, "--generations", "4", "--db", str(serial)], check=True, capture_output=True)
    proc = subprocess.Popen([*EVOLVE, "--generations", "4", "--workers", "2", "--db", str(pooled)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    _wait_for_generation(pooled, 0, proc)
    workers = [c for c in _workers(proc.pid) if "spawn_main" in " ".join(c.cmdline())]
    assert len(workers) == 2
    workers[0].kill()
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 0, err
    a, b = sqlite3.connect(serial), sqlite3.connect(pooled)
    assert content_digest(a) == content_digest(b)
    a.close()
    b.close()


def test_a_killed_run_reads_interrupted_everywhere_and_its_db_alone_holds_it(capsys, tmp_path):
    import shutil

    from tests.analyses.helpers import run

    db = tmp_path / "k.db"
    proc = subprocess.Popen([*EVOLVE, "--generations", "40", "--db", str(db)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    _wait_for_generation(db, 3, proc)
    time.sleep(0.3)  # into the next generation's evaluations: a kill during a checkpoint could tear a copy
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    alone = tmp_path / "alone"
    alone.mkdir()
    shutil.copy(db, alone / "k.db")  # the .db without its -wal, as people copy a store
    for path in (db, alone / "k.db"):
        code, out, _ = run(capsys, "runs", str(path))
        g = _generation(path)
        assert code == 0 and g >= 2 and " interrupted " in out, out
        assert f"was interrupted after generation {g} (no process holds its lock)" in out
    # every generation is checkpointed into the .db as it is committed; a kill between a commit and
    # its checkpoint (or a reader holding the file then) leaves that one generation in the -wal only
    assert _generation(db) - 1 <= _generation(alone / "k.db") <= _generation(db)
    code, _, _ = run(capsys, "report-evolution", str(db), "--out", str(tmp_path / "r"))
    top = (tmp_path / "r" / "README.md").read_text().splitlines()[2]
    assert code == 0 and top.startswith("**Incomplete:** run 0 of") and "interrupted after generation" in top
