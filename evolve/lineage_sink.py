"""The lineage store as the GA's source and sink: a run's settings and elites read, each generation written.

The GA (:mod:`evolve.ga`) breeds and is told evaluations; it holds no SQL. This is all of the SQL a
run of it needs: where the run stands (:meth:`LineageSink.start`), the elites a generation breeds
from (:meth:`LineageSink.elites`, read back from the store, so a resumed run breeds from exactly
what it wrote), every genome the run has evaluated (:meth:`LineageSink.evaluated`, for clone reuse),
and one generation written in one transaction and checkpointed (:meth:`LineageSink.write`).
"""

from __future__ import annotations

import json
import sqlite3
import time
from collections.abc import Sequence
from typing import Any

import numpy as np

from evolve.records import blob_to_genome, evaluation_from_row
from evolve.store import NewIndividual, checkpoint, write_generation
from landscape.evaluation import Evaluation


class LineageSink:
    """One run of a lineage store, as the GA reads and writes it.

    Args:
        con: The store, writable.
        run: The run.
    """

    def __init__(self, con: sqlite3.Connection, run: int) -> None:
        self.con, self.run = con, run

    def start(self) -> tuple[int, dict[str, Any], int]:
        """The run's seed, its GA config (JSON) and its last completed generation (-1: none yet)."""
        seed, ga_json, done = self.con.execute(
            "SELECT seed, ga, generations_completed FROM runs WHERE run = ?", (self.run,)
        ).fetchone()
        return seed, json.loads(ga_json), done

    def elites(self, generation: int, top: int) -> tuple[list[int], np.ndarray, np.ndarray]:
        """Ids, genomes and fitnesses of the ``top`` fittest of a generation, fittest first."""
        rows = self.con.execute(
            "SELECT i.id, i.genome, i.fitness FROM populations p JOIN individuals i ON i.id = p.individual "
            "WHERE p.run = ? AND p.generation = ? AND p.rank < ? ORDER BY p.rank",
            (self.run, generation, top),
        ).fetchall()
        return [r[0] for r in rows], np.array([blob_to_genome(r[1]) for r in rows]), np.array([r[2] for r in rows])

    def evaluated(self) -> dict[bytes, Evaluation]:
        """Every genome the run has evaluated so far, by its bytes (rebuilt from the store on a resume)."""
        rows = self.con.execute("SELECT genome, fitness, steps, halt, gait FROM individuals WHERE run = ?",
                                (self.run,))
        return {blob: evaluation_from_row(*rest) for blob, *rest in rows}

    def write(self, generation: int, survivors: Sequence[tuple[int, float]], born: Sequence[NewIndividual],
              seconds: float, *, completed: bool) -> float:
        """Writes a generation in one transaction and checkpoints it; returns the checkpoint's seconds."""
        write_generation(self.con, self.run, generation, survivors, born, seconds, completed=completed)
        t = time.perf_counter()
        checkpoint(self.con)
        return time.perf_counter() - t
