"""A compact archive of a finished run: a pruned lineage store, in the same schema, to commit.

A full-protocol store is tens of megabytes, too large to commit and gone with its machine. Its
archive keeps what the replication report, its figures and tests are remade from, and is read by
every command that reads a store (it is a store, with fewer rows):

* the run's row (seed, problem, GA, versions, status, generations, evaluation time);
* the best of every generation (``populations`` rank 0);
* ``final_population``: the last generation's individuals by rank, each with its fitness and body
  (its morphological genes; empty for a fixed body), not its controller;
* every best-so-far improvement with both parents, their genomes, edits and evaluations;
* the final best's line of descent back to the initial population (``Lineage.ancestry``), with the
  other parent of each crossover on it;
* ``generation_stats``: each generation's best, mean, median, quartiles and standard deviation of
  the population's fitness, the individuals born, the genomes simulated and their steps, and the
  real walkers evaluated, from the full store.

It cannot answer what needs the rest of the store: whole populations and their controllers (a PCA
of populations, an STN of whole generations), knockouts of improvements that never became the
run's best, which genomes were simulated (``Lineage.simulated``; ``generation_stats`` keeps the
counts), and the real walkers beyond the kept individuals (``generation_stats`` keeps the counts).
``meta`` says it is an archive (``archive_of``, ``archive_keeps``) and holds its content digest
(``archive_digest``); the folder's ``DIGESTS`` holds its bytes' SHA-256 (:mod:`evolve.archive_check`).
An archive is written once, whole (under a temporary name, renamed), and never opened to write again.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import sqlite3
from contextlib import closing, suppress
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from evolve.archive_check import DIGEST_KEY, content_digest, record_digest
from evolve.lineage import Lineage
from evolve.records import blob_to_genome
from evolve.sqlite_open import fsync
from evolve.store import LINEAGE_STORE, content_rows, open_store
from evolve.store import is_archive as is_archive  # where it was read from before
from landscape.errors import InputError

_FINAL = """
CREATE TABLE final_population (
    run INTEGER NOT NULL,
    rank INTEGER NOT NULL,
    individual INTEGER NOT NULL,
    fitness REAL NOT NULL,
    body BLOB NOT NULL,
    PRIMARY KEY (run, rank)
);
"""

_STATS = """
CREATE TABLE generation_stats (
    run INTEGER NOT NULL,
    generation INTEGER NOT NULL,
    best REAL NOT NULL,
    mean REAL NOT NULL,
    median REAL NOT NULL,
    q1 REAL NOT NULL,
    q3 REAL NOT NULL,
    std REAL NOT NULL,
    born INTEGER NOT NULL,
    simulated INTEGER NOT NULL,
    simulated_steps INTEGER NOT NULL,
    real_walkers INTEGER NOT NULL,
    PRIMARY KEY (run, generation)
);
"""

KEEPS = ("the best of every generation", "the final population's bodies and fitness",
         "every best-so-far improvement with its parents",
         "the final best's line of descent with each crossover's other parent", "per-generation statistics")


@dataclass(frozen=True)
class ArchiveInfo:
    """What an archive holds.

    Attributes:
        path: The archive.
        individuals: Individuals kept (of ``of_individuals`` in the store).
        of_individuals: Individuals in the full store's run.
        bytes: The archive's size on disk.
        digest: SHA-256 of its content (:func:`archive_digest`).
    """

    path: Path
    individuals: int
    of_individuals: int
    bytes: int
    digest: str


def archive_digest(path: str | Path) -> str:
    """A SHA-256 of an archive's content (wall-clock times left out): equal for the same run, bit for bit."""
    with closing(sqlite3.connect(f"file:{Path(path)}?mode=ro", uri=True)) as con:
        h = hashlib.sha256()
        rows = content_rows(con)
        rows["generation_stats"] = con.execute("SELECT * FROM generation_stats ORDER BY 1, 2").fetchall()
        rows["final_population"] = con.execute("SELECT * FROM final_population ORDER BY 1, 2").fetchall()
        for table, items in rows.items():
            h.update(table.encode())
            for row in items:
                h.update(repr(row).encode())
        return h.hexdigest()


