"""Reading a lineage store: runs, per-generation statistics, individuals and their ancestry.

Read-only (the store is opened with SQLite's ``mode=ro``; an archive is first checked against its
digests, :mod:`evolve.archive_check`, and a damaged one refused). Tables come back as pandas
DataFrames, single records as frozen dataclasses.

Example:
    >>> lin = Lineage("s.db")                                   # doctest: +SKIP
    >>> lin.generation_stats(0).plot(x="generation", y=["best", "mean"])  # doctest: +SKIP
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from evolve.config import GAConfig
from evolve.lock import being_written
from evolve.records import blob_to_genome, evaluation_from_row, gait_from_json
from evolve.store import open_store
from landscape.errors import InputError
from landscape.evaluation import WALK_MIN_DISTANCE, Evaluation
from landscape.problem import Problem
from landscape.registry import normalize, physics_of, rebuild, run_set_of


@dataclass(frozen=True)
class Individual:
    """One logged individual.

    Attributes:
        id: Its id in the store.
        run: Its run.
        generation: The generation it was born in.
        origin: ``initial``, ``crossover`` or ``mutation``.
        parent1: First parent's id (the source of loci below the crossover point), or ``None``.
        parent2: Second parent's id, or ``None``.
        crossover_point: For a crossover child, the first locus taken from ``parent2``.
        genome: Its genome.
        fitness: Its logged fitness, ul.
        steps: Physics steps of its evaluation.
        halt: Why its evaluation stopped.
        gait: Its gait summary, as logged.
        mutations: ``(locus, kind, old, new)`` of each point mutation it carries.
    """

    id: int
    run: int
    generation: int
    origin: str
    parent1: int | None
    parent2: int | None
    crossover_point: int | None
    genome: np.ndarray
    fitness: float
    steps: int
    halt: str
    gait: dict[str, Any] | None
    mutations: tuple[tuple[int, str, float, float], ...]

    @property
    def evaluation(self) -> Evaluation:
        """Its logged evaluation (fitness, steps, halt, gait), as the problem returned it."""
        return evaluation_from_row(self.fitness, self.steps, self.halt, self.gait)


class Lineage:
    """A read-only view of a lineage store.

    Args:
        path: The SQLite store.

    Raises:
        InputError: If the file is missing, not a store, corrupt or of another schema.
    """

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self._con = open_store(self.path, mode="read")

    def close(self) -> None:
        """Closes the store."""
        self._con.close()

    def __enter__(self) -> Lineage:
        return self

    def check_readable(self) -> None:
        """Reads a row of every table a reader reads, and every run's group: a damaged store fails here.

        Raises:
            sqlite3.DatabaseError: If a page a reader needs cannot be read.
        """
        for run in self.runs()["run"]:
            self.group(int(run))
        for table in ("individuals", "populations", "mutations"):
            self._con.execute(f"SELECT * FROM {table} LIMIT 1").fetchall()

    def __exit__(self, *exc: object) -> None:
        self.close()

    def runs(self) -> pd.DataFrame:
        """One row per run.

        Columns: run, problem (its name), run_set (``None`` unless the problem is a biped), seed,
        status (``completed``, ``stopped``, ``running``, or ``interrupted`` for a run that reads
        ``running`` while no process holds the store's lock), generations_completed, seconds,
        created, updated.
        """
        df = pd.read_sql_query(
            "SELECT run, problem, seed, status, generations_completed, seconds, created, updated FROM runs "
            "ORDER BY run", self._con)
        described = [json.loads(text) for text in df["problem"]]
        df["problem"] = [d.get("name") for d in described]
        df.insert(2, "run_set", pd.Series([run_set_of(d) for d in described], index=df.index, dtype=object))
        running = df["status"] == "running"
        if running.any() and not being_written(self.path):
            df.loc[running, "status"] = "interrupted"
        return df

    def evaluated_runs(self) -> list[int]:
        """The runs that hold at least one evaluated generation (a run just begun has none), in order."""
        return [int(r.run) for r in self.runs().itertuples() if int(r.generations_completed) >= 0]

    def incomplete(self) -> list[tuple[int, str, int]]:
        """``(run, status, last committed generation)`` of every run that has not completed.

        ``status`` is ``stopped`` (Ctrl-C, or a batch that could not finish), ``interrupted`` (it
        reads ``running`` but no process holds the store's lock: the process was killed) or
        ``running`` (a process is writing it now).
        """
        table = self.runs()
        return [(int(r.run), str(r.status), int(r.generations_completed)) for r in table.itertuples()
                if r.status != "completed"]

    def problem(self, run: int) -> dict[str, Any]:
        """The run's problem as stored (its description, in today's form: :func:`landscape.registry.normalize`)."""
        self._check_run(run)
        (text,) = self._con.execute("SELECT problem FROM runs WHERE run = ?", (run,)).fetchone()
        return normalize(json.loads(text))

    def rebuild(self, run: int) -> Problem:
        """The run's problem, built again from its description (it evaluates as the run did)."""
        return rebuild(self.problem(run))

    def run_set(self, run: int) -> int | None:
        """The paper's run set of a biped run; ``None`` for any other problem."""
        return run_set_of(self.problem(run))

    def group(self, run: int) -> int | str:
        """What reports group a run by: its run set for a biped, else its problem's name."""
        run_set = self.run_set(run)
        return run_set if run_set is not None else str(self.problem(run)["name"])

    def physics(self, run: int) -> dict[str, Any] | None:
        """The stored physics settings of a biped run; ``None`` for any other problem."""
        return physics_of(self.problem(run))

    def versions(self, run: int) -> dict[str, str]:
        """The package versions the run was evolved with."""
        self._check_run(run)
        (text,) = self._con.execute("SELECT versions FROM runs WHERE run = ?", (run,)).fetchone()
        return json.loads(text)

    def ga(self, run: int) -> dict[str, Any]:
        """The run's GA config as stored."""
        self._check_run(run)
        (text,) = self._con.execute("SELECT ga FROM runs WHERE run = ?", (run,)).fetchone()
        return json.loads(text)

    def individuals(self, run: int | None = None) -> pd.DataFrame:
        """Every individual of one run (or of all runs), without genomes.

        Columns: id, run, generation, origin, parent1, parent2, crossover_point, fitness, steps, halt.
        """
        if run is not None:
            self._check_run(run)
        where, params = ("WHERE run = ?", (run,)) if run is not None else ("", ())
        return pd.read_sql_query(
            "SELECT id, run, generation, origin, parent1, parent2, crossover_point, fitness, steps, halt "
            f"FROM individuals {where} ORDER BY id", self._con, params=params)

    def real_walkers(self, run: int) -> pd.DataFrame:
        """The run's evaluations that are real walkers (``GaitSummary.is_walk``), fittest first.

        Columns: id, generation, fitness, steps, alternating_touchdowns. Empty for a problem
        without a body.
        """
        max_steps = (self.physics(run) or {}).get("max_steps")
        rows = [] if max_steps is None else self._con.execute(
            "SELECT id, generation, fitness, steps, gait FROM individuals "
            "WHERE run = ? AND steps = ? AND fitness >= ? AND gait IS NOT NULL ORDER BY fitness DESC, id",
            (run, int(max_steps), WALK_MIN_DISTANCE)).fetchall()
        walks = []
        for ident, generation, fitness, steps, text in rows:
            gait = gait_from_json(text)
            if gait.is_walk(steps, int(max_steps), fitness):
                walks.append((ident, generation, fitness, steps, gait.alternating_touchdowns))
        return pd.DataFrame(walks, columns=["id", "generation", "fitness", "steps", "alternating_touchdowns"])

    def morphological_improvements(self, run: int) -> pd.DataFrame:
        """The run's mutants fitter than their parent that carry a morphological mutation, largest gain first.

        Columns: child, parent, generation, gain (child fitness minus parent fitness, ul), and
        body_mutations / control_mutations (how many of each the child carries). These are the
        steps across which a bypass, if the body opened one, would show.
        """
        self._check_run(run)
        return pd.read_sql_query(
            "SELECT c.id AS child, c.parent1 AS parent, c.generation, c.fitness - p.fitness AS gain, "
            "SUM(m.kind = 'morphology') AS body_mutations, SUM(m.kind = 'control') AS control_mutations "
            "FROM individuals c JOIN individuals p ON p.id = c.parent1 JOIN mutations m ON m.individual = c.id "
            "WHERE c.run = ? AND c.origin = 'mutation' AND c.fitness > p.fitness "
            "GROUP BY c.id HAVING body_mutations > 0 ORDER BY gain DESC, c.id", self._con, params=(run,))

    def simulated(self, run: int) -> pd.DataFrame:
        """The individuals of a run whose evaluation was simulated: id, generation, steps.

        A run with ``reuse_clones`` (``GAConfig``) simulated each distinct genome once, its first
        individual; a clone took that evaluation. A run without it simulated every individual.
        """
        if GAConfig.from_dict(self.ga(run)).reuse_clones:
            query = ("SELECT id, generation, steps FROM individuals WHERE id IN (SELECT MIN(id) FROM individuals "
                     "WHERE run = ? GROUP BY genome) ORDER BY id")
        else:
            query = "SELECT id, generation, steps FROM individuals WHERE run = ? ORDER BY id"
        return pd.read_sql_query(query, self._con, params=(run,))

    @property
    def is_archive(self) -> bool:
        """Whether the store is an archive (:mod:`evolve.archive`): a pruned store, whose individuals are a few.

        On an archive, :meth:`generation_stats` gives the whole run's counts (born, simulated and
        their steps, real walkers) where :meth:`simulated` and :meth:`real_walkers` see only the
        individuals kept.
        """
        return self._con.execute("SELECT 1 FROM meta WHERE key = 'archive_of'").fetchone() is not None

    def generation_stats(self, run: int) -> pd.DataFrame:
        """Best, mean and median fitness of each generation's population of one run.

        An archive (:mod:`evolve.archive`) keeps them, with more columns, in ``generation_stats``.
        """
        self._check_run(run)
        if self._con.execute("SELECT 1 FROM sqlite_master WHERE name = 'generation_stats'").fetchone():
            return pd.read_sql_query("SELECT * FROM generation_stats WHERE run = ? ORDER BY generation", self._con,
                                     params=(run,)).drop(columns="run")
        df = pd.read_sql_query(
            "SELECT p.generation, i.fitness FROM populations p JOIN individuals i ON i.id = p.individual "
            "WHERE p.run = ?", self._con, params=(run,))
        out = df.groupby("generation")["fitness"].agg(best="max", mean="mean", median="median").reset_index()
        return out

    def population(self, run: int, generation: int) -> tuple[np.ndarray, np.ndarray]:
        """The genomes and fitnesses of one generation's population, in rank order (fittest first).

        Returned as arrays rather than :class:`Individual` objects: a PCA of populations reads
        hundreds of genomes a generation and needs nothing else of them.

        Raises:
            InputError: If the run has no such generation.
        """
        self._check_run(run)
        rows = self._con.execute(
            "SELECT i.genome, i.fitness FROM populations p JOIN individuals i ON i.id = p.individual "
            "WHERE p.run = ? AND p.generation = ? ORDER BY p.rank", (run, generation)).fetchall()
        if not rows:
            (last,) = self._con.execute("SELECT generations_completed FROM runs WHERE run = ?", (run,)).fetchone()
            raise InputError(f"run {run} of {self.path} has no generation {generation} (its generations run from 0 "
                             f"to {last})")
        return np.array([blob_to_genome(g) for g, _ in rows]), np.array([f for _, f in rows], dtype=float)

    def individual(self, individual_id: int) -> Individual:
        """One individual with its genome and mutations."""
        row = self._con.execute(
            "SELECT id, run, generation, origin, parent1, parent2, crossover_point, genome, fitness, steps, halt, "
            "gait FROM individuals WHERE id = ?", (int(individual_id),)).fetchone()
        if row is None:
            n, low, high = self._con.execute("SELECT COUNT(*), MIN(id), MAX(id) FROM individuals").fetchone()
            held = ("it holds no individuals" if n == 0 else
                    f"its ids run from {low} to {high}" if n == high - low + 1 else
                    f"it holds {n:,} ids from {low} to {high}, the lineages of its final bests")  # an archive
            raise InputError(f"no individual {individual_id} in {self.path} ({held})")
        muts = tuple(self._con.execute(
            "SELECT locus, kind, old, new FROM mutations WHERE individual = ? ORDER BY locus", (row[0],)).fetchall())
        return Individual(*row[:7], blob_to_genome(row[7]), row[8], row[9], row[10],
                          None if row[11] is None else json.loads(row[11]), muts)

    def ancestry(self, individual_id: int) -> list[Individual]:
        """The line from an individual back to the initial population, following ``parent1``.

        Each step's operator is its ``origin``; a crossover step's other parent is ``parent2``.
        The list starts with the individual itself and ends with an initial individual.
        """
        line = [self.individual(individual_id)]
        while line[-1].parent1 is not None:
            line.append(self.individual(line[-1].parent1))
        return line

    def best(self, run: int, generation: int | None = None) -> Individual:
        """The fittest individual of a run's generation (the last completed one by default)."""
        self._check_run(run)
        if generation is None:
            (generation,) = self._con.execute(
                "SELECT generations_completed FROM runs WHERE run = ?", (run,)).fetchone()
        row = self._con.execute(
            "SELECT individual FROM populations WHERE run = ? AND generation = ? AND rank = 0",
            (run, generation)).fetchone()
        if row is None:
            raise InputError(f"run {run} of {self.path} has no generation {generation}")
        return self.individual(row[0])

    def _check_run(self, run: int) -> None:
        if self._con.execute("SELECT 1 FROM runs WHERE run = ?", (run,)).fetchone() is None:
            runs = [r for (r,) in self._con.execute("SELECT run FROM runs ORDER BY run")]
            raise InputError(f"no run {run} in {self.path}; its runs are {runs}")
