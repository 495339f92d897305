"""The follow search's march: from its start along the ridge to each end, body and controller corrected.

:class:`Follow` is the frozen path with a body and a controller offset at each share of its length;
:func:`march` walks it from the start to one end by a predictor-corrector continuation, and
:func:`steady` scores a body by its neighbourhood on a chaotic fitness. The reasons are in
:mod:`analyses.bypass.follow`.
"""

from __future__ import annotations

import numpy as np

from analyses.bypass.body_curve import _Curve
from analyses.bypass.body_line import along_line
from analyses.bypass.follow_settings import FollowSettings
from analyses.bypass.maximise import maximise
from analyses.bypass.path import Path, points_on, segment_points
from evolve.evaluator import Evaluator
from landscape.genome import GENE_HIGH, GENE_LOW


class Follow(_Curve):
    """The frozen path with a body and a controller offset at each share of its length."""

    def __init__(self, evaluator: Evaluator, base: Path, budget: int, s: FollowSettings) -> None:
        super().__init__(evaluator, base, budget)
        self.s = s
        self.ctrl = evaluator.problem.layout.control_loci

    def point(self, t: float, body: np.ndarray, offset: np.ndarray) -> np.ndarray:
        """The genome at share ``t`` with this body and the controller moved by ``offset``, in the box."""
        g = self.at(t, body)
        g[self.ctrl] += offset
        return np.clip(g, GENE_LOW, GENE_HIGH)

    def bodies_at(self, t: float, offset: np.ndarray):
        """The fitness of bodies at share ``t`` with the controller moved by ``offset`` (for CMA-ES)."""
        return lambda xs: self.fit([self.point(t, x, offset) for x in xs])

    def tangent(self, t: float) -> np.ndarray:
        """The path's direction over the control loci at share ``t`` (unit, or zero)."""
        i = int(np.clip(np.searchsorted(self.share, t, side="right") - 1, 0, len(self.share) - 2))
        d = (self.pivots[i + 1] - self.pivots[i])[self.ctrl]
        n = float(np.sqrt(np.sum(d * d)))
        return d / n if n > 0 else d

    def correct(self, t: float, body: np.ndarray, offset: np.ndarray, value: float) -> tuple[np.ndarray, float]:
        """One controller correction: the gradient across the path over the control loci, and a line search."""
        s = self.s
        if self.left() < self.ctrl.size + 6:
            return offset, value
        g0 = self.point(t, body, offset)
        probes, signs = [], []
        for i in self.ctrl:
            g = g0.copy()
            sign = 1.0 if g[i] + s.probe <= GENE_HIGH else -1.0
            g[i] += sign * s.probe
            probes.append(g)
            signs.append(sign)
        grad = (self.fit(probes) - value) / (np.array(signs) * s.probe)
        tau = self.tangent(t)
        grad = grad - float(np.sum(grad * tau)) * tau  # across the path: along it is the march's business
        norm = float(np.sqrt(np.sum(grad * grad)))
        if norm == 0:
            return offset, value
        step, best, where = s.line, value, offset
        for _ in range(6):
            trial = offset + step * grad / norm
            (f,) = self.fit([self.point(t, body, trial)])
            if f <= best:
                break
            best, where, step = float(f), trial, 2 * step
        return where, best


def steady(c: Follow, t: float, body: np.ndarray, value: float, copies: int, rng: np.random.Generator,
            offset: np.ndarray | None = None) -> float:
    """The mean of a body's value and of ``copies`` bodies 1e-4 from it: on a chaotic fitness, its neighbourhood.

    The highest of a thousand draws of a chaotic fitness is mostly the noise's highest; each copy
    draws the noise afresh (any change of a gene does), so the mean tells a ridge from a lucky draw.
    """
    if copies == 0:
        return value
    near = [np.clip(body + rng.normal(0.0, 1e-4, body.size), GENE_LOW, GENE_HIGH) for _ in range(copies)]
    fit = c.bodies(t) if offset is None else c.bodies_at(t, offset)
    return float(np.mean([value, *np.asarray(fit(np.array(near))).tolist()]))


