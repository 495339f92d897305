"""The evaluation cache: a genome already evaluated under a problem is never simulated again.

One SQLite file (``<store stem>.cache.db`` beside a lineage store, by default) holds evaluations
keyed by the problem (a SHA-256 of its description and of the versions of the packages that decide
a fitness and the numerics floor, :func:`evolve.provenance.fitness_identity`) and the genome's bytes. Entries hold
fitness, steps, halt, gait (JSON) and, when one was asked for, the centre-of-mass trajectory
(float64 bytes); nothing is pickled. ``":memory:"`` gives a cache that lasts as long as the
process. :class:`evolve.evaluator.Evaluator` puts it in front of the executors.
"""

from __future__ import annotations

import hashlib
import json
import sqlite3
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from evolve.provenance import fitness_identity
from evolve.records import blob_to_genome, evaluation_from_row, evaluation_row, genome_to_blob
from evolve.sqlite_file import FileKind
from landscape.errors import InputError
from landscape.evaluation import Evaluation
from landscape.registry import normalize

EVALUATION_CACHE = FileKind(application="landscape-evaluation-cache", what="an evaluation cache",
                            fix="pass another --cache", schema_version=1, readable=(1,))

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

MEMORY = ":memory:"


def cache_path_for(store: str | Path) -> Path:
    """The default cache of a store: ``runs.db`` -> ``runs.cache.db``, in the same directory."""
    p = Path(store)
    return p.with_name(p.stem + ".cache.db")


def problem_key(description: dict[str, Any]) -> str:
    """The cache key of a problem: its description and the versions that decide a fitness.

    Raises:
        InputError: If the description names no factory (a problem that cannot be rebuilt has no
            identity a cache could trust: two lambdas may share a name).
    """
    d = normalize(description)
    if d.get("factory") is None:
        raise InputError(f"problem {d.get('name')!r} cannot be cached: it cannot be rebuilt from its description; "
                         "register its function with @landscape.register_function")
    blob = json.dumps({"problem": d, **fitness_identity(description=d)}, sort_keys=True)
    return hashlib.sha256(blob.encode()).hexdigest()


class EvaluationCache:
    """The cache file (created on first use), or an in-memory cache for ``":memory:"``.

    Raises:
        InputError: If the file exists but is not an evaluation cache, or is of a newer schema.
    """

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        memory = str(path) == MEMORY
        if not memory and not self.path.parent.is_dir():
            raise InputError(f"cannot create the evaluation cache {self.path}: its directory does not exist")
        fresh = memory or not self.path.exists() or self.path.stat().st_size == 0
        try:
            self._con = sqlite3.connect(MEMORY if memory else self.path, timeout=30)
        except sqlite3.Error as exc:
            raise InputError(f"cannot open the evaluation cache {self.path}: {exc}; pass another --cache") from None
        try:
            if fresh:
                if not memory:
                    self._con.execute("PRAGMA journal_mode = WAL")
                EVALUATION_CACHE.create(self._con, _SCHEMA)
            EVALUATION_CACHE.check(self._con, self.path)
        except BaseException:
            self._con.close()
            raise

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
        *columns, traj = row
        return evaluation_from_row(*columns, trajectory=None if traj is None else blob_to_genome(traj).reshape(-1, 3))

    def put(self, problem: str, genomes: Sequence[np.ndarray], evaluations: Sequence[Evaluation]) -> None:
        """Stores evaluations (a trajectory, when present, replaces an entry without one)."""
        rows = [(problem, genome_to_blob(g), *evaluation_row(e),
                 None if e.trajectory is None else genome_to_blob(np.asarray(e.trajectory).ravel()))
                for g, e in zip(genomes, evaluations, strict=True)]
        with self._con:
            self._con.executemany(
                "INSERT INTO evaluations VALUES (?, ?, ?, ?, ?, ?, ?) ON CONFLICT (problem, genome) DO UPDATE SET "
                "trajectory = COALESCE(excluded.trajectory, evaluations.trajectory)", rows)
