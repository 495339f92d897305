"""The evolution report as a result: final bests compared, Fig. 2's curves, start robustness, timings.

:func:`evolution_report` reads the stores and computes everything ``landscape report-evolution``
states: per run set, each run's final best with its halt and gait, whether it is a real walker,
what it keeps from imperceptibly leaned starts (:mod:`analyses.evolution.robustness`, simulated
here), the median, the fall-only baseline and a one-sided Mann-Whitney test against the first run
set; every run's fitness per generation; and the measured evaluation costs with the time model. It
writes nothing: :mod:`analyses.evolution.render` writes the report from the result.

The time model is fitted over the runs: evaluation seconds = a * evaluations + b * steps (world
building, and stepping), by non-negative least squares; from two runs (or one) it is an exact solve
of two unknowns, not a fit, and the report says so. One full-protocol run (300 + 299 * 150 =
45,150 evaluations) is then priced at the mean evaluation length seen, at the length seen in the
last tenth of the generations, and at the 2000-step ceiling. A run whose genomes are evaluated from
several starts (``SimConfig.starts``) simulates each genome that many times; the model counts its
simulations, with the scoring start's steps standing in for every start's (they are not stored), and
the price is given per start count.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from scipy.optimize import nnls

from analyses.evolution.compare import RunSetComparison, compare_runs
from analyses.evolution.figure import evolution_curves
from analyses.evolution.robustness import StartRobustness, start_robustness
from analyses.output.settings import physics_json
from analyses.output.tables import incomplete_text
from analyses.selection import open_lineage
from evolve.config import GAConfig
from evolve.lineage import Lineage
from landscape.biped.config import SimConfig
from landscape.errors import InputError

FULL_PROTOCOL_EVALUATIONS = GAConfig().evaluations  # 300 + 299 * 150 = 45,150


@dataclass(frozen=True)
class RunCost:
    """What one run cost: evaluations, steps and evaluation seconds.

    ``starts`` is how many simulations each evaluation took (``SimConfig.starts``); ``steps`` counts
    the scoring start's steps only.
    """

    store: str
    run: int
    run_set: int | str
    evaluations: int
    steps: int
    late_mean_steps: float
    seconds: float
    starts: int


@dataclass(frozen=True)
class TimeEstimate:
    """The fitted time model and the wall time of one full-protocol run it implies.

    Times are evaluation wall times of the runs' executors: one core for runs evolved serially.

    Attributes:
        seconds_per_evaluation: ``a``, the fixed cost of a simulation (world building), s; an
            evaluation from ``starts`` starts is that many simulations.
        seconds_per_step: ``b``, s.
        mean_steps: Mean steps per evaluation over all runs.
        late_mean_steps: Mean steps per evaluation over the last tenth of the generations.
        full_run_minutes: Minutes for 45,150 evaluations at ``mean_steps``, ``late_mean_steps``
            and 2000 steps.
    """

    seconds_per_evaluation: float
    seconds_per_step: float
    mean_steps: float
    late_mean_steps: float
    full_run_minutes: dict[str, float]


def run_costs(lineage: Lineage) -> list[RunCost]:
    """Simulated evaluations, their steps, and the seconds of each run of a store.

    A clone that took an evaluation the run already had (``GAConfig.reuse_clones``) cost no
    simulation, so it is not counted: the time model prices what was simulated.
    """
    runs = lineage.runs()
    out = []
    for row in runs.itertuples():
        if row.generations_completed < 0:
            continue
        late_from = row.generations_completed - max(1, (row.generations_completed + 1) // 10) + 1
        if lineage.is_archive:  # its counts, not its few individuals
            g = lineage.generation_stats(int(row.run))
            tail = g[g["generation"] >= late_from]
            evaluations, steps = int(g["simulated"].sum()), int(g["simulated_steps"].sum())
            late = tail["simulated_steps"].sum() / tail["simulated"].sum()
        else:
            mine = lineage.simulated(int(row.run))
            evaluations, steps = len(mine), int(mine["steps"].sum())
            late = mine.loc[mine["generation"] >= late_from, "steps"].mean()
        physics = lineage.physics(int(row.run))
        starts = SimConfig.from_dict(physics).starts if physics is not None else 1
        out.append(RunCost(store=str(lineage.path), run=row.run, run_set=lineage.group(int(row.run)),
                           evaluations=evaluations, steps=steps, late_mean_steps=float(late),
                           seconds=float(row.seconds), starts=starts))
    return out


def estimate_time(costs: Sequence[RunCost]) -> TimeEstimate:
    """Fits seconds = a * simulations + b * steps over runs and prices one full-protocol run of one start."""
    a_matrix = np.array([[c.evaluations * c.starts, c.steps * c.starts] for c in costs], dtype=float)
    seconds = np.array([c.seconds for c in costs])
    (a, b), _ = nnls(a_matrix, seconds)
    evals = sum(c.evaluations for c in costs)
    mean_steps = sum(c.steps for c in costs) / evals
    late = float(np.mean([c.late_mean_steps for c in costs]))
    minutes = {label: FULL_PROTOCOL_EVALUATIONS * (a + b * m) / 60
               for label, m in (("mean", mean_steps), ("late", late), ("ceiling", 2000.0))}
    return TimeEstimate(float(a), float(b), float(mean_steps), late, minutes)


@dataclass(frozen=True)
class EvolutionReport:
    """Everything the evolution report states, computed from its stores.

    Attributes:
        stores: The stores, as given.
        sets: Per run set, each run's final best and the test against the first set.
        curves: Best, mean and median per generation of every run (:func:`evolution_curves`).
        costs: What each run cost.
        estimate: The time model fitted over ``costs``.
        robustness: Each biped final best's start robustness, in run-set and run order.
        ga: The distinct GA settings of the runs (sorted by their JSON).
        physics: The distinct physics of the biped runs (sorted by their JSON).
        synthetic: Names of the problems without physics, sorted.
        incomplete: What the stores say of their incomplete runs.
    """

    stores: tuple[str, ...]
    sets: tuple[RunSetComparison, ...]
    curves: pd.DataFrame = field(repr=False, compare=False)
    costs: tuple[RunCost, ...]
    estimate: TimeEstimate
    robustness: tuple[StartRobustness, ...]
    ga: tuple[dict[str, Any], ...]
    physics: tuple[dict[str, Any], ...]
    synthetic: tuple[str, ...]
    incomplete: tuple[str, ...]

    @property
    def robustness_by_run(self) -> dict[tuple[str, int], StartRobustness]:
        """The start robustness by ``(store, run)``."""
        return {(r.store, r.run): r for r in self.robustness}


ARCHIVE_STATS = ("generation", "best", "mean", "real_walkers")
"""The per-generation columns an archive keeps in place of the individuals it pruned (the report reads them)."""


def check_reportable(paths: Sequence[str | Path]) -> None:
    """Every store can be reported: an archive keeps its per-generation statistics, and none is an imported lineage.

    Raises:
        InputError: Naming the archive and the table or columns it lacks, or the imported lineage
            (it has no GA config or evaluation time of this toolkit's to report).
    """
    import contextlib

    from evolve.importer import imported_from
    from evolve.store import is_archive, open_store

    for path in paths:
        with contextlib.closing(open_store(path, mode="read")) as con:
            if not is_archive(con):
                continue
            cols = {r[1] for r in con.execute("PRAGMA table_info(generation_stats)")}
        missing = [c for c in ARCHIVE_STATS if c not in cols]
        if missing:
            what = "its generation_stats table" if not cols else f"the columns {', '.join(missing)} of generation_stats"
            raise InputError(f"{path} is an archive without {what} (damaged, or written by something else); an "
                             "archive's report reads them in place of the individuals it pruned: restore it from "
                             "git or a backup")
    for path in paths:
        source = imported_from(path)
        if source is not None:
            raise InputError(f"{path} is a lineage imported from {source['file']}: it has no GA config or evaluation "
                             "time of this toolkit's to report; read it with runs, lineage, knockout, walks, project "
                             "or stn")


def evolution_report(paths: Sequence[str | Path], *, run_set: int | None = None) -> EvolutionReport:
    """The report of the stores (their runs of ``run_set``, if given); the final bests' leaned starts are simulated.

    Raises:
        InputError: If the stores hold no evaluated generation.
    """
    lineages = [open_lineage(p, run_set) for p in paths]
    try:
        sets = compare_runs(lineages)
        curves = evolution_curves(lineages)
        costs = [c for lin in lineages for c in run_costs(lin)]
        gas = {json.dumps(lin.ga(int(r)), sort_keys=True) for lin in lineages for r in lin.runs()["run"]}
        physics = {physics_json(lin.physics(int(r))) for lin in lineages for r in lin.runs()["run"]} - {None}
        others = sorted({str(lin.problem(int(r))["name"]) for lin in lineages for r in lin.runs()["run"]
                         if lin.physics(int(r)) is None})
        by_path = {str(lin.path): lin for lin in lineages}
        incomplete = [incomplete_text(lin.path, *x) for lin in lineages for x in lin.incomplete()]
        robust = {(b.store, b.run): start_robustness(by_path[b.store], b.individual) for c in sets for b in c.runs
                  if by_path[b.store].physics(b.run) is not None}  # only a body can lean
    finally:
        for lin in lineages:
            lin.close()
    if not sets:
        raise InputError("the stores hold no evaluated generation; evolve first")
    return EvolutionReport(
        stores=tuple(str(p) for p in paths), sets=tuple(sets), curves=curves, costs=tuple(costs),
        estimate=estimate_time(costs), robustness=tuple(robust.values()), ga=tuple(json.loads(g) for g in sorted(gas)),
        physics=tuple(json.loads(c) for c in sorted(physics)), synthetic=tuple(others), incomplete=tuple(incomplete))
