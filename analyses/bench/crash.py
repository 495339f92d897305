"""The crash audit of ``landscape bench --part crash``: SIGKILL at chosen moments, find the way out, compare.

One small evolution is run unbroken, serially and on 2 workers (the two stores must be the same).
Then, ``kills`` times, the same evolution is started as a real ``landscape evolve`` process (every
other one on 2 workers) and killed with SIGKILL at one of three kinds of moment, in turn
(:data:`MOMENTS`):

* ``store``: within 30 ms of the store's first file appearing (``<db>.creating`` or ``<db>``),
  the window in which a store is being created;
* ``pool``: within a second of its first pool worker appearing, while the workers start (2
  workers only);
* ``random``: at a uniform moment of the last three quarters of its executor's unbroken time.

Each killed store is then taken out the way its state offers: no store, a plain rerun; a store,
``--resume``; a store ``--resume`` refuses, ``--force`` (the refusal is recorded). The store must
end identical, content digest for content digest, to the unbroken one. Each kill also records
the last generation the store held (with its ``-wal``) and its ``.db`` file alone held (copied
without the ``-wal``, as people copy a store), and the killed process's workers and resource
tracker: how long until the last had exited, and whether any was still alive a minute later (an
orphan). Then ``worker_kills`` 2-worker runs have a worker (not the coordinator) killed while the
pool starts: each must finish on its own, identical.
"""

from __future__ import annotations

import shutil
import sqlite3
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from evolve.store import content_digest, creating_path
from landscape.errors import InputError

EVOLVE = ("--run-set", "2", "--steps", "200", "--population", "24", "--generations", "12", "--seed", "5")
"""The evolution every kill interrupts: small, but long enough (seconds) to be killed anywhere."""

MOMENTS = ("store", "pool", "random", "random", "store", "pool", "random", "store")
"""The kinds of moment, in turn (kill ``k`` takes ``MOMENTS[k % 8]``; odd kills run on 2 workers, so
every ``pool`` kill has a pool, and ``store`` and ``random`` kills come with 1 and 2 workers: of 20
kills, 7 store, 5 pool and 8 random, 10 on 2 workers)."""

ORPHAN_S = 60.0
"""How long a killed process's workers may take to exit before they count as orphans."""


@dataclass(frozen=True)
class Kill:
    """One kill and what came of it.

    Attributes:
        moment: ``store``, ``pool`` or ``random``.
        workers: Workers of the killed (and of the resuming) process.
        after_s: Seconds after its start that it was killed.
        state: What the kill left: ``absent`` (no store), ``store``.
        way_out: ``rerun``, ``resume``, or ``force`` (after ``--resume`` was refused).
        refusal: The one line ``--resume`` refused with, if it did.
        generation: The last generation the store held, read with its ``-wal`` (-1: none).
        db_alone_generation: The last generation its ``.db`` file alone held (-1: none yet).
        db_alone_ok: Whether that file alone opened and passed ``PRAGMA integrity_check``.
        identical: Whether the store, once out, equals the unbroken run.
        children: The killed process's workers and resource tracker at the kill.
        gone_s: Seconds until the last of them had exited.
        orphans: How many were still alive :data:`ORPHAN_S` after the kill.
    """

    moment: str
    workers: int
    after_s: float
    state: str
    way_out: str
    refusal: str
    generation: int
    db_alone_generation: int
    db_alone_ok: bool
    identical: bool
    children: int
    gone_s: float
    orphans: int


@dataclass(frozen=True)
class WorkerKill:
    """A worker killed while its pool started, and whether the run went on to the same store.

    Attributes:
        after_s: Seconds after the worker appeared that it was killed.
        finished: Whether the run ended by itself with exit status 0.
        identical: Whether its store equals the unbroken run.
    """

    after_s: float
    finished: bool
    identical: bool


def _psutil() -> Any:
    try:
        import psutil
    except ImportError:
        raise InputError("bench --part crash counts orphan processes with psutil: pip install psutil") from None
    return psutil


def _evolve(db: Path, evolution: tuple[str, ...], *extra: str, capture: bool = False) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "analyses.cli", "evolve", *evolution, "--db", str(db), *extra],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE if capture else subprocess.DEVNULL,
                            text=True)


def _read(db: Path, *, alone: bool) -> tuple[int, bool]:
    """(last generation, integrity ok) of a store; ``alone`` reads the .db file as it is, without a -wal."""
    if not db.exists():
        return -1, True
    try:
        con = sqlite3.connect(f"file:{db}?mode=ro" + ("&immutable=1" if alone else ""), uri=True)
        try:
            ok = con.execute("PRAGMA integrity_check").fetchone() == ("ok",)
            row = con.execute("SELECT MIN(generations_completed) FROM runs").fetchone()
        finally:
            con.close()
    except sqlite3.Error:
        return -1, False
    return (-1 if row is None or row[0] is None else int(row[0])), ok


