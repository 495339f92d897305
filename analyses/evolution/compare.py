"""Comparing run sets from a lineage store: the final best of each run, medians, walkers, a test.

The paper's first claim is that set 2 (variable morphology) finds better gaits than set 1
(fixed). :func:`compare_runs` reads every run of a store and gives, per run set, each run's
final best individual with its halt and gait, whether it is a real walker (see
``GaitSummary.is_walk``), the median final best, the fall-only baseline, and a one-sided
Mann-Whitney U test of each later run set against the first. Runs of a problem other than the
biped are grouped by the problem's name, in place of a run set, and have no fall-only baseline.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
from scipy import stats

from analyses.output.groups import RunSetGroup, group_of
from analyses.output.tables import group_name, group_order, incomplete_text, runs_text
from evolve.lineage import Lineage
from landscape.biped.baseline import fall_baseline
from landscape.evaluation import GaitSummary
from landscape.registry import base_description, rebuild


@dataclass(frozen=True)
class RunBest:
    """The best individual of a run's last completed generation.

    Attributes:
        store: The store it is in.
        run: The run (numbered within its store).
        run_set: Its run set (for a problem other than the biped, the problem's name).
        seed: The experiment seed.
        status: ``running``, ``stopped`` or ``completed``.
        generations_completed: Its last committed generation.
        individual: The best individual's id.
        fitness: Its fitness, ul.
        steps: Its evaluation's steps.
        max_steps: The steps it was allowed.
        halt: Why its evaluation stopped.
        alternating_touchdowns: Touchdowns of the foot other than the last one down.
        steps_upright: Steps with the waist upright.
        walker: Whether it is a real walker: every step, upright throughout, stepping alternately,
            going north (``GaitSummary.is_walk``).
        walker_evaluations: Evaluations of the run, at any generation, that are real walkers.
        best_walker: The fittest of those, ul, or ``None`` (on an archive, the fittest of the walkers it kept).
    """

    store: str
    run: int
    run_set: int | str
    seed: int
    status: str
    generations_completed: int
    individual: int
    fitness: float
    steps: int
    max_steps: int
    halt: str
    alternating_touchdowns: int
    steps_upright: int
    walker: bool
    walker_evaluations: int
    best_walker: float | None


@dataclass(frozen=True)
class RunSetComparison:
    """One run set's runs.

    Attributes:
        run_set: The run set (or the problem's name).
        runs: Each run's final best, in run order.
        median_best: Median over runs of the final best fitness, ul.
        best: The best final fitness of any run, ul.
        walkers: Runs whose final best is a real walker.
        fall_baseline: The fall-only baseline of its body, ul (``None`` for a problem without one).
        mann_whitney_p: One-sided p that this set's final bests exceed the first set's (None
            for the first set, or with fewer than 2 runs in either).
    """

    run_set: int | str
    runs: tuple[RunBest, ...]
    median_best: float
    best: float
    walkers: int
    fall_baseline: float | None
    mann_whitney_p: float | None

    def to_dict(self) -> dict[str, Any]:
        """The fields as a JSON-ready dict."""
        return asdict(self)


def final_bests(lineage: Lineage) -> list[RunBest]:
    """The final best individual of every run of a store that has an evaluated generation."""
    out = []
    for row in lineage.runs().itertuples():
        if row.generations_completed < 0:
            continue
        physics = lineage.physics(row.run)
        best = lineage.best(row.run)
        max_steps = int(physics["max_steps"]) if physics is not None else best.steps
        gait = GaitSummary(**best.gait) if best.gait else None
        walks = lineage.real_walkers(row.run)
        # an archive keeps the count of the run's real walkers, not the walkers themselves
        counted = int(lineage.generation_stats(row.run)["real_walkers"].sum()) if lineage.is_archive else len(walks)
        out.append(RunBest(
            store=str(lineage.path), run=row.run, run_set=lineage.group(row.run), seed=row.seed, status=row.status,
            generations_completed=row.generations_completed, individual=best.id, fitness=best.fitness,
            steps=best.steps, max_steps=max_steps, halt=best.halt,
            alternating_touchdowns=-1 if gait is None else gait.alternating_touchdowns,
            steps_upright=-1 if gait is None else gait.steps_upright,
            walker=gait is not None and gait.is_walk(best.steps, max_steps, best.fitness),
            walker_evaluations=counted, best_walker=float(walks["fitness"].iloc[0]) if len(walks) else None))
    return out


def compare_runs(lineages: Sequence[Lineage]) -> list[RunSetComparison]:
    """Per run set (in number order) of one or more stores: final bests and the test against the first set."""
    bests, problems = [], {}
    for lin in lineages:
        for b in final_bests(lin):
            bests.append(b)
            problems.setdefault(b.run_set, (lin, b.run))
    sets = sorted({b.run_set for b in bests}, key=group_order)
    first = [b.fitness for b in bests if b.run_set == sets[0]] if sets else []
    out = []
    for s in sets:
        runs = tuple(b for b in bests if b.run_set == s)
        values = [b.fitness for b in runs]
        p = None
        if s != sets[0] and len(values) >= 2 and len(first) >= 2:
            p = float(stats.mannwhitneyu(values, first, alternative="greater").pvalue)
        lin, run = problems[s]
        biped = isinstance(group_of(s), RunSetGroup)
        baseline = fall_baseline(rebuild(base_description(lin.problem(run)))).fitness if biped else None
        out.append(RunSetComparison(run_set=s, runs=runs, median_best=float(np.median(values)), best=max(values),
                                    walkers=sum(b.walker for b in runs), fall_baseline=baseline,
                                    mann_whitney_p=p))
    return out


def format_comparison(sets: list[RunSetComparison]) -> str:
    """The comparison as text: a table of runs per run set, then the medians and the test."""
    lines = []
    for c in sets:
        base = "" if c.fall_baseline is None else f", fall-only baseline {c.fall_baseline:.2f} ul"
        lines.append(f"{group_name(c.run_set)}: {runs_text(len(c.runs))}{base}")
        lines.append(f"  {'run':>4} {'gens':>5} {'best id':>8} {'fitness':>8} {'steps':>6} {'halt':<16} "
                     f"{'alt':>4} {'upright':>7}  walker")
        for b in c.runs:
            lines.append(f"  {b.run:>4} {b.generations_completed:>5} {b.individual:>8} {b.fitness:>8.2f} "
                         f"{b.steps:>6} {b.halt:<16} {b.alternating_touchdowns:>4} {b.steps_upright:>7}  "
                         f"{'yes' if b.walker else 'no'}")
        test = "" if c.mann_whitney_p is None else (
            f"; above {group_name(sets[0].run_set)}: one-sided Mann-Whitney p = {c.mann_whitney_p:.3g}")
        evaluations = sum(b.walker_evaluations for b in c.runs)
        lines.append(f"  median final best {c.median_best:.2f} ul, best {c.best:.2f} ul, "
                     f"walkers {c.walkers}/{len(c.runs)} (real-walker evaluations {evaluations}){test}")
    for b in (b for c in sets for b in c.runs if b.status != "completed"):
        lines.append("note: " + incomplete_text(b.store, b.run, b.status, b.generations_completed))
    return "\n".join(lines)
