"""How much of a biped's fitness survives imperceptibly different starts.

The biped's gaits are chaotic. Under one deterministic start (the paper's protocol) the best of a
run is the luckiest of tens of thousands of trajectories, and leaning its start by 0.0001 rad can
halve its distance: the winner's curse. :func:`start_robustness` re-evaluates a genome from
starts leaned by each of a few tiny angles and reports what it keeps; ``landscape robustness``
does it for each run's final best, and the evolution report adds the median to its table.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from evolve.lineage import Lineage
from landscape.biped.simulate import StartPose
from landscape.biped.starts import start_poses
from landscape.errors import InputError
from landscape.evaluation import Evaluation
from landscape.problem import Problem

LEANS: tuple[float, ...] = (1e-4, -1e-4, 5e-4, -5e-4)
"""Default start leans, radians north: 0.006 and 0.03 degrees, each way (none of them a start that
a run with the default ``start_lean`` scores itself)."""


@dataclass(frozen=True)
class StartRobustness:
    """One genome's fitness from its logged start and from leaned starts.

    Attributes:
        store: The lineage store.
        run: Its run.
        individual: Its id.
        fitness: Its logged fitness, ul.
        steps: Its logged steps.
        leans: The start leans tried, radians.
        leaned_fitness: Fitness from each leaned start, ul.
        leaned_steps: Steps from each leaned start.
        leaned_walkers: How many of the leaned starts gave a real walker.
        median: Median of ``leaned_fitness``.
        kept: ``median / fitness`` (NaN unless the logged fitness is positive).
    """

    store: str
    run: int
    individual: int
    fitness: float
    steps: int
    leans: tuple[float, ...]
    leaned_fitness: tuple[float, ...]
    leaned_steps: tuple[int, ...]
    leaned_walkers: int
    median: float
    kept: float

    def to_dict(self) -> dict[str, Any]:
        """The fields as a JSON-ready dict (``kept`` is None when undefined)."""
        d = asdict(self)
        d["kept"] = None if np.isnan(self.kept) else self.kept
        return d


def leaned_evaluations(problem: Problem, genome: np.ndarray, leans: Sequence[float] = LEANS) -> list[Evaluation]:
    """Evaluates a genome from each leaned start (one start each, whatever ``config.starts``).

    Raises:
        ValueError: If the problem has no body to lean (its ``evaluate`` takes no ``start``).
    """
    if not hasattr(problem, "simulator"):
        raise InputError(f"{problem!r} has no start to lean; start robustness needs a biped problem")
    return [problem.evaluate(genome, start=StartPose(lean=float(lean))) for lean in leans]


def start_robustness(lineage: Lineage, individual: int, leans: Sequence[float] = LEANS) -> StartRobustness:
    """The start robustness of one logged individual, under its run's stored physics.

    Raises:
        InputError: If the individual's run is not a biped run, or a lean is one of the starts the
            run scores itself (``SimConfig.starts``), which would test the genome on its own data.
    """
    ind = lineage.individual(individual)
    if lineage.physics(ind.run) is None:
        raise InputError(f"run {ind.run} of {lineage.path} is not a biped run; start robustness needs a body to lean")
    problem = lineage.rebuild(ind.run)
    try:
        own = {p.lean for p in start_poses(problem.config) if p is not None}
        same = sorted(own.intersection(float(x) for x in leans))
        if same:
            raise InputError(f"lean {same[0]:g} rad is one of the starts run {ind.run} scores itself; "
                             "choose other --lean values")
        evs = leaned_evaluations(problem, ind.genome, leans)
    finally:
        if hasattr(problem, "simulator"):
            problem.simulator.close()
    max_steps = problem.config.max_steps
    fit = tuple(e.fitness for e in evs)
    median = float(np.median(fit))
    return StartRobustness(
        store=str(lineage.path), run=ind.run, individual=ind.id, fitness=ind.fitness, steps=ind.steps,
        leans=tuple(float(x) for x in leans), leaned_fitness=fit, leaned_steps=tuple(e.steps for e in evs),
        leaned_walkers=sum(e.gait is not None and e.gait.is_walk(e.steps, max_steps, e.fitness) for e in evs),
        median=median, kept=median / ind.fitness if ind.fitness > 0 else float("nan"))


def final_best_robustness(lineage: Lineage, leans: Sequence[float] = LEANS) -> list[StartRobustness]:
    """:func:`start_robustness` of the final best of every run with an evaluated generation."""
    runs = lineage.runs()
    return [start_robustness(lineage, lineage.best(int(r.run)).id, leans)
            for r in runs.itertuples() if r.generations_completed >= 0]


def format_robustness(rows: Sequence[StartRobustness]) -> str:
    """A table, one row per genome."""
    lines = [f"{'store':<24} {'run':>3} {'id':>7} {'fitness':>8} {'steps':>5}  {'leaned median':>13} "
             f"{'kept':>5}  {'leaned range':>17}  walkers"]
    for r in rows:
        kept = "" if np.isnan(r.kept) else f"{r.kept:.2f}"
        lines.append(f"{Path(r.store).name:<24} {r.run:>3} {r.individual:>7} {r.fitness:>8.2f} "
                     f"{r.steps:>5}  {r.median:>13.2f} {kept:>5}  "
                     f"[{min(r.leaned_fitness):7.2f}, {max(r.leaned_fitness):7.2f}]  "
                     f"{r.leaned_walkers}/{len(r.leans)}")
    return "\n".join(lines)
