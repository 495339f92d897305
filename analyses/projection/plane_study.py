"""Fitness on a plane through stored genomes as one study: settings, its own plan, its run, a writer.

``landscape project --plane`` is these steps and nothing else:

    study = PlaneStudy.of(problem, individuals, axis=None, settings=PlaneSettings(grid=31))
    plan = study.plan(Where())
    result = study.run(Where())
    summary = write_plane(result, folder)
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from analyses.budget.plan import Part, Plan, make_plan
from analyses.output.report_folder import ReportFolder
from analyses.projection.plane import (
    Plane,
    PlaneSample,
    axis,
    grid_for,
    grid_shape,
    plane_along,
    plane_through,
    sample_plane,
)
from evolve.executors import Where
from evolve.lineage import Individual
from landscape.errors import InputError
from landscape.problem import Problem, Simulated


@dataclass(frozen=True)
class PlaneSettings:
    """What a plane study samples; ``landscape project``'s flags take their defaults from these fields.

    Attributes:
        grid: Grid points from A's side to B's.
        height: Half the grid's extent across, gene units (``None``: square cells over half the length).
        budget: Refuse a grid of more points than this (``None``: no bound).
    """

    grid: int = 41
    height: float | None = None
    budget: int | None = None

    def __post_init__(self) -> None:
        if self.grid < 2:
            raise InputError(f"--grid {self.grid}: expected at least 2 points a side")
        if self.budget is not None and self.budget < 1:
            raise InputError(f"--budget {self.budget}: expected at least 1 evaluation")


@dataclass(frozen=True)
class PlaneResult:
    """The plane's fitness on its grid, with what it cost."""

    study: PlaneStudy
    sample: PlaneSample
    simulated: int
    minutes: float


@dataclass(frozen=True)
class PlaneStudy:
    """The plane through three stored genomes, or two and a locus's axis, on a grid.

    Attributes:
        problem: The problem (smoothed already, if it is to be).
        individuals: The plane's individuals, A, B (and C).
        plane: The plane.
        axis: The locus of the second direction (``None`` through three genomes).
        v_label: The second direction, in words, for the figure.
        settings: The grid.
    """

    problem: Problem
    individuals: tuple[Individual, ...]
    plane: Plane
    axis: str | None
    v_label: str
    settings: PlaneSettings

    @classmethod
    def of(cls, problem: Problem, individuals: Sequence[Individual], axis_name: str | None,
           settings: PlaneSettings) -> PlaneStudy:
        """The plane through three individuals, or through two along ``axis_name`` (a locus name or index).

        Raises:
            InputError: If ``axis_name`` is not a locus of the problem, or the grid is over the budget.
        """
        inds = tuple(individuals)
        names = [locus.name for locus in problem.layout.loci]
        if len(inds) == 3:
            plane = plane_through(*(i.genome for i in inds))
            v_label = "toward C, orthogonal to B - A (gene units)"
        else:
            locus = names.index(axis_name) if axis_name in names else None
            if locus is None:
                try:
                    locus = int(str(axis_name))
                except ValueError:
                    locus = -1
            if not 0 <= locus < len(names):
                raise InputError(f"--axis {axis_name!r}: not a locus of {problem.name} (e.g. {names[0]}, or an index "
                                 f"0-{len(names) - 1})")
            plane = plane_along(inds[0].genome, inds[1].genome, axis(len(names), locus))
            v_label = f"along {names[locus]} (gene units)"
        study = cls(problem, inds, plane, axis_name, v_label, settings)
        points = study.points()
        if settings.budget is not None and points > settings.budget:
            xs, ys = study.grid()
            raise InputError(f"a grid of {len(xs)} x {len(ys)} = {points} points is over --budget {settings.budget} "
                             "evaluations; pass a smaller --grid or a larger --budget")
        return study

    def memory(self) -> tuple[str, float]:
        """What the grid's results hold, in words and bytes (refused before any work when too much)."""
        n_x, n_y = grid_shape(self.plane, self.settings.grid, height=self.settings.height)
        return f"a grid of {n_x} x {n_y} points", n_x * n_y * (len(self.problem.layout) + 4) * 8 * 2

    def grid(self) -> tuple[np.ndarray, np.ndarray]:
        """The grid's coordinates along each direction."""
        return grid_for(self.plane, self.settings.grid, height=self.settings.height)

    def points(self) -> int:
        """The grid's points (an upper bound on the evaluations: points off the gene box are not evaluated)."""
        xs, ys = self.grid()
        return len(xs) * len(ys)

    def plan(self, where: Where) -> Plan:
        """Its evaluations, at most the grid's points, timed on the plane's genomes."""
        part = Part(self.problem, self.points(), [i.genome for i in self.individuals])
        return make_plan("project", [part], where, bound="at most", timed_on="the plane's stored genomes")

    def run(self, where: Where, *, cache: str | None = None,
            progress: Callable[[int], None] | None = None) -> PlaneResult:
        """Fitness at every grid point in the gene box, through one cache (a file a rerun reads)."""
        from evolve.evaluator import Evaluator

        xs, ys = self.grid()
        started = time.perf_counter()
        with Evaluator(self.problem, cache or ":memory:", where=where, progress=progress) as ev:
            sample = sample_plane(ev, self.plane, xs, ys)
            simulated = ev.simulated
        return PlaneResult(self, sample, simulated, (time.perf_counter() - started) / 60)


def write_plane(result: PlaneResult, folder: ReportFolder) -> dict[str, Any]:
    """``plane.png`` and ``plane.csv`` into the folder; returns the summary (``summary.json``'s)."""
    from analyses.projection.figure import plot_plane

    study, sample = result.study, result.sample
    labels = {f"{'ABC'[k]} (id {ind.id}, {ind.fitness:.3g})": ind.genome for k, ind in enumerate(study.individuals)}
    plot_plane(sample, folder.file("plane.png"), points=labels, v_label=study.v_label,
               fitness_label="fitness (ul)" if isinstance(study.problem, Simulated) else "fitness",
               title=f"{study.problem.name}: fitness on the plane ({sample.evaluations} evaluations, "
                     f"{result.minutes:.1f} min)")
    xs, ys = study.grid()
    gx, gy = np.meshgrid(xs, ys)
    folder.write_csv("plane.csv", ["x", "y", "fitness"],
                     [[float(x), float(y), None if not np.isfinite(f) else float(f)]
                      for x, y, f in zip(gx.ravel(), gy.ravel(), sample.fitness.ravel(), strict=True)])
    return {"kind": "plane", "problem": study.problem.name, "individuals": [i.id for i in study.individuals],
            "axis": study.axis, "grid": [len(xs), len(ys)], "evaluations": sample.evaluations,
            "simulated": result.simulated, "minutes": result.minutes, "length_ab": study.plane.length,
            "fitness_max": float(np.nanmax(sample.fitness)) if sample.evaluations else None}
