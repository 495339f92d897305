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

3. **On a chaotic fitness** (the means rule) a march step is judged by its segment's mean, and CMA-ES's
   body is kept only if its neighbourhood beats the prediction's. **With 4 body loci or more** the
   step's body is searched along the line from the end's body to the dip's instead of by CMA-ES
   (:mod:`analyses.bypass.body_line`), on any fitness: in 8 loci CMA-ES's luckiest draws walk the
   loci the ridge does not use off its tube under the chaos, and on a smooth fitness its 80
   evaluations a step run the march out of budget before the ends.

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

import numpy as np
from scipy.stats import qmc

from analyses.bypass.body_curve import _axis_sample
from analyses.bypass.follow_settings import FollowSettings, chaotic
from analyses.bypass.march import Follow, march, steady
from analyses.bypass.maximise import maximise
from analyses.bypass.path import Path
from evolve.evaluator import Evaluator
from landscape.genome import GENE_HIGH, GENE_LOW

__all__ = ["FollowSettings", "chaotic", "follow", "frozen_projection", "jitter"]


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
    c = Follow(evaluator, base, budget, s)
    arc = base.arc_length()
    dip = int(np.argmin(base.fitness))
    t_dip = float(arc[dip] / arc[-1])
    m = c.morph.size
    noisy = chaotic(noise, tolerance, s)  # the jitter would set the floor: judge by means, not maxima
    seed_budget = int(budget * (s.seed_share if noisy else s.smooth_seed_share))
    if not 0 < t_dip < 1 or m == 0 or _seed_sizes(seed_budget, m, s)[1] < 2:
        return Path("free", base.pivots, base.points, base.fitness, 0, 0, 0)
    low = float(base.fitness[dip])
    start = _start(c, rng, t_dip, low, low, seed_budget, tolerance, noisy)
    # the dip shows nothing: where a bent crest nears the line (on a smooth fitness only, where it was measured;
    # on the chaotic twin the dip always held a body to follow, so the sites were never tried there)
    for t_site in s.sites if start is None and not noisy else ():
        site_budget = int(seed_budget * s.site_share)
        if c.left() < 2 * site_budget or _seed_sizes(site_budget, m, s)[1] < 2:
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
        half, n, k_ = march(c, rng, t0, body, offset, best, end, slack, spacing, noise if noisy else 0.0,
                             tolerance)
        halves.append(half)
        steps, kept = steps + n, kept + k_
    (p0, q0, f0), (p1, q1, f1) = halves
    origin = c.point(t0, body, offset)
    return Path("free", np.array([*p0[::-1], origin, *p1]), np.array([*q0[::-1], origin, *q1]),
                np.array([*f0[::-1], best, *f1]), c.used, steps, kept)


def _seed_sizes(seed_budget: int, m: int, s: FollowSettings) -> tuple[int, int]:
    """The axis bodies a locus and the Sobol points a start's seed of ``seed_budget`` evaluations samples."""
    axis = min(s.axis, seed_budget // (3 * max(m, 1)))
    room = max(seed_budget // 2 - m * axis, 1)
    return axis, min(s.sobol_max, 1 << max(int(np.log2(room)), 0))


def _start(c: Follow, rng: np.random.Generator, t: float, here: float, low: float, seed_budget: int,
           tolerance: float, noisy: bool) -> tuple[float, np.ndarray, np.ndarray, float] | None:
    """Where the march starts at share ``t``: its share, body, controller offset and fitness, or None.

    The body's box is sampled there (an axis sample and a scrambled Sobol sample) and the best body
    refined by CMA-ES; a body that lifts the frozen path's fitness ``here`` by the graze has the
    controller corrected up to the crest, and the start is kept if it then stands a tolerance above
    both ``here`` and the frozen path's lowest point ``low`` (the barrier a free path must beat).
    """
    s, m = c.s, c.morph.size
    axis, sobol = _seed_sizes(seed_budget, m, s)
    xs = np.vstack([*_axis_sample(c.at(t)[c.morph], axis, rng),
                    GENE_LOW + (GENE_HIGH - GENE_LOW) * qmc.Sobol(m, scramble=True, seed=rng).random(sobol)])
    values = c.bodies(t)(xs)
    top = np.argsort(-values, kind="stable")[: s.recheck if noisy else 1]
    scores = [steady(c, t, xs[i], float(values[i]), s.copies if noisy else 0, rng) for i in top]
    k = int(top[int(np.argmax(scores))])
    best, body, _ = maximise(c.bodies(t), xs[k], 0.2, seed_budget - len(xs), rng)
    if noisy:  # CMA-ES's best is the highest of many draws of the noise too: kept if its neighbourhood is as high
        best = steady(c, t, body, best, s.copies, rng)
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