def _digest(db: Path) -> str:
    con = sqlite3.connect(db)
    try:
        return content_digest(con)
    finally:
        con.close()


def _workers(psutil: Any, proc: subprocess.Popen) -> list[Any]:
    """The pool workers of a process (spawned children), as they are now."""
    out = []
    try:
        children = psutil.Process(proc.pid).children()
    except psutil.Error:
        return out
    for c in children:
        try:
            if "spawn_main" in " ".join(c.cmdline()):
                out.append(c)
        except psutil.Error:
            pass
    return out


def _wait_for(event: Callable[[], Any], proc: subprocess.Popen, timeout: float = 120.0) -> Any:
    """Polls every half millisecond until ``event()`` is true (returned) or the process ends (``None``)."""
    t = time.monotonic()
    while proc.poll() is None and time.monotonic() - t < timeout:
        got = event()
        if got:
            return got
        time.sleep(0.0005)
    return None


def _kill(psutil: Any, proc: subprocess.Popen, moment: str, rng: np.random.Generator, db: Path,
          unbroken_s: float) -> tuple[float, list[Any]]:
    """Kills ``proc`` at a moment of the kind asked; returns when (seconds after its start) and its children."""
    start = time.monotonic()
    if moment == "store":
        _wait_for(lambda: db.exists() or creating_path(db).exists(), proc)
        time.sleep(float(rng.uniform(0.0, 0.03)))
    elif moment == "pool":
        _wait_for(lambda: _workers(psutil, proc), proc)
        time.sleep(float(rng.uniform(0.0, 1.0)))
    else:
        time.sleep(float(rng.uniform(0.25, 1.0) * unbroken_s))
    try:
        children = psutil.Process(proc.pid).children(recursive=True)
    except psutil.Error:
        children = []
    proc.kill()
    proc.wait()
    return time.monotonic() - start, children


def _gone(psutil: Any, children: list[Any]) -> tuple[float, int]:
    """Seconds until every child had exited, and how many were alive after :data:`ORPHAN_S` (then killed)."""
    t = time.monotonic()
    _, alive = psutil.wait_procs(children, timeout=ORPHAN_S)
    alive = [p for p in alive if p.is_running() and p.status() != psutil.STATUS_ZOMBIE]
    for p in alive:  # ours to clean up: started by this bench
        p.kill()
    return time.monotonic() - t, len(alive)


def _way_out(db: Path, evolution: tuple[str, ...], extra: tuple[str, ...]) -> tuple[str, str]:
    """Takes a killed store out the way its state offers; returns (way, the refusal it met)."""
    if not db.exists():
        if _evolve(db, evolution, *extra).wait() != 0:
            raise RuntimeError(f"{db}: the rerun after the kill failed")
        return "rerun", ""
    resumed = _evolve(db, (), "--resume", *extra, capture=True)
    _, err = resumed.communicate()
    if resumed.returncode == 0:
        return "resume", ""
    refusal = err.strip().splitlines()[-1] if err.strip() else f"exit {resumed.returncode}"
    if _evolve(db, evolution, "--force", *extra).wait() != 0:
        raise RuntimeError(f"{db}: --resume refused ({refusal}) and --force failed")
    return "force", refusal


def crash_test(kills: int = 20, *, worker_kills: int = 4, seed: int = 0, evolution: tuple[str, ...] = EVOLVE,
               progress: Callable[[int], None] | None = None) -> dict[str, Any]:
    """Kills and takes out the evolution ``kills`` times, then kills workers as pools start.

    Args:
        kills: SIGKILLs of the coordinator; kill ``k`` is at a moment of kind ``MOMENTS[k % 8]``, on
            2 workers when ``k`` is odd.
        worker_kills: 2-worker runs whose first worker is killed while the pool starts.
        seed: Seed of the kill moments.
        evolution: The ``landscape evolve`` flags of the evolution (``--db`` and executor left out).
        progress: Called with 1 after each kill is taken out and compared, and after each worker kill.
    """
    psutil = _psutil()
    rng = np.random.default_rng(seed)
    with tempfile.TemporaryDirectory(prefix="landscape-crash-") as tmp:
        d = Path(tmp)
        unbroken_s: dict[int, float] = {}
        digests = set()
        for workers in (1, 2):  # the unbroken run on each executor: its time sizes the kill window
            whole = d / f"whole{workers}.db"
            t = time.perf_counter()
            if _evolve(whole, evolution, "--workers", str(workers)).wait() != 0:
                raise RuntimeError("the unbroken evolution failed")
            unbroken_s[workers] = time.perf_counter() - t
            digests.add(_digest(whole))
        if len(digests) != 1:
            raise RuntimeError("the unbroken runs on 1 and 2 workers differ; the executors are not exact")
        want = digests.pop()
        out = []
        for k in range(kills):
            workers, moment = (2 if k % 2 else 1), MOMENTS[k % len(MOMENTS)]
            db = d / f"kill{k}.db"
            extra = ("--workers", str(workers))
            after, children = _kill(psutil, _evolve(db, evolution, *extra), moment, rng, db, unbroken_s[workers])
            gone_s, orphans = _gone(psutil, children)
            alone = d / f"alone{k}" / db.name
            alone.parent.mkdir()
            if db.exists():
                shutil.copy(db, alone)
            state = "store" if db.exists() else "absent"
            generation, _ = _read(db, alone=False)
            alone_generation, alone_ok = _read(alone, alone=True)
            way, refusal = _way_out(db, evolution, extra)
            out.append(Kill(moment, workers, after, state, way, refusal, generation, alone_generation, alone_ok,
                            _digest(db) == want, len(children), gone_s, orphans))
            if progress is not None:
                progress(1)
        deaths = []
        for k in range(worker_kills):
            db = d / f"worker{k}.db"
            proc = _evolve(db, evolution, "--workers", "2")
            first = _wait_for(lambda p=proc: _workers(psutil, p), proc)
            after = float(rng.uniform(0.0, 0.3))
            time.sleep(after)
            if first:
                first[0].kill()
            finished = proc.wait() == 0 and bool(first)
            deaths.append(WorkerKill(after, finished, finished and _digest(db) == want))
            if progress is not None:
                progress(1)
    return {"evolution": " ".join(evolution), "unbroken_s": unbroken_s[1], "unbroken_2_workers_s": unbroken_s[2],
            "kills": [asdict(k) for k in out], "worker_kills": [asdict(w) for w in deaths]}


