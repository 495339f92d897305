"""The bypass detector: does letting the body change lower the barrier between two genomes?

For genomes A and B (same problem), the detector profiles the straight segment, then searches
the best path between them with the body frozen and with it free, ``replicates`` times each, and
profiles each path found afresh (:func:`~analyses.bypass.path.remeasure`, ``2 * density + 1``
new points a segment) so that its barrier is not the search's own flattering sample. The straight
segment is profiled at the same resolution and counts as a path of either space: a search that
ends lower than the straight line it started from reports the line. Two searches:

- ``body`` (the default, issue 20): each frozen replicate is the random-step search of
  :func:`analyses.bypass.path.best_path` with the body frozen; its free partner keeps that path's
  controller and searches the body's curve along it (:func:`analyses.bypass.body_curve.body_curve`:
  CMA-ES in the body's few dimensions, from the dip outwards), with the same budget. When the
  frozen path is no lower than the straight one by more than the tolerance, the curve is sought
  along the straight one (the simpler controller path with the same barrier). So a free replicate
  differs from its frozen partner only by what the body adds.
- ``random`` (issue 13's): the same random-step search in both spaces, the free one moving the
  body too; blind in 60+ dimensions (``docs/bypass.md`` has its power curve).
- ``follow`` (issue 29): the body's curve with the controller corrected where the ridge bends
  away from it (:func:`analyses.bypass.follow.follow`). Its free path may then leave the frozen
  path's controller, so the **guard**: that controller is profiled again with the body frozen
  (:func:`~analyses.bypass.follow.frozen_projection`), and that is a frozen path like any. A
  ``bypass`` verdict thus says that along the best controller path found, *this one included*, the
  body lowers the barrier; a free path whose controller crosses as well without the body makes the
  frozen barrier as low, so the verdict is "control path high" or "barrier in both". The tolerance
  also gets a **noise margin** (:func:`noise_margin`), from ``sigma``, how far 8 one-gene steps
  of 1e-4 move fitness at A and at B (:func:`~analyses.bypass.follow.jitter`, about 0 on a
  smooth landscape): the lowest of n draws of a chaotic fitness falls further below its level
  the more draws, so profiles of different lengths differ with no difference in the landscape.

**Barrier.** For a path's profile ``f`` with endpoint fitness ``f_A`` and ``f_B``: the barrier is
``max(0, min(f_A, f_B) - low(f))``, how far the path dips below its lower endpoint; the
mode-connectivity form ``max(0, (f_A + f_B) / 2 - low(f))`` is reported beside it. ``low`` is
the minimum, or, for a chaotic fitness such as the biped's, a low quantile of the profile
(``quantile``), so that one unlucky point does not decide a path. For a chaotic fitness the paths
can also be searched on one problem and measured on another (``measure``: the biped smoothed over
K starts), so that the barriers come from the smoother landscape while the search pays for one
start.

**Verdict** (:mod:`analyses.bypass.verdict`): by the best re-measured replicate (``rule="best"``,
the default) or by medians and their spread (``rule="median"``, issue 13's), with the difference
frozen minus free relative to the lower endpoint's fitness and its bootstrap interval over
replicates. ``tolerance`` defaults to 5 % of the fitness range along the straight segment (its
highest minus its lowest value, at least 1e-9): the scale of fitness between A and B, which an
offset common to the whole landscape (a sum over 63 loci, say) does not inflate.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from analyses.bypass.body_curve import CurveSettings, body_curve
from analyses.bypass.follow import FollowSettings, chaotic, follow, frozen_projection, jitter
from analyses.bypass.path import Path, PathSettings, best_path, remeasure
from analyses.bypass.verdict import Verdict, check_settings, decide
from evolve.evaluator import Evaluator
from landscape.bypass_family import BypassVerdict
from landscape.errors import InputError
from landscape.fixed_order import norm

SEARCHES = ("body", "random", "follow")


@dataclass(frozen=True)
class Barrier:
    """How far a profile dips.

    Attributes:
        below_lower: ``max(0, min(f_A, f_B) - low)``.
        below_mean: ``max(0, (f_A + f_B) / 2 - low)`` (mode connectivity's form).
        low: The profile's minimum, or its ``quantile``.
    """

    below_lower: float
    below_mean: float
    low: float


def noise_margin(noise: float, longest: int, shortest: int) -> float:
    """How far two profiles' minima of a chaotic fitness may differ with no difference in the landscape.

    The lowest of n normal draws of standard deviation ``noise`` lies about ``noise * sqrt(2 ln n)``
    below their mean, with a spread of about 0.6 ``noise`` for the difference of two such minima;
    so profiles of ``longest`` and ``shortest`` points differ by up to
    ``noise * (sqrt(2 ln longest) - sqrt(2 ln shortest) + 1.2)`` (the bias and two spreads).
    """
    if noise <= 0:
        return 0.0
    return noise * (math.sqrt(2 * math.log(max(longest, 2))) - math.sqrt(2 * math.log(max(shortest, 2))) + 1.2)


def check_quantile(quantile: float) -> None:
    """Refuses a profile quantile outside [0, 0.5): 0 is the minimum, a low quantile a robust one.

    Raises:
        InputError: On any other value.
    """
    if not 0 <= quantile < 0.5:
        raise InputError(f"a barrier quantile of {quantile}: expected 0 (the minimum) up to below 0.5")


def barrier(fitness: np.ndarray, *, quantile: float = 0.0) -> Barrier:
    """The barrier of a profile whose first and last values are the endpoints.

    Raises:
        InputError: On a quantile outside [0, 0.5) or a profile of fewer than 2 values.
    """
    f = np.asarray(fitness, dtype=float)
    if len(f) < 2:
        raise InputError("a profile needs at least its two endpoints")
    check_quantile(quantile)
    low = float(f.min()) if quantile == 0 else float(np.quantile(f, quantile))
    return Barrier(max(0.0, min(f[0], f[-1]) - low), max(0.0, 0.5 * (f[0] + f[-1]) - low), low)


@dataclass(frozen=True)
class Detection:
    """The detector's answer for one pair of genomes.

    Attributes:
        verdict: ``bypass``, ``no bypass (control path high)`` or ``no bypass (barrier in both)``
            (:class:`landscape.bypass_family.BypassVerdict`).
        fitness_a: Fitness of A (on the measuring problem).
        fitness_b: Fitness of B.
        straight: The straight segment's barrier.
        frozen: Each replicate's barrier with the body frozen (``below_lower``).
        free: Each replicate's barrier with the body free.
        frozen_median: Their median.
        free_median: Likewise.
        spread: The larger interquartile range of the two.
        tolerance: What counts as no barrier.
        evaluations: Evaluations asked for, all paths together (the measuring problem's included).
        paths: The best path of each space (lowest barrier over its replicates), for figures.
        line: ``(points, fitness)`` of the straight segment's profile, for figures.
        search: ``body`` or ``random``.
        decision: The rule, the barriers it compared, the difference and its interval.
        noise: How far tiny steps move fitness at A and B (a standard deviation; the follow search only).
        margin: What the verdict adds to the tolerance for it (:func:`noise_margin`).
    """

    verdict: BypassVerdict
    fitness_a: float
    fitness_b: float
    straight: Barrier
    frozen: tuple[float, ...]
    free: tuple[float, ...]
    frozen_median: float
    free_median: float
    spread: float
    tolerance: float
    evaluations: int
    paths: dict[str, Path] = field(repr=False)
    line: tuple[np.ndarray, np.ndarray] = field(repr=False)
    search: str = "body"
    decision: Verdict | None = None
    noise: float = 0.0
    margin: float = 0.0

    @property
    def difference(self) -> float:
        """Frozen minus free barrier under the verdict's rule, fitness units."""
        return self.decision.difference if self.decision is not None else self.frozen_median - self.free_median

    def to_dict(self) -> dict[str, object]:
        """JSON-ready, without the paths' genomes."""
        skip = ("paths", "line", "decision")
        return {k: v for k, v in self.__dict__.items() if k not in skip} | {
            "straight": self.straight.__dict__,
            "decision": None if self.decision is None else self.decision.to_dict(),
            "best_paths": {s: {"evaluations": p.evaluations, "pivots": len(p.pivots), "low": float(p.fitness.min())}
                           for s, p in self.paths.items()}}


class _Measure:
    """Profiles paths afresh on the measuring evaluator, and keeps the count."""

    def __init__(self, search: Evaluator, measure: Evaluator | None, density: int, quantile: float,
                 spacing: float | None) -> None:
        self.search, self.measure = search, measure if measure is not None else search
        self.density, self.quantile, self.used, self.spacing = 2 * density + 1, quantile, 0, spacing

    def path(self, path: Path, *, on_search: bool = False) -> Path:
        out = remeasure(self.search if on_search else self.measure, path, self.density, spacing=self.spacing)
        self.used += out.evaluations - path.evaluations
        return out

    def barrier(self, path: Path) -> float:
        return barrier(path.fitness, quantile=self.quantile).below_lower


def detect(evaluator: Evaluator, a: np.ndarray, b: np.ndarray, *, replicates: int = 3,
           settings: PathSettings | None = None, quantile: float = 0.0, tolerance: float | None = None,
           seed: int = 0, search: str = "body", rule: str | None = None, alpha: float = 0.05,
           measure: Evaluator | None = None, curve: CurveSettings | None = None,
           chase: FollowSettings | None = None) -> Detection:
    """Frozen against free paths from A to B, ``replicates`` searches each: the verdict and its numbers.

    Args:
        evaluator: Evaluates genomes of the full problem (the frozen paths simply never move its
            morphological loci).
        a: Genome A.
        b: Genome B.
        replicates: Path searches per space, seeded ``seed, seed + 1, ...``.
        settings: Budget and moves of each search (the same budget for every search of either space).
        quantile: The profile's low point: 0 is its minimum.
        tolerance: The barrier that counts as none (default 5 % of the straight segment's fitness range).
        seed: The first search's seed.
        search: ``body`` (the body's curve along each frozen path) or ``random`` (issue 13's).
        rule: ``best`` or ``median``; by default ``best`` for the body search and ``median`` for the
            random one (each as measured in ``docs/bypass.md``).
        alpha: One minus the confidence of the difference's interval.
        measure: Profiles the paths found and the straight segment (default: ``evaluator``); give
            the smoothed problem's evaluator for a chaotic fitness.
        curve: Settings of the body search.
        chase: Settings of the follow search.

    Raises:
        InputError: On fewer than 1 replicate, genomes of different lengths, a problem without
            morphological loci, a tolerance, alpha, rule or search out of range, or the errors of
            :func:`best_path`.
    """
    if replicates < 1:
        raise InputError(f"{replicates} replicates: expected at least 1")
    if search not in SEARCHES:
        raise InputError(f"bypass search {search!r}: expected one of {', '.join(SEARCHES)}")
    rule = rule if rule is not None else ("median" if search == "random" else "best")
    check_settings(tolerance, alpha)
    check_quantile(quantile)  # before any evaluation
    problem = evaluator.problem
    if problem.layout.morphology_loci.size == 0:
        raise InputError(f"{problem.name} has no morphological locus: there is no body to free")
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if a.shape != b.shape or a.ndim != 1:
        raise InputError(f"A has {a.size} genes and B {b.size}: a pair must be two genomes of one problem")
    if measure is not None and measure.problem.layout.names != problem.layout.names:
        raise InputError(f"the measuring problem {measure.problem.name} has another genome than {problem.name}")
    layout = problem.layout
    a, b = layout.validate(a), layout.validate(b)
    if np.array_equal(a, b):
        raise InputError("A and B are the same genome: there is no path to find")
    s = settings or PathSettings()
    # the body search's paths are profiled as densely per gene unit as the straight segment (a march step
    # that moves the body far is one long segment, which a fixed count of points would sample coarsely)
    spacing = norm(b - a) / ((s.pivots + 1) * (2 * s.density + 2)) if search != "random" else None
    m = _Measure(evaluator, measure, s.density, quantile, spacing)
    # the straight segment, profiled at the resolution every found path is profiled at; it is a
    # path of either space (its bodies lie on the line between A's and B's), so no search reports
    # a path lower than the straight one it started from
    ends = np.linspace(0.0, 1.0, s.pivots + 2)[:, None]
    pivots = a + ends * (b - a)
    pivots[-1] = b  # B itself: a + (b - a) can differ from it in the last bit, and a chaotic fitness with it
    line = Path("straight", pivots, np.empty((0, a.size)), np.empty(0), 0, 0, 0)
    straight = m.path(line)
    straight_f = straight.fitness
    fa, fb = float(straight_f[0]), float(straight_f[-1])
    straight_barrier = m.barrier(straight)
    tol = tolerance if tolerance is not None else max(1e-9, 0.05 * float(np.ptp(straight_f)))
    searched_line = straight if measure is None else m.path(line, on_search=True)
    line_barrier = barrier(searched_line.fitness, quantile=quantile).below_lower
    barriers: dict[str, list[float]] = {"frozen": [], "free": []}
    found: dict[str, list[Path]] = {"frozen": [], "free": []}
    used = 0
    noise = search_noise = 0.0
    if search == "follow":  # how far tiny steps move fitness: the floor of the march, and the verdict's margin
        noise, spent = jitter(m.measure, [a, b], seed=seed)
        m.used += spent
        search_noise = noise
        if measure is not None:
            search_noise, spent = jitter(evaluator, [a, b], seed=seed)
            used += spent
    longest = shortest = len(straight.fitness)
    for r in range(replicates):
        frozen = best_path(evaluator, a, b, space="frozen", settings=s, seed=seed + r)
        used += frozen.evaluations
        measured = m.path(frozen)
        if search == "random":
            free = best_path(evaluator, a, b, space="free", settings=s, seed=seed + r)
            used += free.evaluations
            free_measured = m.path(free)
        else:
            base, partner = (measured if measure is None else m.path(frozen, on_search=True)), measured
            # no better than the straight segment: the simpler path; on a chaotic fitness always, since there
            # the frozen search's gain is the noise's, and its controller drifts off the crest (issue 29)
            if m.barrier(base) >= line_barrier - tol or (search == "follow" and chaotic(search_noise, tol, chase)):
                base, partner = searched_line, straight
            wide = 2 * spacing if spacing is not None else None
            if search == "follow":
                free = follow(evaluator, base, tolerance=tol, budget=s.budget, settings=chase, seed=seed + r,
                              spacing=wide, noise=search_noise)
            else:
                free = body_curve(evaluator, base, tolerance=tol, budget=s.budget, settings=curve, seed=seed + r,
                                  spacing=wide)
            used += free.evaluations
            free_measured = replace(partner, space="free") if free.pivots is base.pivots else m.path(free)
        projected = None
        if search == "follow" and free_measured.pivots is not measured.pivots:
            # the guard: the free path's controller with the body frozen is a frozen path; if it crosses as
            # well, the controller lowered the barrier, not the body
            projected = m.path(frozen_projection(free_measured, a, b, layout.morphology_loci))
        for space, path in (("frozen", measured), ("free", free_measured)):
            # the straight segment is a path of both spaces: a search that ended lower reports it
            found[space].append(path if m.barrier(path) <= straight_barrier else replace(straight, space=space))
        frozen_value = min(m.barrier(measured), straight_barrier)
        if projected is not None and m.barrier(projected) < frozen_value:
            frozen_value, found["frozen"][-1] = m.barrier(projected), projected
        free_value = min(m.barrier(free_measured), straight_barrier)
        longest = max(longest, len(measured.fitness), len(free_measured.fitness))
        shortest = min(shortest, len(measured.fitness), len(free_measured.fitness))
        if search != "random" and frozen_value < free_value:  # a frozen path is a free path too
            free_value, found["free"][-1] = frozen_value, replace(found["frozen"][-1], space="free")
        barriers["frozen"].append(frozen_value)
        barriers["free"].append(free_value)
    best = {space: found[space][int(np.argmin(barriers[space]))] for space in found}
    margin = noise_margin(noise, longest, shortest)
    decision = decide(barriers["frozen"], barriers["free"], rule=rule, tolerance=tol + margin, lower=min(fa, fb),
                      alpha=alpha, seed=seed)
    frozen_med, free_med = float(np.median(barriers["frozen"])), float(np.median(barriers["free"]))
    return Detection(decision.verdict, fa, fb, barrier(straight_f, quantile=quantile), tuple(barriers["frozen"]),
                     tuple(barriers["free"]), frozen_med, free_med, decision.spread, float(tol), used + m.used, best,
                     (straight.points, straight_f), search, decision, noise, margin)
