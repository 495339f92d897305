"""An evaluation cache beside a lineage store: a genome already evaluated is never simulated again.

One SQLite file (``<store stem>.cache.db`` by default) holds evaluations keyed by the problem
(a SHA-256 of its description and of the versions of the packages that decide a fitness) and the
genome's bytes. Entries hold fitness, steps, halt, gait (JSON) and, when one was asked for, the
centre-of-mass trajectory (float64 bytes); nothing is pickled. The lineage store itself is only
read.

:class:`CachedEvaluator` puts the cache in front of any executor of :mod:`evolve.executors`
and counts what it simulated and what it found.
"""

from __future__ import annotations

import hashlib
import json
import sqlite3
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from evolve.ga import versions
from evolve.store import StoreError, blob_to_genome, genome_to_blob
from landscape.evaluation import Evaluation, GaitSummary

APPLICATION = "landscape-evaluation-cache"
SCHEMA_VERSION = 1
_SCHEMA = """
CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE evaluations (
    problem TEXT NOT NULL,
    genome BLOB NOT NULL,
    fitness REAL NOT NULL,
    steps INTEGER NOT NULL,
    halt TEXT NOT NULL,
    gait TEXT,
    trajectory BLOB,
    PRIMARY KEY (problem, genome)
) WITHOUT ROWID;
"""


def cache_path_for(store: str | Path) -> Path:
    """The default cache of a store: ``runs.db`` -> ``runs.cache.db``, in the same directory."""
    p = Path(store)
    return p.with_name(p.stem + ".cache.db")


def problem_key(description: dict[str, Any]) -> str:
    """The cache key of a problem: its description and the versions that decide a fitness."""
    v = versions()
    blob = json.dumps({"problem": description, "pybullet": v.get("pybullet"), "numpy": v.get("numpy")},
                      sort_keys=True)
    return hashlib.sha256(blob.encode()).hexdigest()


class EvaluationCache:
    """The cache file (created on first use).

    Raises:
        StoreError: If the file exists but is not an evaluation cache, or is of a newer schema.
    """

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        fresh = not self.path.exists() or self.path.stat().st_size == 0
        if not self.path.parent.is_dir():
            raise StoreError(f"cannot create the evaluation cache {self.path}: its directory does not exist")
        try:
            self._con = sqlite3.connect(self.path, timeout=30)
        except sqlite3.Error as exc:
            raise StoreError(f"cannot open the evaluation cache {self.path}: {exc}; pass another --cache") from None
        try:
            if fresh:
                self._con.execute("PRAGMA journal_mode = WAL")
                with self._con:
                    self._con.executescript(_SCHEMA)
                    self._con.executemany("INSERT INTO meta VALUES (?, ?)",
                                          [("application", APPLICATION), ("schema_version", str(SCHEMA_VERSION))])
            meta = dict(self._con.execute("SELECT key, value FROM meta").fetchall())
        except sqlite3.DatabaseError:
            self._con.close()
            raise StoreError(f"{self.path} is not an evaluation cache (corrupt or another kind of file); "
                             "pass another --cache") from None
        if meta.get("application") != APPLICATION:
            self._con.close()
            raise StoreError(f"{self.path} is not an evaluation cache; pass another --cache")
        if int(meta.get("schema_version", "0")) != SCHEMA_VERSION:
            self._con.close()
            raise StoreError(f"{self.path} has cache schema {meta.get('schema_version')}; this landscape reads "
                             f"{SCHEMA_VERSION}")

    def close(self) -> None:
        """Closes the file."""
        self._con.close()

    def get(self, problem: str, genome: np.ndarray, *, trajectory: bool = False) -> Evaluation | None:
        """The cached evaluation of a genome, or ``None`` (also when a trajectory is wanted but absent)."""
        row = self._con.execute(
            "SELECT fitness, steps, halt, gait, trajectory FROM evaluations WHERE problem = ? AND genome = ?",
            (problem, genome_to_blob(genome))).fetchone()
        if row is None or (trajectory and row[4] is None):
            return None
        fitness, steps, halt, gait, traj = row
        return Evaluation(fitness=fitness, steps=steps, halt=halt,
                          gait=None if gait is None else GaitSummary(**json.loads(gait)),
                          trajectory=None if traj is None else blob_to_genome(traj).reshape(-1, 3))

    def put(self, problem: str, genomes: Sequence[np.ndarray], evaluations: Sequence[Evaluation]) -> None:
        """Stores evaluations (a trajectory, when present, replaces an entry without one)."""
        rows = [(problem, genome_to_blob(g), e.fitness, e.steps, e.halt,
                 None if e.gait is None else json.dumps(dict(e.gait.__dict__)),
                 None if e.trajectory is None else genome_to_blob(np.asarray(e.trajectory).ravel()))
                for g, e in zip(genomes, evaluations, strict=True)]
        with self._con:
            self._con.executemany(
                "INSERT INTO evaluations VALUES (?, ?, ?, ?, ?, ?, ?) ON CONFLICT (problem, genome) DO UPDATE SET "
                "trajectory = COALESCE(excluded.trajectory, evaluations.trajectory)", rows)


class CachedEvaluator:
    """Evaluates genomes of one problem through the cache, simulating only what it lacks.

    Args:
        cache: The cache.
        description: The problem's description (``problem.describe()``).
        evaluate_many: Evaluates a list of genomes in order (an executor's ``map``).
        progress: Called with the number of genomes done, for a progress bar.
        announce: Called with the number of distinct genomes a call to :meth:`evaluate` will
            deliver, before it starts (a progress bar's total).
        batch: Genomes per call to ``evaluate_many`` (and per commit to the cache).
    """

    def __init__(self, cache: EvaluationCache, description: dict[str, Any],
                 evaluate_many: Callable[[list[np.ndarray]], list[Evaluation]], *,
                 progress: Callable[[int], None] | None = None,
                 announce: Callable[[int], None] | None = None, batch: int = 64) -> None:
        self.cache = cache
        self.key = problem_key(description)
        self.evaluate_many = evaluate_many
        self.progress = progress
        self.announce = announce
        self.batch = batch
        self.simulated = 0
        self.from_cache = 0

    def seed(self, genomes: Sequence[np.ndarray], evaluations: Sequence[Evaluation]) -> None:
        """Adds evaluations known from elsewhere (the lineage log), without simulating them."""
        self.cache.put(self.key, genomes, evaluations)

    def evaluate(self, genomes: Sequence[np.ndarray]) -> list[Evaluation]:
        """Evaluations of the genomes, in order; each distinct missing genome is simulated once."""
        found: dict[bytes, Evaluation] = {}
        missing: dict[bytes, np.ndarray] = {}
        for g in genomes:
            b = genome_to_blob(g)
            if b in found or b in missing:
                continue
            e = self.cache.get(self.key, g)
            if e is None:
                missing[b] = np.asarray(g, dtype=np.float64)
            else:
                found[b] = e
        self.from_cache += len(found)
        if self.announce is not None:
            self.announce(len(found) + len(missing))
        if self.progress is not None and found:
            self.progress(len(found))
        todo = list(missing.items())
        for i in range(0, len(todo), self.batch):
            part = todo[i:i + self.batch]
            done = self.evaluate_many([g for _, g in part])
            self.cache.put(self.key, [g for _, g in part], done)
            found.update({b: e for (b, _), e in zip(part, done, strict=True)})
            self.simulated += len(part)
            if self.progress is not None:
                self.progress(len(part))
        return [found[genome_to_blob(g)] for g in genomes]
