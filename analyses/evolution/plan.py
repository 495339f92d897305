"""The evolution's own plan: the individuals its runs will breed, timed, with the GA's own work timed apart.

Counted by :func:`analyses.budget.counts.ga_evaluations` (an upper bound: clones take the run's
evaluation). The GA's own work an evaluation (breeding, the store's transaction and checkpoint a
generation), which on a cheap problem is most of an evolution's time, is timed by a trial: the
runs' GA for at most :data:`TRIAL_GENERATIONS` generations, into a store in a temporary folder, on
a problem whose evaluation costs nothing (:class:`analyses.budget.free.FreeProblem`).
"""

from __future__ import annotations

import json
import sqlite3
import tempfile
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

from analyses.budget.counts import ga_evaluations
from analyses.budget.plan import Part, Plan, make_plan
from analyses.budget.power import groups_warning
from evolve.config import GAConfig
from evolve.executors import SerialExecutor, Where
from landscape.problem import Problem

TRIAL_GENERATIONS = 2
"""Generations after the initial one that the trial of the GA's own work evolves."""


def ga_trial(ga: GAConfig) -> Callable[[Problem], int]:
    """A trial of the GA's own work: ``ga`` for a few generations on the problem given, into a throwaway store."""
    from evolve.ga import evolve_into
    from evolve.lineage_sink import LineageSink
    from evolve.runs import create_runs
    from evolve.store import open_store

    short = replace(ga, generations=min(ga.generations, TRIAL_GENERATIONS))

    def trial(free: Problem) -> int:
        with tempfile.TemporaryDirectory() as folder:
            con = open_store(Path(folder) / "trial.db", mode="create")
            try:
                (run,) = create_runs(con, 1, seed=0, problem=free.describe(), ga=short)
                evolve_into(LineageSink(con, run), run, free.layout, SerialExecutor(free))
            finally:
                con.close()
        return ga_evaluations(short.generations, short.population, short.elites, -1)

    return trial


def _warnings(command: str, sizes: Sequence[int]) -> list[str | None]:
    """``compare``: whether its Mann-Whitney test of the first run set against the others can reject."""
    return [groups_warning(sizes[0], min(sizes[1:]))] if command == "compare" and len(sizes) > 1 else []


def new_evolution_plan(problems: Sequence[Problem], runs: int, ga: GAConfig, where: Where, command: str) -> Plan:
    """The plan of a new store: ``runs`` runs of each problem under ``ga``, timed on random genomes."""
    each = runs * ga_evaluations(ga.generations, ga.population, ga.elites, -1)
    return make_plan(command, [Part(p, each, None, ga_trial(ga)) for p in problems], where, bound="at most",
                     warnings=_warnings(command, [runs] * len(problems)),
                     timed_on="random genomes (generation 0's kind; evolved ones may run longer)")


def store_evolution_plan(con: sqlite3.Connection, runs: Sequence[int], path: str | Path, command: str,
                         where: Where, generations: int | None = None) -> Plan:
    """The plan of these runs of a store, each to its last generation (or to ``generations``, a resume's raise)."""
    from evolve.lineage import Lineage
    from landscape.registry import rebuild

    rows = {r: con.execute("SELECT ga, generations_completed, problem FROM runs WHERE run = ?", (r,)).fetchone()
            for r in runs}
    parts: dict[str, list[Any]] = {}
    for r, (ga_text, done, problem) in rows.items():
        ga = GAConfig.from_dict(json.loads(ga_text))
        if generations is not None:
            ga = replace(ga, generations=max(generations, ga.generations))
        part = parts.setdefault(problem, [0, ga, []])
        part[0] += ga_evaluations(ga.generations, ga.population, ga.elites, done)
        if done >= 0:
            part[2].append(r)
    built = []
    for problem, (n, ga, resumed) in parts.items():
        genomes = None
        if resumed:
            with Lineage(path) as lin:
                genomes = [lin.best(r).genome for r in resumed]
        built.append(Part(rebuild(json.loads(problem)), n, genomes, ga_trial(ga)))
    sizes = list(Counter(p for (p,) in con.execute("SELECT problem FROM runs ORDER BY run")).values())
    evolved = any(p.genomes for p in built)
    return make_plan(command, built, where, bound="at most", warnings=_warnings(command, sizes),
                     timed_on="the runs' bests so far" if evolved else "random genomes (generation 0's kind; evolved "
                     "ones may run longer)")
