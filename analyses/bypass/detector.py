"""The bypass detector: does letting the body change lower the barrier between two genomes?

For genomes A and B (same problem), the detector measures the fitness profile of the straight
segment, then searches the best path between them with the body frozen and with it free
(:func:`analyses.bypass.path.best_path`, same budget each), ``replicates`` times each with
different seeds, and profiles each path found afresh (:func:`~analyses.bypass.path.remeasure`,
``2 * density + 1`` new points a segment) so that its barrier is not the search's own flattering
sample. The straight segment is profiled at the same resolution and counts as a path of either
space: a search that ends lower than the straight line it started from reports the line.

**Barrier.** For a path's profile ``f`` with endpoint fitness ``f_A`` and ``f_B``: the barrier is
``max(0, min(f_A, f_B) - low(f))``, how far the path dips below its lower endpoint; the
mode-connectivity form ``max(0, (f_A + f_B) / 2 - low(f))`` is reported beside it. ``low`` is
the minimum, or, for a chaotic fitness such as the biped's, a low quantile of the profile
(``quantile``), so that one unlucky point does not decide a path; the profile is dense
(``PathSettings.density`` points per segment) so a quantile is taken over many points.

**Verdict**, from the medians over replicates and their spread (the larger interquartile range
of the two spaces' barriers):

- ``no bypass (control path high)`` when the frozen path's median barrier is within
  ``tolerance`` of 0: the controller alone already joins A and B;
- ``bypass`` when the free path's median barrier is below the frozen one's by more than
  ``max(spread, tolerance)``;
- ``no bypass (barrier in both)`` otherwise: the body's dimensions did not open a way the
  controller's lacked.

``tolerance`` defaults to 5 % of the fitness range along the straight segment (its highest minus
its lowest value, at least 1e-9): the scale of fitness between A and B, which an offset common
to the whole landscape (a sum over 63 loci, say) does not inflate.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from analyses.bypass.path import Path, PathSettings, best_path, remeasure
from evolve.evaluator import Evaluator
from landscape.errors import InputError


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
        verdict: ``bypass``, ``no bypass (control path high)`` or ``no bypass (barrier in both)``.
        fitness_a: Fitness of A.
        fitness_b: Fitness of B.
        straight: The straight segment's barrier.
        frozen: Each replicate's barrier with the body frozen (``below_lower``).
        free: Each replicate's barrier with the body free.
        frozen_median: Their median.
        free_median: Likewise.
        spread: The larger interquartile range of the two.
        tolerance: What counts as no barrier.
        evaluations: Evaluations asked for, all paths together.
        paths: The best path of each space (lowest barrier over its replicates), for figures.
        line: ``(points, fitness)`` of the straight segment's profile, for figures.
    """

    verdict: str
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

    def to_dict(self) -> dict[str, object]:
        """JSON-ready, without the paths' genomes."""
        return {k: v for k, v in self.__dict__.items() if k not in ("paths", "line")} | {
            "straight": self.straight.__dict__,
            "best_paths": {s: {"evaluations": p.evaluations, "pivots": len(p.pivots), "low": float(p.fitness.min())}
                           for s, p in self.paths.items()}}


def _iqr(x: list[float]) -> float:
    q1, q3 = np.quantile(x, [0.25, 0.75])
    return float(q3 - q1)


def detect(evaluator: Evaluator, a: np.ndarray, b: np.ndarray, *, replicates: int = 5,
           settings: PathSettings | None = None, quantile: float = 0.0, tolerance: float | None = None,
           seed: int = 0) -> Detection:
    """Frozen against free paths from A to B, ``replicates`` searches each: the verdict and its numbers.

    Args:
        evaluator: Evaluates genomes of the full problem (the frozen paths simply never move its
            morphological loci).
        a: Genome A.
        b: Genome B.
        replicates: Path searches per space, seeded ``seed, seed + 1, ...``.
        settings: Budget and moves of each search.
        quantile: The profile's low point: 0 is its minimum.
        tolerance: The barrier that counts as none (default 5 % of the straight segment's fitness range).
        seed: The first search's seed.

    Raises:
        InputError: On fewer than 1 replicate, a problem without morphological loci, or the
            errors of :func:`best_path`.
    """
    if replicates < 1:
        raise InputError(f"{replicates} replicates: expected at least 1")
    if evaluator.problem.layout.morphology_loci.size == 0:
        raise InputError(f"{evaluator.problem.name} has no morphological locus: there is no body to free")
    s = settings or PathSettings()
    layout = evaluator.problem.layout
    a, b = layout.validate(a), layout.validate(b)
    check_quantile(quantile)  # before any evaluation
    if np.array_equal(a, b):
        raise InputError("A and B are the same genome: there is no path to find")
    # the straight segment, profiled at the resolution every found path is profiled at; it is a
    # path of either space (its bodies lie on the line between A's and B's), so no search reports
    # a path lower than the straight one it started from
    ends = np.linspace(0.0, 1.0, s.pivots + 2)[:, None]
    straight = remeasure(evaluator, Path("straight", a + ends * (b - a), np.empty((0, a.size)), np.empty(0), 0, 0, 0),
                         2 * s.density + 1)
    line, straight_f = straight.points, straight.fitness
    fa, fb = float(straight_f[0]), float(straight_f[-1])
    straight_barrier = barrier(straight_f, quantile=quantile).below_lower
    tol = tolerance if tolerance is not None else max(1e-9, 0.05 * float(np.ptp(straight_f)))
    barriers: dict[str, list[float]] = {"frozen": [], "free": []}
    best: dict[str, Path] = {}
    used = straight.evaluations
    for space in ("frozen", "free"):
        for r in range(replicates):
            found = best_path(evaluator, a, b, space=space, settings=s, seed=seed + r)
            path = remeasure(evaluator, found, 2 * s.density + 1)
            used += path.evaluations
            value = barrier(path.fitness, quantile=quantile).below_lower
            if straight_barrier < value:  # the search ended lower than its start: the start is the better path
                path, value = replace(straight, space=space), straight_barrier
            barriers[space].append(value)
            if space not in best or value < barrier(best[space].fitness, quantile=quantile).below_lower:
                best[space] = path
    frozen_med, free_med = float(np.median(barriers["frozen"])), float(np.median(barriers["free"]))
    spread = max(_iqr(barriers["frozen"]), _iqr(barriers["free"]))
    if frozen_med <= tol:
        verdict = "no bypass (control path high)"
    elif frozen_med - free_med > max(spread, tol):
        verdict = "bypass"
    else:
        verdict = "no bypass (barrier in both)"
    return Detection(verdict, fa, fb, barrier(straight_f, quantile=quantile), tuple(barriers["frozen"]),
                     tuple(barriers["free"]), frozen_med, free_med, spread, float(tol), used, best,
                     (line, straight_f))