def march(c: Follow, rng: np.random.Generator, t: float, body: np.ndarray, offset: np.ndarray, value: float,
           end: float, slack: float, spacing: float | None, noise: float = 0.0, tolerance: float = 0.0,
           ) -> tuple[tuple[list[np.ndarray], list[np.ndarray], list[float]], int, int]:
    """Pivots, profile points and fitness from the start (excluded) to the end (included); steps tried and kept.

    With ``noise`` above 0 (a jitter that would set the floor), a step is judged by the mean of its
    new segment's points against the lowest mean kept so far, less half the tolerance and 2.5 standard
    errors of that mean: on a fitness whose tiny steps move it by half a ridge's height, one point
    cannot tell the ridge from the gulf, and the mean of several can.
    """
    s = c.s
    sign = 1.0 if end > t else -1.0
    end_genome = c.pivots[-1] if end == 1.0 else c.pivots[0]
    (f_end,) = c.fit([end_genome])
    level = value
    level_mean = value  # the lowest mean of a kept segment (the noisy rule's level)
    pivots: list[np.ndarray] = []
    points: list[np.ndarray] = []
    fitness: list[float] = []
    step, previous, steps, kept = s.step, None, 0, 0
    here = c.point(t, body, offset)
    sigma = s.local_step / np.sqrt(c.morph.size)
    local = s.local_budget * c.morph.size
    # the end-dip line: by neighbourhood means on a chaotic fitness, by one value a body on a smooth one
    on_line = (noise > 0 or s.along_smooth) and s.along > 0 and c.morph.size >= s.along_loci
    copies = s.copies if noise > 0 else 0
    dip_body, end_body = np.array(body, dtype=float), np.array(end_genome[c.morph], dtype=float)
    cost = (s.along * (copies + 1) if on_line else local) + s.density
    gradient = c.ctrl.size + 8
    allowed = int(s.correction_share * c.left() / gradient)  # corrections this half may pay for
    futile = 0  # corrections in a row that did not save their step
    while t != end:
        steps += 1
        broke = c.left() < cost + s.density + 1
        t_new = end if broke or abs(end - t) <= step else t + sign * step
        floor = min(level, f_end) - slack
        if t_new == end:
            b_new, o_new, f_new, there = end_genome[c.morph], np.zeros_like(offset), f_end, end_genome
        else:
            share = 0.0 if previous is None else (t_new - t) / (t - previous[0])
            guess = body if previous is None else body + (body - previous[1]) * share
            o_guess = offset if previous is None else offset + (offset - previous[2]) * share
            o_new = o_guess
            guess = np.clip(guess, GENE_LOW, GENE_HIGH)
            bodies = c.bodies_at(t_new, o_guess)
            if on_line:
                f_new, b_new, _ = along_line(bodies, guess, dip_body, end_body, points=s.along, step=s.along_step,
                                             copies=copies, rng=rng)
            else:
                f_new, b_new, _ = maximise(bodies, guess, sigma, local, rng, popsize=6)
            if noise > 0:  # CMA-ES's best is the highest of many draws of the noise: kept if its neighbourhood beats
                (f_guess,) = c.fit([c.point(t_new, guess, o_guess)])  # the prediction's
                if steady(c, t_new, guess, float(f_guess), copies, rng, o_guess) >= steady(
                        c, t_new, b_new, float(f_new), copies, rng, o_guess):
                    f_new, b_new = float(f_guess), guess
            if f_new < floor and allowed > 0 and futile < s.futile and c.left() > gradient + cost + s.density:
                o_new, f_new = c.correct(t_new, b_new, o_guess, f_new)  # the crest may have left the controller
                allowed -= 1
                futile = 0 if f_new >= floor else futile + 1
            there = c.point(t_new, b_new, o_new)
        between = segment_points(here, there, points_on(here, there, s.density, spacing))
        keep = step <= s.step_min or broke
        f_between = np.empty(0)
        if noise > 0:
            f_between = c.fit(list(between))
            values = [*f_between.tolist(), float(f_new)]
            mean = float(np.mean(values))
            keep = keep or mean >= min(level_mean, f_end) - tolerance / 2 - 2.5 * noise / np.sqrt(len(values))
        elif f_new >= floor or keep:
            f_between = c.fit(list(between))
            keep = keep or min(float(f_between.min()), f_new) >= floor
        if keep:
            if noise > 0:
                level_mean = min(level_mean, mean)
            level = min(level, float(f_between.min()), float(f_new))
            kept += 1
            previous = (t, body, offset)
            points += [*list(between), there]
            fitness += [*f_between.tolist(), float(f_new)]
            pivots.append(there)
            t, body, offset, here = t_new, b_new, o_new, there
            step = min(step * 1.5, s.step_max)
        else:
            step /= 2
    return (pivots, points, fitness), steps, kept
