"""The pool survives a worker that dies (on a task or as it starts), stops one that keeps dying in one line, its
workers ignore Ctrl-C and exit when their coordinator is killed."""

import os
import signal
import subprocess
import sys
import threading
import time
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import psutil
import pytest

from evolve.pool import PoolExecutor, WorkersDiedError
from landscape import FunctionProblem, GenomeLayout, Locus, register_function

LAYOUT = GenomeLayout(tuple(Locus(f"x{i}", "control", -1.0, 1.0) for i in range(4)))


@register_function
def slow_bowl(g):
    """A bowl that takes 20 ms an evaluation: long enough to kill a worker in the middle of a batch."""
    time.sleep(0.02)
    return float(-g @ g)


@register_function
def deadly(g):
    """Kills the worker that evaluates it (a worker that runs out of memory, say)."""
    if np.all(g == 1.0):  # never the canary genome
        os.kill(os.getpid(), signal.SIGKILL)
    return 0.0


def _genomes(n):
    return [np.random.default_rng(i).uniform(-1, 1, 4) for i in range(n)]


def test_a_killed_worker_is_replaced_and_the_batch_comes_back_exact():
    problem = FunctionProblem(slow_bowl, LAYOUT, name="slow")
    genomes = _genomes(120)
    want = [problem.evaluate(g).fitness.hex() for g in genomes]
    pool = PoolExecutor(problem, 2)
    try:
        victim = pool.pids[0]
        threading.Timer(0.3, os.kill, (victim, signal.SIGKILL)).start()  # mid-batch: the batch takes ~1.2 s
        got = [e.fitness.hex() for e in pool.map(genomes)]
        assert pool.replaced == 1 and victim not in pool.pids and len(pool.pids) == 2
        assert got == want
        assert [e.fitness.hex() for e in pool.map(genomes[:10])] == want[:10]  # the new pool works on
    finally:
        pool.close()


def test_workers_that_keep_dying_stop_the_batch_in_one_line():
    problem = FunctionProblem(deadly, LAYOUT, name="deadly")
    pool = PoolExecutor(problem, 2, replacements=1)
    try:
        with pytest.raises(WorkersDiedError, match=r"died 2 times .* \(killed, or out of memory\?\)"):
            pool.map([np.ones(4)])
        assert pool.replaced == 1
    finally:
        pool.terminate()


def test_workers_ignore_sigint_and_terminate_leaves_none_behind():
    problem = FunctionProblem(slow_bowl, LAYOUT, name="slow")
    pool = PoolExecutor(problem, 2)
    pids = pool.pids
    for pid in pids:
        os.kill(pid, signal.SIGINT)
    assert [e.fitness for e in pool.map(_genomes(4))] == [problem.evaluate(g).fitness for g in _genomes(4)]
    pool.terminate()
    for pid in pids:
        with pytest.raises(ProcessLookupError):
            os.kill(pid, 0)


def _new_workers():
    """The spawned workers of this process that were not there before (the resource tracker left out)."""
    me = psutil.Process()
    before = {c.pid for c in me.children(recursive=True)}

    def now():
        out = []
        for c in me.children():
            try:
                if c.pid not in before and "spawn_main" in " ".join(c.cmdline()):
                    out.append(c)
            except psutil.Error:
                pass
        return out

    return now


def _killer(count, killed, stop):
    """Kills the first ``count`` workers this process spawns from now on, the moment they appear."""
    workers = _new_workers()

    def loop():
        while len(killed) < count and not stop.is_set():
            fresh = [c for c in workers() if c.pid not in {pid for pid, _ in killed}]
            if fresh:
                fresh[0].kill()
                killed.append((fresh[0].pid, time.monotonic()))
            time.sleep(0.001)

    thread = threading.Thread(target=loop, daemon=True)
    thread.start()
    return thread


def test_a_worker_killed_as_its_pool_starts_is_replaced_like_any_other():
    problem = FunctionProblem(slow_bowl, LAYOUT, name="slow")
    genomes = _genomes(20)
    killed, stop = [], threading.Event()
    thread = _killer(1, killed, stop)
    pool = PoolExecutor(problem, 2)
    started = time.monotonic()
    stop.set()
    thread.join()
    try:
        assert len(killed) == 1 and killed[0][1] < started  # it died before the pool was ready
        assert pool.replaced >= 1 and killed[0][0] not in pool.pids and len(pool.pids) == 2
        assert [e.fitness.hex() for e in pool.map(genomes)] == [problem.evaluate(g).fitness.hex() for g in genomes]
    finally:
        pool.close()


