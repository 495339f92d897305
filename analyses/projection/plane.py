"""Fitness on a plane through genomes: the measured version of the paper's Fig. 6.

A plane is fixed by two genomes A and B and either a third genome C or a direction (a
morphological axis, say): its first axis runs from A to B, its second is the part of C - A (or of
the direction) orthogonal to it (Gram-Schmidt), both of unit length in gene units. A and B lie at
``(0, 0)`` and ``(|B - A|, 0)``. Fitness is sampled on a grid of the plane; grid points outside
the genome box [-1, 1]^n are not genomes of the problem, so they are left unevaluated (NaN)
rather than clipped back into the box, which would bend the plane.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from evolve.evaluator import Evaluator
from landscape.errors import InputError
from landscape.genome import GENE_HIGH, GENE_LOW


@dataclass(frozen=True)
class Plane:
    """A plane through genome space.

    Attributes:
        origin: Genome A, at ``(0, 0)``.
        u: Unit vector from A toward B.
        v: Unit vector of the plane orthogonal to ``u``.
        length: ``|B - A|``, in gene units: B is at ``(length, 0)``.
    """

    origin: np.ndarray
    u: np.ndarray
    v: np.ndarray
    length: float

    def genome(self, x: float, y: float) -> np.ndarray:
        """The genome at plane coordinates ``(x, y)`` (gene units along ``u`` and ``v``)."""
        return self.origin + x * self.u + y * self.v

    def coordinates(self, genomes: np.ndarray) -> np.ndarray:
        """Where genomes fall on the plane (their orthogonal projection), shape ``(n, 2)``."""
        d = np.atleast_2d(np.asarray(genomes, dtype=float)) - self.origin
        return np.column_stack([d @ self.u, d @ self.v])

    def off_plane(self, genomes: np.ndarray) -> np.ndarray:
        """Each genome's distance from the plane, gene units (0 for A, B and C)."""
        d = np.atleast_2d(np.asarray(genomes, dtype=float)) - self.origin
        xy = self.coordinates(genomes)
        return np.linalg.norm(d - np.outer(xy[:, 0], self.u) - np.outer(xy[:, 1], self.v), axis=1)


def _plane(a: np.ndarray, b: np.ndarray, w: np.ndarray, what: str) -> Plane:
    a, b, w = (np.asarray(x, dtype=float) for x in (a, b, w))
    if not (a.shape == b.shape == w.shape and a.ndim == 1):
        raise InputError(f"the genomes and {what} of a plane must have the same length")
    length = float(np.linalg.norm(b - a))
    if length == 0.0:
        raise InputError("A and B are the same genome: they do not fix a plane's first axis")
    u = (b - a) / length
    rest = w - (w @ u) * u
    if np.linalg.norm(rest) <= 1e-9 * max(1.0, float(np.linalg.norm(w))):
        raise InputError(f"{what} lies on the line through A and B (collinear): it does not fix a plane")
    return Plane(origin=a, u=u, v=rest / np.linalg.norm(rest), length=length)


def plane_through(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> Plane:
    """The plane through three genomes.

    Raises:
        InputError: If A equals B, C lies on their line, or the lengths differ.
    """
    a, c = np.asarray(a, dtype=float), np.asarray(c, dtype=float)
    if a.shape != c.shape:
        raise InputError("the genomes and the third genome of a plane must have the same length")
    return _plane(a, b, c - a, "the third genome")


def plane_along(a: np.ndarray, b: np.ndarray, direction: np.ndarray) -> Plane:
    """The plane through A and B that contains ``direction`` (a morphological axis, say).

    Raises:
        InputError: If A equals B, the direction is parallel to B - A (or zero), or the lengths differ.
    """
    return _plane(a, b, direction, "the direction")


def axis(length: int, locus: int) -> np.ndarray:
    """The unit direction of one locus (a morphological axis, for :func:`plane_along`)."""
    if not 0 <= locus < length:
        raise InputError(f"locus {locus} of a genome of {length}")
    e = np.zeros(length)
    e[locus] = 1.0
    return e


@dataclass(frozen=True)
class PlaneSample:
    """Fitness on a grid of a plane.

    Attributes:
        plane: The plane.
        xs: Grid coordinates along ``u``.
        ys: Grid coordinates along ``v``.
        fitness: ``fitness[j, i]`` at ``(xs[i], ys[j])``; NaN outside the genome box.
        evaluations: Grid points evaluated (inside the box).
    """

    plane: Plane
    xs: np.ndarray
    ys: np.ndarray
    fitness: np.ndarray
    evaluations: int


def sample_plane(evaluator: Evaluator, plane: Plane, xs: Sequence[float], ys: Sequence[float]) -> PlaneSample:
    """Evaluates the grid ``xs x ys`` of the plane in one batch (cached, on the evaluator's executor).

    Raises:
        InputError: On an empty grid, or a plane whose genomes are not the problem's length.
    """
    xs, ys = np.asarray(xs, dtype=float), np.asarray(ys, dtype=float)
    if xs.size == 0 or ys.size == 0:
        raise InputError("an empty grid: give at least one point along each axis")
    if plane.origin.size != len(evaluator.problem.layout):
        raise InputError(f"a plane of genomes of {plane.origin.size} genes for a problem of "
                         f"{len(evaluator.problem.layout)}")
    gx, gy = np.meshgrid(xs, ys)
    genomes = plane.origin + gx.reshape(-1, 1) * plane.u + gy.reshape(-1, 1) * plane.v
    inside = np.all((genomes >= GENE_LOW) & (genomes <= GENE_HIGH), axis=1)
    fitness = np.full(len(genomes), np.nan)
    if inside.any():
        fitness[inside] = [e.fitness for e in evaluator.evaluate(list(genomes[inside]))]
    return PlaneSample(plane, xs, ys, fitness.reshape(len(ys), len(xs)), int(inside.sum()))


def grid_for(plane: Plane, points: int, *, margin: float = 0.25,
             height: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """A grid of square cells, ``points`` points along ``u``, around A and B.

    Along ``u`` it runs from ``-margin`` to ``1 + margin`` times ``|B - A|``; along ``v``, over
    ``+-height`` (by default half of that span).

    Raises:
        InputError: On fewer than 2 points.
    """
    n_x, n_y = grid_shape(plane, points, margin=margin, height=height)
    span = (1 + 2 * margin) * plane.length
    xs = np.linspace(-margin * plane.length, (1 + margin) * plane.length, n_x)
    h = 0.5 * span if height is None else height
    return xs, np.linspace(-h, h, n_y)


def grid_shape(plane: Plane, points: int, *, margin: float = 0.25, height: float | None = None) -> tuple[int, int]:
    """The points along ``u`` and across of :func:`grid_for`'s grid, before any is made (to bound it first).

    Raises:
        InputError: On fewer than 2 points.
    """
    if points < 2:
        raise InputError(f"a grid of {points} points a side: expected at least 2")
    span = (1 + 2 * margin) * plane.length
    h = 0.5 * span if height is None else height
    return points, max(2, round(2 * h / span * (points - 1)) + 1)