def final_population(path: str | Path, run: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """An archive's final population by rank: (fitness, body genes, one row an individual)."""
    with closing(open_store(path, mode="read")) as con:
        rows = con.execute("SELECT fitness, body FROM final_population WHERE run = ? ORDER BY rank", (run,)).fetchall()
    if not rows:
        raise InputError(f"{path} holds no final population of run {run}; is it an archive?")
    return (np.array([f for f, _ in rows], dtype=float),
            np.array([np.frombuffer(b, dtype="<f8") for _, b in rows], dtype=float))


def _kept(con: sqlite3.Connection, run: int, last: int) -> set[int]:
    """The ids an archive of the run keeps (see the module docstring)."""
    best = dict(con.execute("SELECT generation, individual FROM populations WHERE run = ? AND rank = 0", (run,)))
    keep = set(best.values())
    fitness = dict(con.execute(f"SELECT id, fitness FROM individuals WHERE id IN ({','.join(map(str, keep))})"))
    parents = {}
    so_far = -np.inf
    for g in sorted(best):
        ident = best[g]
        if fitness[ident] > so_far:
            so_far = fitness[ident]
            parents[ident] = con.execute("SELECT parent1, parent2 FROM individuals WHERE id = ?", (ident,)).fetchone()
    for p1, p2 in parents.values():
        keep |= {p for p in (p1, p2) if p is not None}
    ident: int | None = best[last]
    while ident is not None:  # the final best's line, with each crossover's other parent
        keep.add(ident)
        p1, p2 = con.execute("SELECT parent1, parent2 FROM individuals WHERE id = ?", (ident,)).fetchone()
        if p2 is not None:
            keep.add(p2)
        ident = p1
    return keep


def _stats(lin: Lineage, con: sqlite3.Connection, run: int) -> list[tuple[Any, ...]]:
    """One row of ``generation_stats`` a generation, from the full store."""
    rows = con.execute("SELECT p.generation, i.fitness FROM populations p JOIN individuals i ON i.id = p.individual "
                       "WHERE p.run = ? ORDER BY p.generation", (run,)).fetchall()
    by_gen: dict[int, list[float]] = {}
    for g, f in rows:
        by_gen.setdefault(g, []).append(f)
    born = dict(con.execute("SELECT generation, COUNT(*) FROM individuals WHERE run = ? GROUP BY generation", (run,)))
    sim = lin.simulated(run)
    simulated = sim["generation"].value_counts().to_dict()
    sim_steps = sim.groupby("generation")["steps"].sum().to_dict()
    walkers = lin.real_walkers(run)["generation"].value_counts().to_dict()
    out = []
    for g in sorted(by_gen):
        f = np.asarray(by_gen[g], dtype=float)
        q1, median, q3 = np.quantile(f, [0.25, 0.5, 0.75])
        out.append((run, g, float(f.max()), float(f.mean()), float(median), float(q1), float(q3), float(f.std()),
                    int(born.get(g, 0)), int(simulated.get(g, 0)), int(sim_steps.get(g, 0)), int(walkers.get(g, 0))))
    return out


def archive_run(store: str | Path, target: str | Path, *, run: int = 0) -> ArchiveInfo:
    """Writes the archive of a completed run of a store (under a temporary name, renamed when whole).

    Its digests are recorded (``meta.archive_digest`` and the folder's ``DIGESTS``), and what a
    killed archive writer left in the folder is removed first (:func:`sweep`).

    Raises:
        InputError: If the run is not completed, the target exists, or it cannot be written.
    """
    source, out = Path(store), Path(target)
    if out.exists():
        raise InputError(f"{out} already exists; an archive is written once (remove it to write it again)")
    with Lineage(source) as lin, closing(open_store(source, mode="read")) as con:
        row = con.execute("SELECT status, generations_completed FROM runs WHERE run = ?", (run,)).fetchone()
        if row is None or row[0] != "completed":
            raise InputError(f"run {run} of {source} is not completed ({row[0] if row else 'missing'}); only a "
                             "finished run is archived")
        last = row[1]
        keep = sorted(_kept(con, run, last))
        (total,) = con.execute("SELECT COUNT(*) FROM individuals WHERE run = ?", (run,)).fetchone()
        stats = _stats(lin, con, run)
        ids = ",".join(map(str, keep))
        run_row = con.execute("SELECT * FROM runs WHERE run = ?", (run,)).fetchone()
        individuals = con.execute(f"SELECT * FROM individuals WHERE id IN ({ids}) ORDER BY id").fetchall()
        mutations = con.execute(f"SELECT * FROM mutations WHERE individual IN ({ids}) ORDER BY 1, 2").fetchall()
        pops = con.execute("SELECT * FROM populations WHERE run = ? AND rank = 0 ORDER BY 1, 2, 3", (run,)).fetchall()
        morph = lin.rebuild(run).layout.morphology_loci
        final = [(run, rank, ident, f, blob_to_genome(g)[morph].astype("<f8").tobytes()) for rank, ident, f, g in
                 con.execute("SELECT p.rank, p.individual, i.fitness, i.genome FROM populations p JOIN individuals i "
                             "ON i.id = p.individual WHERE p.run = ? AND p.generation = ? ORDER BY p.rank",
                             (run, last))]
    # A kept individual's parents may be pruned: their ids are kept (the store's ids), and only ids in
    # the archive resolve, so the references are written with foreign keys off.
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"cannot write {out}: {exc.strerror}") from None
    sweep(out.parent)
    tmp = out.with_name(f".{out.name}.{os.getpid()}.tmp")
    try:
        for leftover in _beside(tmp):
            leftover.unlink(missing_ok=True)
        with closing(sqlite3.connect(str(tmp))) as con:  # made whole under tmp's name: no lock, no .creating
            con.execute("PRAGMA journal_mode = OFF")  # an unfinished file is thrown away, never rolled back
            con.execute("PRAGMA foreign_keys = OFF")
            LINEAGE_STORE.create(con, LINEAGE_STORE.schema + _STATS + _FINAL)
            with con:
                con.execute(f"INSERT INTO runs VALUES ({','.join('?' * len(run_row))})", run_row)
                con.executemany(f"INSERT INTO individuals VALUES ({','.join('?' * 12)})", individuals)
                con.executemany("INSERT INTO mutations VALUES (?, ?, ?, ?, ?)", mutations)
                con.executemany("INSERT INTO populations VALUES (?, ?, ?, ?)", pops)
                con.executemany(f"INSERT INTO generation_stats VALUES ({','.join('?' * 12)})", stats)
                con.executemany("INSERT INTO final_population VALUES (?, ?, ?, ?, ?)", final)
                con.executemany("INSERT INTO meta (key, value) VALUES (?, ?)",
                                [("archive_of", json.dumps({"store": source.name, "run": run,
                                                            "individuals": int(total)})),
                                 ("archive_keeps", json.dumps(KEEPS))])
            with con:
                con.execute("INSERT INTO meta (key, value) VALUES (?, ?)", (DIGEST_KEY, content_digest(con)))
            con.execute("VACUUM")
        fsync(tmp)
        if out.exists():
            raise InputError(f"{out} already exists; an archive is written once (remove it to write it again)")
        os.replace(tmp, out)
        fsync(out.parent)
        record_digest(out, replace=True)
    except sqlite3.Error as exc:
        raise InputError(f"cannot write {out}: {exc}") from None
    except OSError as exc:
        raise InputError(f"cannot write {out}: {exc.strerror}") from None
    finally:
        for leftover in _beside(tmp):
            leftover.unlink(missing_ok=True)
    return ArchiveInfo(path=out, individuals=len(keep), of_individuals=int(total), bytes=out.stat().st_size,
                       digest=archive_digest(out))


