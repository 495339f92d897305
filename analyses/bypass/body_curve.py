"""The free path as a curve of the body along a frozen path: a low-dimensional search (issue 20).

The paper's mechanism is a ridge that opens when the body moves: the controller goes from A to B
much as it would with the body fixed, while the few body loci depart and come back. So rather than
searching all 63 loci at once (the random steps of :mod:`analyses.bypass.path`, blind in 60+
dimensions), this search keeps the controller of a frozen path and looks for the body along it,
which is a search in the body's few dimensions at each point of the way:

1. **Seed, at the dip.** Where the frozen path is lowest (its profile's minimum, at a share
   ``t*`` of its length), the body that lifts that point most is sought among bodies that move
   one locus over its whole range, the others held (``axis`` a locus: the GA's mutation replaces
   one locus at a time, so the ridges evolution can take open along few loci; in 8 body loci a
   space-filling sample alone almost never holds 7 loci near where they were), a scrambled Sobol
   sample of the body's box (``sobol`` points: a ridge can be anywhere in it, and a space-filling
   sample finds a narrow one where one Gaussian would not), and CMA-ES
   (:mod:`analyses.bypass.maximise`) from the best. If
   no body lifts the dip by more than the tolerance, the body cannot help here, and the frozen
   path is returned as it is (a frozen path is a free path).
2. **March, from the dip to each end** (numerical continuation): step the share ``t`` towards
   the end, find the body at the new point by a short CMA-ES run (``local_budget`` evaluations a
   body locus) started from the previous body
   (extrapolated), and check the new segment at ``density`` points (more on a long one, at most
   ``spacing`` apart). A step whose point or segment falls below the lower of this half's lowest
   point so far and the end's fitness, by more than half the tolerance, is retried with half the
   step (at ``step_min`` it is kept, dip and all); a good one lets the next step grow by half. The
   last step lands on the end's own body, so the path joins A and B.

Every evaluation goes through the :class:`evolve.Evaluator`, in a fixed order, and every random
draw comes from one generator seeded by ``seed`` (CMA-ES is given its normal draws; it never
touches numpy's global state), so a search is the same bits for its seed on any executor. When the
budget runs out mid-march, the rest of the way is the straight segment to the end.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy.stats import qmc

from analyses.bypass.maximise import maximise
from analyses.bypass.path import Path, points_on, segment_points
from evolve.evaluator import Evaluator
from landscape.errors import InputError
from landscape.genome import GENE_HIGH, GENE_LOW


@dataclass(frozen=True)
class CurveSettings:
    """How the body's curve is searched for.

    Attributes:
        axis: Bodies at the dip that move one locus over its range, per locus (at most a third of
            the seed's budget in all).
        sobol: Further bodies at the dip, from the whole box (a power of 2; at most half of what the
            seed's budget leaves).
        seed_budget: Evaluations at the dip, the Sobol sample's included (at most a third of the
            search's budget).
        seed_sigma: CMA-ES's first step at the dip, as a share of a locus's range.
        local_budget: Evaluations of each march step's CMA-ES run, per body locus (a ridge in 8
            body loci needs more than one in 3 to be followed).
        local_step: The length of its first step over all body loci, gene units (so that more body
            loci do not make it leave a narrow ridge at once).
        step: First march step, as a share of the path's length.
        step_max: Largest march step.
        step_min: Smallest march step; a segment still dipping there is kept.
        density: Points checked on each new segment.
    """

    axis: int = 16
    sobol: int = 128
    seed_budget: int = 300
    seed_sigma: float = 0.1
    local_budget: int = 10
    local_step: float = 0.17
    step: float = 0.05
    step_max: float = 0.1
    step_min: float = 1 / 256
    density: int = 3

    def __post_init__(self) -> None:
        if self.sobol < 2 or self.sobol & (self.sobol - 1) or self.seed_budget < self.sobol:
            raise InputError(f"sobol {self.sobol}, seed_budget {self.seed_budget}: expected a power of 2 of at least 2 "
                             "Sobol points, within the seed's budget")
        steps = 0 < self.step_min <= self.step <= self.step_max <= 1
        if self.axis < 0 or min(self.local_budget, self.density) < 1 or not steps:
            raise InputError("axis 0 or more, local_budget and density at least 1, and 0 < step_min <= step <= "
                             "step_max <= 1")
        if not (0 < self.seed_sigma <= 1 and 0 < self.local_step <= 2):
            raise InputError(f"CMA-ES steps {self.seed_sigma}, {self.local_step}: expected a share in (0, 1] and a "
                             "length in (0, 2]")


class _Curve:
    """The frozen path as a function of the share of its length, and the budget's bookkeeping."""

    def __init__(self, evaluator: Evaluator, base: Path, budget: int) -> None:
        self.ev, self.budget, self.used = evaluator, budget, 0
        self.morph = evaluator.problem.layout.morphology_loci
        self.pivots = base.pivots
        arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(base.pivots, axis=0), axis=1))])
        self.share, self.length = arc / arc[-1], float(arc[-1])

    def left(self) -> int:
        return self.budget - self.used

    def fit(self, genomes: list[np.ndarray]) -> np.ndarray:
        self.used += len(genomes)
        return np.array([e.fitness for e in self.ev.evaluate(genomes)]) if genomes else np.empty(0)

    def at(self, t: float, body: np.ndarray | None = None) -> np.ndarray:
        """The frozen path's genome at share ``t`` of its length, with the body replaced if given."""
        i = int(np.clip(np.searchsorted(self.share, t, side="right") - 1, 0, len(self.share) - 2))
        u = (t - self.share[i]) / (self.share[i + 1] - self.share[i])
        g = self.pivots[i] + u * (self.pivots[i + 1] - self.pivots[i])
        if body is not None:
            g = g.copy()
            g[self.morph] = body
        return np.clip(g, GENE_LOW, GENE_HIGH)

    def bodies(self, t: float) -> Callable[[np.ndarray], np.ndarray]:
        return lambda xs: self.fit([self.at(t, x) for x in xs])


