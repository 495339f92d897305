"""The crash audit of ``landscape bench --part crash``: SIGKILL at random moments, resume, compare.

One small evolution is run unbroken, serially and on 2 workers (the two stores must be the same).
Then, ``kills`` times, the same evolution is started
as a real ``landscape evolve`` process (every other one on 2 workers), killed with SIGKILL at a
random moment, and resumed with ``--resume`` to the end. Each kill records the last generation the
store held (with its ``-wal``), the last generation its ``.db`` file alone held (copied without
the ``-wal``, as people copy a store), whether that copy passes SQLite's integrity check, and
whether the resumed store is identical, content digest for content digest, to the unbroken one.
"""

from __future__ import annotations

import shutil
import signal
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

from evolve.store import content_digest

EVOLVE = ("--run-set", "2", "--steps", "200", "--population", "24", "--generations", "12", "--seed", "5")
"""The evolution every kill interrupts: small, but long enough (seconds) to be killed anywhere."""


@dataclass(frozen=True)
class Kill:
    """One kill and what came of it.

    Attributes:
        workers: Workers of the killed (and of the resuming) process.
        after_s: Seconds after its start that it was killed.
        generation: The last generation the store held, read with its ``-wal`` (-1: none).
        db_alone_generation: The last generation its ``.db`` file alone held (-1: none yet).
        db_alone_ok: Whether that file alone opened and passed ``PRAGMA integrity_check``.
        identical: Whether the resumed store equals the unbroken run.
    """

    workers: int
    after_s: float
    generation: int
    db_alone_generation: int
    db_alone_ok: bool
    identical: bool


def _evolve(db: Path, *extra: str) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "analyses.cli", "evolve", *EVOLVE, "--db", str(db), *extra],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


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


def crash_test(kills: int = 20, *, seed: int = 0, progress: Callable[[int], None] | None = None) -> dict[str, Any]:
    """Kills and resumes the evolution ``kills`` times; returns the unbroken run's time and every kill.

    Args:
        kills: Kills to make; odd-numbered ones run on 2 workers.
        seed: Seed of the kill moments.
        progress: Called with 1 after each kill is resumed and compared.
    """
    rng = np.random.default_rng(seed)
    with tempfile.TemporaryDirectory(prefix="landscape-crash-") as tmp:
        d = Path(tmp)
        unbroken_s: dict[int, float] = {}
        digests = set()
        for workers in (1, 2):  # the unbroken run on each executor: its time sizes the kill window
            whole = d / f"whole{workers}.db"
            t = time.perf_counter()
            if _evolve(whole, "--workers", str(workers)).wait() != 0:
                raise RuntimeError("the unbroken evolution failed")
            unbroken_s[workers] = time.perf_counter() - t
            digests.add(_digest(whole))
        if len(digests) != 1:
            raise RuntimeError("the unbroken runs on 1 and 2 workers differ; the executors are not exact")
        want = digests.pop()
        out = []
        for k in range(kills):
            workers = 2 if k % 2 else 1
            db = d / f"kill{k}.db"
            extra = ("--workers", "2") if workers == 2 else ()
            after = float(rng.uniform(0.25, 1.0) * unbroken_s[workers])  # mostly mid-run, some at start-up
            proc = _evolve(db, *extra)
            time.sleep(after)
            proc.send_signal(signal.SIGKILL)
            proc.wait()
            alone = d / f"alone{k}" / db.name
            alone.parent.mkdir()
            if db.exists():
                shutil.copy(db, alone)
            generation, _ = _read(db, alone=False)
            alone_generation, alone_ok = _read(alone, alone=True)
            resumed = _evolve(db, "--resume", *extra) if db.exists() else _evolve(db, *extra)
            if resumed.wait() != 0:
                raise RuntimeError(f"kill {k}: the resume failed")
            out.append(Kill(workers, after, generation, alone_generation, alone_ok, _digest(db) == want))
            if progress is not None:
                progress(1)
    return {"evolution": " ".join(EVOLVE), "unbroken_s": unbroken_s[1], "unbroken_2_workers_s": unbroken_s[2],
            "kills": [asdict(k) for k in out]}


def format_crash_test(result: dict[str, Any]) -> str:
    """The kills as a table, and the totals."""
    kills = result["kills"]
    lines = [f"landscape evolve {result['evolution']}: unbroken {result['unbroken_s']:.1f} s serially, "
             f"{result['unbroken_2_workers_s']:.1f} s on 2 workers (the same store); {len(kills)} SIGKILLs, each "
             "at a uniform moment of the last three quarters of its executor's unbroken time",
             f"{'kill':>4} {'workers':>7} {'after s':>8} {'generation':>10} {'.db alone':>9} {'.db ok':>6}  identical"]
    for i, k in enumerate(kills):
        lines.append(f"{i:>4} {k['workers']:>7} {k['after_s']:>8.2f} {k['generation']:>10} "
                     f"{k['db_alone_generation']:>9} {'yes' if k['db_alone_ok'] else 'NO':>6}  "
                     f"{'yes' if k['identical'] else 'NO'}")
    same = sum(k["db_alone_generation"] == k["generation"] for k in kills)
    lines.append(f"identical after resume: {sum(k['identical'] for k in kills)}/{len(kills)}; .db alone readable: "
                 f"{sum(k['db_alone_ok'] for k in kills)}/{len(kills)}, holding the last committed generation: "
                 f"{same}/{len(kills)}")
    return "\n".join(lines)