def format_crash_test(result: dict[str, Any]) -> str:
    """The kills as a table, and the totals."""
    kills, deaths = result["kills"], result["worker_kills"]
    lines = [f"landscape evolve {result['evolution']}: unbroken {result['unbroken_s']:.1f} s serially, "
             f"{result['unbroken_2_workers_s']:.1f} s on 2 workers (the same store); {len(kills)} SIGKILLs: within "
             "30 ms of the store's first file (store), within 1 s of the first worker (pool), or at a uniform "
             "moment of the last three quarters of the unbroken time (random)",
             f"{'kill':>4} {'moment':>6} {'workers':>7} {'after s':>8} {'left':>6} {'way out':>7} {'gen':>4} "
             f"{'.db alone':>9} {'.db ok':>6} {'identical':>9} {'children':>8} {'gone s':>6} {'orphans':>7}"]
    for i, k in enumerate(kills):
        lines.append(f"{i:>4} {k['moment']:>6} {k['workers']:>7} {k['after_s']:>8.2f} {k['state']:>6} "
                     f"{k['way_out']:>7} {k['generation']:>4} {k['db_alone_generation']:>9} "
                     f"{'yes' if k['db_alone_ok'] else 'NO':>6} {'yes' if k['identical'] else 'NO':>9} "
                     f"{k['children']:>8} {k['gone_s']:>6.2f} {k['orphans']:>7}")
    for k in kills:
        if k["refusal"]:
            lines.append(f"refused --resume ({k['moment']}, {k['after_s']:.2f} s): {k['refusal']}")
    count = {m: sum(k["moment"] == m for k in kills) for m in dict.fromkeys(MOMENTS)}
    same = sum(k["db_alone_generation"] == k["generation"] for k in kills)
    lines.append(f"moments: {', '.join(f'{n} {m}' for m, n in count.items())}; "
                 f"{sum(k['workers'] == 2 for k in kills)} on 2 workers; left: "
                 f"{sum(k['state'] == 'absent' for k in kills)} no store, {sum(k['state'] == 'store' for k in kills)} "
                 f"a store; way out: {sum(k['way_out'] == 'rerun' for k in kills)} rerun, "
                 f"{sum(k['way_out'] == 'resume' for k in kills)} --resume, "
                 f"{sum(k['way_out'] == 'force' for k in kills)} --force after a refusal")
    lines.append(f"identical after the way out: {sum(k['identical'] for k in kills)}/{len(kills)}; .db alone "
                 f"readable: {sum(k['db_alone_ok'] for k in kills)}/{len(kills)}, holding the last committed "
                 f"generation: {same}/{len(kills)}; orphans {ORPHAN_S:.0f} s after their kill: "
                 f"{sum(k['orphans'] for k in kills)} of {sum(k['children'] for k in kills)} processes (the last "
                 f"gone after {max((k['gone_s'] for k in kills), default=0.0):.2f} s at most)")
    if deaths:
        lines.append(f"a worker killed as its pool started ({len(deaths)} runs on 2 workers, "
                     f"{min(w['after_s'] for w in deaths):.2f}-{max(w['after_s'] for w in deaths):.2f} s after it "
                     f"appeared): finished by itself {sum(w['finished'] for w in deaths)}/{len(deaths)}, identical "
                     f"{sum(w['identical'] for w in deaths)}/{len(deaths)}")
    return "\n".join(lines)