@pytest.mark.parametrize("late", [OSError(9, "Bad file descriptor"), ValueError("bad value(s) in fds_to_keep")])
def test_a_death_seen_late_as_the_next_worker_spawns_is_replaced(monkeypatch, late):
    """A worker that dies between submit()'s check and the next spawn breaks the pool and closes its
    pipe: the spawn then fails with OSError or ValueError (as CI saw), which is the same death."""
    real, calls = ProcessPoolExecutor.submit, []

    def submit(self, *args, **kwargs):
        calls.append(1)
        if len(calls) == 2:  # the first pool's second worker
            self._broken = "a worker died"
            raise late
        return real(self, *args, **kwargs)

    monkeypatch.setattr(ProcessPoolExecutor, "submit", submit)
    pool = PoolExecutor(FunctionProblem(slow_bowl, LAYOUT, name="slow"), 2)
    try:
        assert pool.replaced == 1 and len(pool.pids) == 2
    finally:
        pool.close()


def test_a_spawn_error_on_a_pool_that_is_not_broken_is_not_taken_for_a_death(monkeypatch):
    def submit(self, *args, **kwargs):
        raise ValueError("a real bug")

    monkeypatch.setattr(ProcessPoolExecutor, "submit", submit)
    with pytest.raises(ValueError, match="a real bug"):
        PoolExecutor(FunctionProblem(slow_bowl, LAYOUT, name="slow"), 2)


def test_workers_that_die_at_every_start_stop_in_one_line():
    problem = FunctionProblem(slow_bowl, LAYOUT, name="slow")
    killed, stop = [], threading.Event()
    thread = _killer(100, killed, stop)
    try:
        with pytest.raises(WorkersDiedError, match=r"^worker processes died 2 times while starting \(killed, or "
                                                   r"out of memory\?\); free memory or use fewer --workers$"):
            PoolExecutor(problem, 2, replacements=1)
    finally:
        stop.set()
        thread.join()


_COORDINATOR = """
import time
from evolve.pool import PoolExecutor
from landscape import rugged_problem
pool = PoolExecutor(rugged_problem(8, 2, k=3), 2)
print(*pool.pids, flush=True)
time.sleep(600)
"""


@pytest.mark.parametrize("moment", ["running", "starting"])
def test_workers_exit_when_their_coordinator_is_killed(moment):
    coordinator = subprocess.Popen([sys.executable, "-c", _COORDINATOR], stdout=subprocess.PIPE, text=True)
    parent = psutil.Process(coordinator.pid)
    try:
        if moment == "running":
            pids = [int(p) for p in coordinator.stdout.readline().split()]
            assert len(pids) == 2
        else:  # the moment its first worker appears, long before the workers can have started
            t = time.monotonic()
            while not any("spawn_main" in " ".join(c.cmdline()) for c in parent.children()):
                assert time.monotonic() - t < 60
                time.sleep(0.001)
        children = parent.children(recursive=True)  # the workers and the resource tracker
    finally:
        coordinator.kill()
        coordinator.wait()
    assert len(children) >= 2
    _, alive = psutil.wait_procs(children, timeout=60)
    assert not [p for p in alive if p.status() != psutil.STATUS_ZOMBIE]