def _axis_sample(body: np.ndarray, per_locus: int, rng: np.random.Generator) -> list[np.ndarray]:
    """``per_locus`` bodies for each locus: that locus over its range (a shifted grid), the others as they are."""
    out = []
    for j in range(body.size):
        values = GENE_LOW + (GENE_HIGH - GENE_LOW) * (np.arange(per_locus) + rng.random()) / per_locus
        block = np.repeat(body[None, :], per_locus, axis=0)
        block[:, j] = values
        out.append(block)
    return out


def body_curve(evaluator: Evaluator, base: Path, *, tolerance: float, budget: int,
               settings: CurveSettings | None = None, seed: int = 0, spacing: float | None = None) -> Path:
    """The best free path found by moving the body along a frozen path's controller.

    Args:
        evaluator: Evaluates genomes of the full problem.
        base: The frozen path whose controller is kept, with its profile (its lowest point is
            where the body is sought first).
        tolerance: How much the body must lift the dip to be followed, and half of it is how far
            a new segment may dip below its ends.
        budget: Evaluations at most (the seed's and the march's).
        settings: The search's settings.
        seed: Seed of the Sobol sample and of CMA-ES.
        spacing: The farthest apart two checked points of a new segment may be, gene units (a
            long segment gets more than ``density``); ``None``: ``density`` whatever its length.

    Returns:
        The free path (``space="free"``), or ``base`` itself (as a free path) when the body does
        not lift the dip.
    """
    s = settings or CurveSettings()
    rng = np.random.default_rng(seed)
    c = _Curve(evaluator, base, budget)
    arc = base.arc_length()
    dip = int(np.argmin(base.fitness))
    t_dip = float(arc[dip] / arc[-1])
    seed_budget = min(s.seed_budget, budget // 3)  # a small budget keeps two thirds for the march
    axis = min(s.axis, seed_budget // (3 * max(c.morph.size, 1)))
    sobol = min(s.sobol, 1 << max(int(np.log2(max(seed_budget - c.morph.size * axis, 1))) - 1, 0))
    if not 0 < t_dip < 1 or c.morph.size == 0 or sobol < 2:
        return Path("free", base.pivots, base.points, base.fitness, 0, 0, 0)
    here = c.at(t_dip)[c.morph]
    xs = np.vstack([*_axis_sample(here, axis, rng),
                    GENE_LOW + (GENE_HIGH - GENE_LOW) * qmc.Sobol(c.morph.size, scramble=True, seed=rng).random(sobol)])
    values = c.bodies(t_dip)(xs)
    k = int(np.argmax(values))
    best, body, _ = maximise(c.bodies(t_dip), xs[k], s.seed_sigma * (GENE_HIGH - GENE_LOW), seed_budget - len(xs),
                             rng)
    if values[k] >= best:
        best, body = float(values[k]), xs[k]
    if best <= float(base.fitness[dip]) + tolerance:
        return Path("free", base.pivots, base.points, base.fitness, c.used, 1, 0)
    halves, steps, kept = [], 0, 0
    for end in (0.0, 1.0):
        pivots, points, fitness, n, k_ = _march(c, s, rng, t_dip, body, best, end, tolerance, spacing)
        halves.append((pivots, points, fitness))
        steps, kept = steps + n, kept + k_
    (p0, q0, f0), (p1, q1, f1) = halves
    start = c.at(t_dip, body)
    pivots = [*p0[::-1], start, *p1]
    points = [*q0[::-1], start, *q1]
    fitness = [*f0[::-1], best, *f1]
    return Path("free", np.array(pivots), np.array(points), np.array(fitness), c.used, steps, kept)


def _march(c: _Curve, s: CurveSettings, rng: np.random.Generator, t: float, body: np.ndarray, value: float,
           end: float, tolerance: float, spacing: float | None,
           ) -> tuple[list[np.ndarray], list[np.ndarray], list[float], int, int]:
    """Pivots, profile points and fitness from the dip (excluded) to the end (included), in that order."""
    sign = 1.0 if end > t else -1.0
    end_genome = c.pivots[-1] if end == 1.0 else c.pivots[0]
    (f_end,) = c.fit([end_genome])
    level = value  # the lowest point of this half so far: a new step may not fall below it (or the end's)
    pivots: list[np.ndarray] = []
    points: list[np.ndarray] = []
    fitness: list[float] = []
    step, previous, steps, kept = s.step, None, 0, 0
    here = c.at(t, body)
    sigma = s.local_step / np.sqrt(c.morph.size)  # the first step's length, spread over the body loci
    local = s.local_budget * c.morph.size
    cost = local + s.density
    while t != end:
        steps += 1
        broke = c.left() < cost + s.density + 1  # out of budget: straight to the end
        t_new = end if broke or abs(end - t) <= step else t + sign * step
        if t_new == end:
            b_new, f_new, there = end_genome[c.morph], f_end, end_genome
        else:
            guess = body if previous is None else body + (body - previous[1]) * (t_new - t) / (t - previous[0])
            f_new, b_new, _ = maximise(c.bodies(t_new), np.clip(guess, GENE_LOW, GENE_HIGH), sigma, local, rng,
                                       popsize=6)
            there = c.at(t_new, b_new)
        floor = min(level, f_end) - tolerance / 2
        between = segment_points(here, there, points_on(here, there, s.density, spacing))
        keep = step <= s.step_min or broke
        f_between = np.empty(0)
        if f_new >= floor or keep:  # a point already too low needs no segment to be refused
            f_between = c.fit(list(between))
            keep = keep or min(float(f_between.min()), f_new) >= floor
        if keep:
            level = min(level, float(f_between.min()), float(f_new))
            kept += 1
            previous = (t, body)
            points += [*list(between), there]
            fitness += [*f_between.tolist(), float(f_new)]
            pivots.append(there)
            t, body, value, here = t_new, b_new, float(f_new), there
            step = min(step * 1.5, s.step_max)
        else:
            step /= 2
    return pivots, points, fitness, steps, kept
