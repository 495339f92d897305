"""The free path that follows the ridge the body opens, moving the controller too (issue 29).

Issue 20's body curve (:mod:`analyses.bypass.body_curve`) keeps the frozen path's controller and
searches only the body along it. A ridge whose crest bends away from that controller is then lost
where the bend exceeds a ridge width or two, and a narrow ridge is lost in the march. This search
is the same continuation, a predictor-corrector march from the dip to each end, with two changes:

1. **The controller is corrected.** Each point of the march is the frozen path's genome at a share
   ``t`` of its length, with its body replaced and an *offset* added to its control loci. The
   offset is predicted by extrapolating the last two points (a crest bends smoothly), and when a
   point falls below the march's floor after the body's CMA-ES, the controller is corrected: a
   forward-difference gradient over the control loci (one evaluation a locus, ``probe`` gene units),
   less its component along the path, and a line search along it. At the dip, when the body lifts
   it by less than the tolerance, the controller is corrected the same way until it stops gaining,
   so a ridge the frozen controller only grazes is climbed to its crest.
2. **The seed scales with the budget**: the dip's scrambled Sobol sample of the body's box takes up
   to a third of the budget on a chaotic fitness and 0.15 of it on a smooth one (issue 20's stopped
   at 128 points), so a body ridge along a random direction of a few loci is found where it can be
   found at all, and on a smooth fitness a narrow ridge's march keeps the steps it needs.

3. **On a chaotic fitness** (the means rule) a march step is judged by its segment's mean, CMA-ES's
   body is kept only if its neighbourhood beats the prediction's, and with 4 body loci or more the
   step's body is searched along the line from the end's body to the dip's instead
   (:mod:`analyses.bypass.body_line`): in 8 loci CMA-ES's luckiest draws walk the loci the ridge
   does not use off its tube.

4. **Where the dip shows only the background**, the body's box is sampled again at a quarter and at
   three quarters of the way (``sites``): a crest bent some three widths from the straight line
   lifts the dip by no more than the ripple, and climbing that climbs the ripple; nearer the ends
   the crest comes back towards the line while the peaks have not yet risen. The budget the dip's
   failure leaves pays for it, so a search the dip starts is unchanged to the bit. On a smooth
   fitness only: on the chaotic twin the dip always held a body to follow, so the sites were never
   measured under the means rule, and a chaotic search does without them.

A step that still falls below the floor is retried at half its length; at ``step_min`` it is kept,
dip and all, so the path always joins A and B and its profile is an honest bound. The guard
against a controller path that needs no body is in the detector
(:func:`analyses.bypass.detector.detect`): the free path's controller is profiled again with the
body frozen, and that is a frozen path.

Everything is evaluated through the :class:`evolve.Evaluator` in a fixed order, with draws from
one generator seeded by ``seed``, so a search has the same bits for its seed on any executor.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.stats import qmc

from analyses.bypass.body_curve import _axis_sample, _Curve
from analyses.bypass.body_line import along_line
from analyses.bypass.maximise import maximise
from analyses.bypass.path import Path, points_on, segment_points
from evolve.evaluator import Evaluator
from landscape.errors import InputError
from landscape.genome import GENE_HIGH, GENE_LOW


@dataclass(frozen=True)
class FollowSettings:
    """How the ridge is followed.

    Attributes:
        axis: Bodies at the dip that move one locus over its range, per locus.
        seed_share: The share of the budget the dip's seed may take (axis, Sobol and CMA-ES) on a chaotic
            fitness (the means rule).
        smooth_seed_share: The same on a smooth one, where a ridge the dip shows needs fewer bodies to
            find and its march more steps (a ridge of width 0.05 took 60-112).
        sobol_max: Sobol points at most (a power of 2).
        local_budget: Evaluations of each march step's CMA-ES over the body, per body locus.
        local_step: Its first step over all body loci, gene units.
        probe: The forward difference's step on a control locus, gene units.
        line: The line search's first step along the controller's gradient, gene units (doubled
            up to five times while it gains).
        corrections: Controller corrections at most at the dip.
        correction_share: The share of what is left at the start of each half of the march that
            its controller corrections may take (each costs a gradient, one evaluation a control
            locus, so that a narrow straight ridge, whose steps fail for the body's sake, keeps its
            budget for the body).
        futile: Corrections in a row that leave their step below the floor, after which this half
            of the march corrects no more (on a narrow straight ridge the steps fail for the body's
            sake, and each correction costs a gradient that the march needs for its steps).
        means: On a chaotic fitness (a jitter whose 2.5 standard deviations exceed half the tolerance),
            judge each march step by the mean of its segment's points, not by their lowest (issue 29:
            on the twin as chaotic as today's biped, one point cannot tell the ridge from the gulf).
        recheck: Under the means rule, the dip's best bodies whose neighbourhoods are measured.
        copies: Bodies 1e-4 from each of them that are evaluated (:func:`_steady`).
        along: Under the means rule, with ``along_loci`` body loci or more, the bodies a march step tries
            on the line from the end's body to the dip's, instead of CMA-ES over every body locus
            (:mod:`analyses.bypass.body_line`; 0: CMA-ES at every size).
        along_step: Their spacing, as a share of that line.
        along_loci: The body size from which the line replaces CMA-ES: on the chaotic twin CMA-ES
            held the tube in 3 loci (20 of 20, the line 15) and lost it in 8 (1 of 20, the line 17);
            sizes between were not measured, and take the line.
        sites: Shares of the path's length where the body's box is sampled again, in this order, when
            nothing at the dip lifts it by the graze: a crest that bends away from the straight line
            in the middle must come back to it near A and B, so where the dip shows only the
            background it may show nearer the ends (issue 29, the bend of 3 widths). On a smooth
            fitness only: under the means rule they were never measured.
        site_share: Each site's seed, as a share of the dip's (tried while twice that is left).
        graze: The share of the tolerance a body must lift the dip by for the controller to be
            corrected there (the tail of a ridge the controller misses by a few widths); after the
            corrections it must lift it by the whole tolerance to be followed.
        step: First march step, as a share of the path's length.
        step_max: Largest march step.
        step_min: Smallest; a segment still dipping there is kept.
        density: Points checked on each new segment.
    """

    axis: int = 16
    seed_share: float = 1 / 3
    smooth_seed_share: float = 0.15
    sobol_max: int = 1024
    local_budget: int = 10
    local_step: float = 0.17
    probe: float = 0.01
    line: float = 0.02
    corrections: int = 6
    correction_share: float = 0.8
    futile: int = 2
    means: bool = True
    recheck: int = 8
    copies: int = 4
    along: int = 8
    along_step: float = 0.05
    along_loci: int = 4
    sites: tuple[float, ...] = (0.25, 0.75)
    site_share: float = 0.5
    graze: float = 0.1
    step: float = 0.05
    step_max: float = 0.1
    step_min: float = 1 / 256
    density: int = 3

    def __post_init__(self) -> None:
        if self.futile < 1:
            raise InputError(f"futile {self.futile}: expected at least 1 correction before the march stops correcting")
        if self.sobol_max < 2 or self.sobol_max & (self.sobol_max - 1) or not (
                0 < self.seed_share < 1 and 0 < self.smooth_seed_share < 1):
            raise InputError(f"sobol_max {self.sobol_max}, seed_share {self.seed_share}, smooth_seed_share "
                             f"{self.smooth_seed_share}: expected a power of 2 and shares strictly between 0 and 1")
        if not 0 < self.step_min <= self.step <= self.step_max <= 1 or min(self.local_budget, self.density) < 1:
            raise InputError("0 < step_min <= step <= step_max <= 1, and local_budget and density at least 1")
        if min(self.probe, self.line, self.local_step) <= 0 or self.corrections < 0 or self.axis < 0:
            raise InputError("probe, line and local_step must be positive; axis and corrections 0 or more")
        if not all(0 < t < 1 for t in self.sites) or not 0 < self.site_share <= 1:
            raise InputError(f"sites {self.sites}, site_share {self.site_share}: expected shares strictly between 0 "
                             "and 1 of the path's length, and a share in (0, 1] of the dip's seed")
        if self.along < 0 or not 0 < self.along_step <= 1 or self.along_loci < 1:
            raise InputError(f"along {self.along}, along_step {self.along_step}, along_loci {self.along_loci}: "
                             "expected 0 or more bodies a step, spaced by a share in (0, 1], from 1 body locus or more")


class _Follow(_Curve):
    """The frozen path with a body and a controller offset at each share of its length."""

    def __init__(self, evaluator: Evaluator, base: Path, budget: int, s: FollowSettings) -> None:
        super().__init__(evaluator, base, budget)
        self.s = s
        self.ctrl = evaluator.problem.layout.control_loci

    def point(self, t: float, body: np.ndarray, offset: np.ndarray) -> np.ndarray:
        g = self.at(t, body)
        g[self.ctrl] += offset
        return np.clip(g, GENE_LOW, GENE_HIGH)

    def bodies_at(self, t: float, offset: np.ndarray):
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


def follow(evaluator: Evaluator, base: Path, *, tolerance: float, budget: int, settings: FollowSettings | None = None,
           seed: int = 0, spacing: float | None = None, noise: float = 0.0) -> Path:
    """The best free path found by following the body's ridge from the frozen path's dip, controller included.

    Args:
        evaluator: Evaluates genomes of the full problem.
        base: The frozen path to start from, with its profile.
        tolerance: How much the body must lift the dip to be followed; half of it is how far a
            new point may dip below the march's floor.
        budget: Evaluations at most.
        settings: The search's settings.
        seed: Seed of the Sobol sample and of CMA-ES.
        spacing: The farthest apart two checked points of a new segment may be, gene units.
        noise: The fitness's jitter under tiny steps (a standard deviation): the floor is lowered
            by 2.5 of it, so that a chaotic fitness does not refuse every step.

    Returns:
        The free path, or ``base`` itself (as a free path) when no body lifts the dip.
    """
    s = settings or FollowSettings()
    rng = np.random.default_rng(seed)
    c = _Follow(evaluator, base, budget, s)
    arc = base.arc_length()
    dip = int(np.argmin(base.fitness))
    t_dip = float(arc[dip] / arc[-1])
    m = c.morph.size
    noisy = chaotic(noise, tolerance, s)  # the jitter would set the floor: judge by means, not maxima
    seed_budget = int(budget * (s.seed_share if noisy else s.smooth_seed_share))
    if not 0 < t_dip < 1 or m == 0 or _sobol(seed_budget, m, s) < 2:
        return Path("free", base.pivots, base.points, base.fitness, 0, 0, 0)
    low = float(base.fitness[dip])
    start = _start(c, rng, t_dip, low, low, seed_budget, tolerance, noisy)
    # the dip shows nothing: where a bent crest nears the line (on a smooth fitness only, where it was measured;
    # on the chaotic twin the dip always held a body to follow, so the sites were never tried there)
    for t_site in s.sites if start is None and not noisy else ():
        site_budget = int(seed_budget * s.site_share)
        if c.left() < 2 * site_budget or _sobol(site_budget, m, s) < 2:
            break
        (here,) = c.fit([c.at(t_site)])
        start = _start(c, rng, t_site, float(here), low, site_budget, tolerance, noisy)
        if start is not None:
            break
    if start is None:
        return Path("free", base.pivots, base.points, base.fitness, c.used, 1, 0)
    t0, body, offset, best = start
    halves, steps, kept = [], 0, 0
    slack = tolerance / 2 + 2.5 * noise
    for end in (0.0, 1.0):
        half, n, k_ = _march(c, rng, t0, body, offset, best, end, slack, spacing, noise if noisy else 0.0,
                             tolerance)
        halves.append(half)
        steps, kept = steps + n, kept + k_
    (p0, q0, f0), (p1, q1, f1) = halves
    origin = c.point(t0, body, offset)
    return Path("free", np.array([*p0[::-1], origin, *p1]), np.array([*q0[::-1], origin, *q1]),
                np.array([*f0[::-1], best, *f1]), c.used, steps, kept)


def _sobol(seed_budget: int, m: int, s: FollowSettings) -> int:
    """The Sobol points a start's seed of ``seed_budget`` evaluations samples in a body of ``m`` loci."""
    axis = min(s.axis, seed_budget // (3 * max(m, 1)))
    room = max(seed_budget // 2 - m * axis, 1)
    return min(s.sobol_max, 1 << max(int(np.log2(room)), 0))


def _start(c: _Follow, rng: np.random.Generator, t: float, here: float, low: float, seed_budget: int,
           tolerance: float, noisy: bool) -> tuple[float, np.ndarray, np.ndarray, float] | None:
    """Where the march starts at share ``t``: its share, body, controller offset and fitness, or None.

    The body's box is sampled there (an axis sample and a scrambled Sobol sample) and the best body
    refined by CMA-ES; a body that lifts the frozen path's fitness ``here`` by the graze has the
    controller corrected up to the crest, and the start is kept if it then stands a tolerance above
    both ``here`` and the frozen path's lowest point ``low`` (the barrier a free path must beat).
    """
    s, m = c.s, c.morph.size
    axis = min(s.axis, seed_budget // (3 * max(m, 1)))
    sobol = _sobol(seed_budget, m, s)
    xs = np.vstack([*_axis_sample(c.at(t)[c.morph], axis, rng),
                    GENE_LOW + (GENE_HIGH - GENE_LOW) * qmc.Sobol(m, scramble=True, seed=rng).random(sobol)])
    values = c.bodies(t)(xs)
    top = np.argsort(-values, kind="stable")[: s.recheck if noisy else 1]
    scores = [_steady(c, t, xs[i], float(values[i]), s.copies if noisy else 0, rng) for i in top]
    k = int(top[int(np.argmax(scores))])
    best, body, _ = maximise(c.bodies(t), xs[k], 0.2, seed_budget - len(xs), rng)
    if noisy:  # CMA-ES's best is the highest of many draws of the noise too: kept if its neighbourhood is as high
        best = _steady(c, t, body, best, s.copies, rng)
    if max(scores) >= best:
        best, body = float(max(scores)), xs[k]
    if best <= here + s.graze * tolerance:
        return None
    offset = np.zeros(c.ctrl.size)
    for _ in range(s.corrections if best <= max(here, low) + tolerance else 0):  # climb from a graze to the crest
        new, value = c.correct(t, body, offset, best)
        if value <= best + tolerance / 10:
            break
        offset, best = new, value
        more, where, _ = maximise(c.bodies_at(t, offset), body, 0.05, 10 * m, rng)
        if more > best:
            best, body = more, where
    if best <= max(here, low) + tolerance:
        return None
    return t, body, offset, best


def chaotic(noise: float, tolerance: float, settings: FollowSettings | None = None) -> bool:
    """Whether the means rule holds: a jitter whose 2.5 standard deviations exceed half the tolerance."""
    s = settings or FollowSettings()
    return s.means and 2.5 * noise > tolerance / 2


def _steady(c: _Follow, t: float, body: np.ndarray, value: float, copies: int, rng: np.random.Generator,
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


def _march(c: _Follow, rng: np.random.Generator, t: float, body: np.ndarray, offset: np.ndarray, value: float,
           end: float, slack: float, spacing: float | None, noise: float = 0.0, tolerance: float = 0.0,
           ) -> tuple[tuple[list[np.ndarray], list[np.ndarray], list[float]], int, int]:
    """Pivots, profile points and fitness from the dip (excluded) to the end (included); steps tried and kept.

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
    on_line = noise > 0 and s.along > 0 and c.morph.size >= s.along_loci  # the end-dip line, by neighbourhood means
    dip_body, end_body = np.array(body, dtype=float), np.array(end_genome[c.morph], dtype=float)
    cost = (s.along * (s.copies + 1) if on_line else local) + s.density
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
                                             copies=s.copies, rng=rng)
            else:
                f_new, b_new, _ = maximise(bodies, guess, sigma, local, rng, popsize=6)
            if noise > 0:  # CMA-ES's best is the highest of many draws of the noise: kept if its neighbourhood beats
                (f_guess,) = c.fit([c.point(t_new, guess, o_guess)])  # the prediction's
                if _steady(c, t_new, guess, float(f_guess), s.copies, rng, o_guess) >= _steady(
                        c, t_new, b_new, float(f_new), s.copies, rng, o_guess):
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


def frozen_projection(path: Path, a: np.ndarray, b: np.ndarray, morph: np.ndarray) -> Path:
    """The path's controller with the body frozen: each pivot's body on the line from A's to B's, at its share.

    This is a path of the frozen space. When it is as low as the free path, the free path's
    controller crosses without the body, and the barrier it lowers is the controller's, not the body's.
    """
    pivots = np.array(path.pivots, dtype=float, copy=True)
    steps = np.sqrt(np.sum(np.diff(pivots, axis=0) ** 2, axis=1))
    share = np.concatenate([[0.0], np.cumsum(steps)])
    share = share / share[-1] if share[-1] > 0 else np.linspace(0, 1, len(pivots))
    pivots[:, morph] = (1 - share)[:, None] * a[morph] + share[:, None] * b[morph]
    pivots[0], pivots[-1] = a, b
    return Path("frozen", pivots, np.empty((0, a.size)), np.empty(0), 0, 0, 0)


def jitter(evaluator: Evaluator, genomes: list[np.ndarray], *, per_genome: int = 8, size: float = 1e-4,
           seed: int = 0) -> tuple[float, int]:
    """How far tiny steps move fitness: a standard deviation, from ``per_genome`` one-gene steps of ``size`` each.

    For two independent draws ``f(g)`` and ``f(g + step)`` of a chaotic fitness the squared
    difference has mean ``2 sigma**2``, so ``sigma`` is the root of half the mean squared
    difference; a smooth fitness gives about 0. Returns ``sigma`` and the evaluations used.
    """
    rng = np.random.default_rng([seed, 29])
    batch, owners = [], []
    for j, g in enumerate(genomes):
        batch.append(g)
        for _ in range(per_genome):
            h = g.copy()
            i = int(rng.integers(g.size))
            h[i] = h[i] + size if h[i] + size <= GENE_HIGH else h[i] - size
            batch.append(h)
            owners.append(j)
    values = np.array([e.fitness for e in evaluator.evaluate(batch)])
    base = values[:: per_genome + 1]
    moved = np.delete(values, np.arange(0, len(values), per_genome + 1))
    diff = moved - base[np.array(owners)]
    return float(np.sqrt(np.mean(diff * diff) / 2)), len(batch)