def _fresh(code: str) -> str:
    """What ``code`` prints in a fresh interpreter whose SIGINT is unblocked and handled by default.

    Fresh, because the block is the calling thread's and a test process holds other threads (a
    signal the kernel gives one of them is not held), as the coordinator does not while it
    spawns; unblocked and default, because a CI runner may start its tests with SIGINT blocked
    or ignored, and the mask and an ignored disposition pass to every process it starts.
    """
    import subprocess
    import sys
    import tempfile
    from pathlib import Path

    setup = ("import os, signal\n"
             "if __name__ == '__main__':  # not again in a spawned child, which imports this file\n"
             "    signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})\n"
             "    signal.signal(signal.SIGINT, signal.default_int_handler)\n")
    with tempfile.TemporaryDirectory() as scratch:  # a file, so that spawned children can import its functions
        script = Path(scratch) / "fresh.py"
        script.write_text(setup + code)
        done = subprocess.run([sys.executable, str(script)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return done.stdout.strip()


def test_a_ctrl_c_while_workers_spawn_is_held_not_lost():
    """SIGINT in the window where it is blocked for the workers' sake reaches the handler once it is over."""
    code = ("import threading\n"
            "from evolve.pool import _sigint_held\n"
            "seen = []\n"
            "signal.signal(signal.SIGINT, lambda *_: seen.append(1))\n"
            "with _sigint_held():  # to this thread: numpy's threads, not blocked, would take a Ctrl-C to the process\n"
            "    signal.pthread_kill(threading.main_thread().ident, signal.SIGINT)\n"
            "    assert seen == []\n"
            "print(seen)\n")
    assert _fresh(code) == "[1]"  # held meanwhile, delivered on the way out


def test_a_ctrl_c_to_the_process_while_workers_spawn_is_never_lost():
    """Whichever thread the kernel gives it (numpy's threads are not blocked), the Ctrl-C reaches the handler.

    Under the former SIG_IGN window a Ctrl-C given to such a thread was dropped (a CI failure).
    """
    code = ("import time\n"
            "from evolve.pool import _sigint_held\n"
            "seen = []\n"
            "signal.signal(signal.SIGINT, lambda *_: seen.append(1))\n"
            "for _ in range(50):\n"
            "    with _sigint_held():\n"
            "        os.kill(os.getpid(), signal.SIGINT)\n"
            "    time.sleep(0.001)\n"
            "print(len(seen))\n")
    assert _fresh(code) == "50"


def test_a_worker_spawned_in_the_window_inherits_the_block():
    """The mask passes through spawn's fork and exec: a Ctrl-C cannot reach a worker before its initializer."""
    code = ("import multiprocessing as mp\n"
            "from evolve.pool import _sigint_held\n"
            "def report(q):\n"
            "    q.put(signal.SIGINT in signal.pthread_sigmask(signal.SIG_BLOCK, set()))\n"
            "if __name__ == '__main__':\n"
            "    ctx = mp.get_context('spawn')\n"
            "    q = ctx.Queue()\n"
            "    with _sigint_held():\n"
            "        p = ctx.Process(target=report, args=(q,))\n"
            "        p.start()\n"
            "    print(q.get(timeout=60))\n"
            "    p.join()\n")
    assert _fresh(code) == "True"


def test_a_ctrl_c_pending_in_a_starting_worker_is_discarded_and_interrupts_stay_ignored():
    """The initializer ignores SIGINT before unblocking it: the Ctrl-C of the window never raises in the worker."""
    code = ("signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})  # as spawned: numpy's threads inherit it\n"
            "from evolve.workers import ignore_interrupts\n"
            "os.kill(os.getpid(), signal.SIGINT)\n"
            "ignore_interrupts()\n"
            "os.kill(os.getpid(), signal.SIGINT)\n"
            "print(signal.SIGINT in signal.pthread_sigmask(signal.SIG_BLOCK, set()), signal.sigpending())\n")
    assert _fresh(code) == "False set()"


def test_a_script_without_a_main_guard_is_told_so(tmp_path):
    import subprocess
    import sys

    script = tmp_path / "mine.py"
    script.write_text("import numpy as np\nfrom evolve import Evaluator, Where\nfrom landscape import rugged_problem\n"
                      "p = rugged_problem(4, 1)\nwith Evaluator(p, where=Where(workers=2)) as ev:\n"
                      "    ev.evaluate([p.layout.random(np.random.default_rng(i)) for i in range(8)])\n")
    done = subprocess.run([sys.executable, str(script)], cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert done.returncode != 0
    # multiprocessing's resource tracker, a process of its own that outlives this one, may warn after it of the
    # semaphores the dead workers' own pools left; the script's last line is the one before those warnings
    ours = [line for line in done.stderr.splitlines()
            if "resource_tracker" not in line and not line.startswith("  warnings.warn(")]
    assert "if mine.py starts workers at its top level, put that code under 'if __name__ == \"__main__\":'" in ours[-1]