_LEFTOVER = re.compile(r"\.(?:.+\.lineage|DIGESTS)\.(\d+)\.tmp(?:\.creating|\.lock)?(?:-journal|-wal|-shm)?")
"""What writing an archive (or DIGESTS) leaves in its folder when killed: ``.<name>.<pid>.tmp`` and
the files beside it (older versions also made ``.tmp.creating`` and ``.tmp.lock``)."""


def _beside(tmp: Path) -> list[Path]:
    return [Path(str(tmp) + s) for s in ("", "-journal", "-wal", "-shm", ".lock", ".creating", ".creating-journal",
                                         ".creating-wal", ".creating-shm")]


def sweep(folder: Path) -> list[Path]:
    """Removes what killed archive writers left in an archive folder; returns what was removed.

    Only the files of a process that is gone: a writer still alive (of this version or an older
    one) keeps its own.
    """
    removed = []
    try:
        names = [p for p in folder.iterdir() if p.name.startswith(".")]
    except OSError:
        return removed
    for path in names:
        match = _LEFTOVER.fullmatch(path.name)
        if match is None or _alive(int(match.group(1))):
            continue
        with suppress(OSError):
            path.unlink()
            removed.append(path)
    return removed


def _alive(pid: int) -> bool:
    if pid == os.getpid():
        return True  # this process's own are removed by the writer that made them
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OverflowError):
        return True
    return True

