"""Evolving into a lineage store, new or resumed: the study behind ``landscape evolve`` and ``compare``.

The settings say what to evolve (the problems of a new store, or ``resume``); the study refuses
what cannot be done before the store is touched, plans, opens the store as asked and evolves its
runs. A resume is checked on a reader first (flags against the store, numerics, MuJoCo, a
writer at work, damage), so a refused or idle resume writes not a byte. Messages name the flags,
since the flags are how a person says what a setting is.
"""

from __future__ import annotations

import sqlite3
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from analyses.budget.plan import Plan
from analyses.evolution.plan import new_evolution_plan, store_evolution_plan
from evolve.config import GAConfig
from evolve.executors import Where
from evolve.ga import GenerationStats
from evolve.lock import check_no_writer
from evolve.resume import ResumeRequest, resume_conflicts
from evolve.runs import create_runs, evolve_runs, generations_left, resume_targets, runs_to_resume
from evolve.store import LINEAGE_STORE, check_not_archive, open_store
from landscape.errors import InputError
from landscape.problem import Problem

MAX_RUNS = 100_000
"""The most runs a store is created with (each run is an evolution of its own: split larger studies)."""


@dataclass(frozen=True)
class EvolveSettings:
    """What to evolve into the store ``db``.

    Attributes:
        db: The lineage store.
        problems: A new store's problems, ``--runs`` runs of each (empty with ``resume``).
        runs: Runs of each problem.
        seed: The experiment seed (run seeds are derived from it).
        ga: The GA of a new store's runs.
        resume: Continue the store's unfinished runs (raised to ``generations`` if given).
        force: Replace an existing store.
        generations: With ``resume``, the generations to raise every run to.
        request: With ``resume``, what the flags given ask of the store (each checked against it).
        command: The command, for the lines that say how to continue.
    """

    db: str
    problems: tuple[Problem, ...] = ()
    runs: int = 1
    seed: int = 0
    ga: GAConfig = field(default_factory=GAConfig)
    resume: bool = False
    force: bool = False
    generations: int | None = None
    request: ResumeRequest | None = None
    command: str = "evolve"
    mutations_given: bool = False

    @property
    def path(self) -> Path:
        """The store's path."""
        return Path(self.db)


class EvolveStudy:
    """The evolution the settings ask for: checked, planned, then run into the store."""

    def __init__(self, settings: EvolveSettings) -> None:
        self.settings = settings

    def check_new(self) -> None:
        """Refuses, before any work, a new store the settings cannot make.

        Raises:
            InputError: On more runs than a store holds, or more mean mutations than a problem has loci.
        """
        s = self.settings
        if s.runs > MAX_RUNS:
            raise InputError(f"--runs {s.runs} is above {MAX_RUNS:,} runs a store; split the study over several "
                             "stores")
        for problem in s.problems:
            n = len(problem.layout)
            if s.mutations_given and s.ga.mutations_mean > n:
                raise InputError(f"--mutations {s.ga.mutations_mean:g} is more than the {n} loci of {problem.name}; "
                                 f"expected at most {n}")

    def probe(self) -> tuple[sqlite3.Connection, list[int]]:
        """The store opened as a reader, checked against the settings, and the runs a resume would evolve or raise.

        Raises:
            InputError: If ``force`` is given too, the store is an archive or damaged, a flag contradicts
                it, it holds no runs, or a run to continue was evolved on another numerics floor or MuJoCo.
        """
        s = self.settings
        if s.force:
            raise InputError("--resume continues a store and --force replaces it; pass one of them")
        check_no_writer(s.path)  # before the reader opens: a store being written is not "completed"
        probe = open_store(s.path, mode="read")
        try:
            check_not_archive(probe, s.path)
            LINEAGE_STORE.check_intact(probe, s.path)  # a damaged store is refused, not found finished
            self._check_request()
            return probe, runs_to_resume(probe, s.path, s.generations)
        except BaseException:
            probe.close()
            raise

    def _check_request(self) -> None:
        """Refuses a resume whose flags contradict the store, naming each one (a resumed run is the run it began)."""
        s = self.settings
        if s.request is None or not s.path.exists():
            return  # open_store says it is missing
        conflicts = resume_conflicts(s.path, s.request)
        if conflicts:
            raise InputError(f"--resume continues {s.path} as it was made, but {'; '.join(conflicts)}; drop these "
                             "flags to continue it, or evolve a new store")

    def plan(self, where: Where) -> Plan:
        """What the study would evolve, and its estimate; nothing is written.

        Raises:
            InputError: As :meth:`probe` for a resume; for a new store, if it exists and ``force`` is not given.
        """
        s = self.settings
        if s.resume:
            probe, todo = self.probe()
            try:
                return store_evolution_plan(probe, todo, s.db, s.command, where, s.generations)
            finally:
                probe.close()
        if s.path.exists() and not s.force:  # the refusal the run would make, before the plan
            raise InputError(f"{s.db} already exists; pass --resume to continue it or --force to replace it")
        self.check_new()
        return new_evolution_plan(list(s.problems), s.runs, s.ga, where, s.command)

    def open(self) -> tuple[sqlite3.Connection, list[int]]:
        """The store opened as the settings ask, and the runs to evolve.

        A new store gets its runs as part of its creation (a kill leaves no store or one with every
        run); a resumed one, its unfinished runs. The store is closed again if anything fails.
        """
        s = self.settings
        if s.resume:  # every setting is checked before the store is touched
            probe, todo = self.probe()
            if not todo:
                return probe, []  # a reader: closing it writes nothing
            probe.close()
            con = open_store(s.path, mode="append")
            try:
                return con, resume_targets(con, s.generations)
            except BaseException:
                con.close()
                raise
        self.check_new()
        runs: list[int] = []

        def add_runs(c: sqlite3.Connection) -> None:
            for problem in s.problems:
                runs.extend(create_runs(c, s.runs, seed=s.seed, problem=problem.describe(), ga=s.ga))

        return open_store(s.path, mode="overwrite" if s.force else "create", setup=add_runs), runs

    def open_plan(self, con: sqlite3.Connection, runs: Sequence[int], where: Where) -> tuple[Plan, int]:
        """The plan of the runs of the open store, and the generations they have left (a progress bar's total)."""
        return (store_evolution_plan(con, list(runs), self.settings.path, self.settings.command, where),
                generations_left(con, list(runs)))

    @staticmethod
    def run(con: sqlite3.Connection, runs: Sequence[int], where: Where,
            on_generation: Callable[[GenerationStats], None]) -> None:
        """Evolves the runs of the open store one after another, each to its last generation.

        Raises:
            KeyboardInterrupt: After marking the running run stopped (``--resume`` continues it exactly).
        """
        evolve_runs(con, list(runs), where.start, on_generation=on_generation)
