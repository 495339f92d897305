"""The best path between two genomes, found without derivatives, with the body frozen or free.

A path is a chain of pivots from A to B; its **profile** is the fitness at every pivot and at
``density`` evenly spaced points inside each segment between pivots. The search (our design, in
the spirit of nudged elastic bands and AutoNEB, but for a maximised fitness and without gradients):

1. Start from the straight segment, with ``pivots`` evenly spaced interior pivots.
2. Repeat until the evaluation budget is spent: pick a pivot (with probability 0.7 the one
   nearest the profile's lowest point, the dip, else any), and move ``k`` of its movable loci by
   a Gaussian step (control loci are drawn with weights ``|B_i - A_i|`` plus their mean, since
   the path must travel along the loci in which A and B differ; for two evolved genomes, which
   differ everywhere, that is nearly uniform); re-evaluate that pivot and the points of its two
   segments; keep the move if the lowest fitness over those points did not fall, so a move never
   lowers the sampled profile's minimum. Every ``insert_every`` proposals, if the dip lies
   between pivots and the path has fewer than ``max_pivots``, a new pivot is inserted at the dip,
   as AutoNEB inserts images where the band is worst resolved; its two segments are sampled
   afresh, which may find a point lower than the coarser sampling saw (the truth it missed).

The search keeps moves whose sampled points stay high, so its own profile flatters the path
it found: :func:`remeasure` samples the final path again, more densely and at other points,
and the detector takes its barriers from that fresh profile.
3. Each move draws its step size log-uniformly between ``step_min`` and ``step`` (shares of the
   largest per-locus difference between A and B, ``max_i |B_i - A_i|``, and applied to each
   moved locus): large moves jump across flat gulfs, small ones refine a path already high. (An
   adaptive one-fifth rule shrank the step to nothing after the first run of rejections in 63
   dimensions.)

**Movable loci.** With the body *free*, every locus of an interior pivot may move, and half the
moves touch a morphological locus (there are few of them, and what they add is the question).
With the body *frozen*, morphological loci are never moved: a pivot's body is held where A and B
share it, and follows the straight line between their bodies where they differ (the pivot at
fraction ``t`` of the way has body ``(1 - t) A + t B``; an inserted pivot takes the fraction of
the dip).

Pivots are kept inside the genome box by clipping each move. The search is deterministic given
its seed, and evaluates through an :class:`evolve.Evaluator`, so its evaluations are cached and may
run on a pool or on Dask with the same bits.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from evolve.evaluator import Evaluator
from landscape.errors import InputError
from landscape.fixed_order import norm
from landscape.genome import GENE_HIGH, GENE_LOW


@dataclass(frozen=True)
class PathSettings:
    """How a path is searched for.

    Attributes:
        budget: Evaluations at most, the straight path's included. The default, ``landscape bypass``'s,
            is above the 790 at which the power curve validated the body search at 3 replicates
            (:data:`analyses.bypass.validated.VALIDATED`), where it was right in 20 of 20 seeds.
        pivots: Interior pivots of the starting path.
        max_pivots: Interior pivots at most, after insertions.
        density: Profile points inside each segment.
        k: Loci moved per proposal.
        step: Largest step size of a moved locus, as a share of ``max_i |B_i - A_i|``.
        step_min: Smallest step size, likewise; each move draws its size log-uniformly between.
        insert_every: Proposals between pivot insertions.
    """

    budget: int = 1000
    pivots: int = 3
    max_pivots: int = 12
    density: int = 4
    k: int = 2
    step: float = 0.5
    step_min: float = 0.005
    insert_every: int = 25

    def __post_init__(self) -> None:
        if self.budget < 1:
            raise InputError(f"a path budget of {self.budget} evaluations: expected at least 1")
        if min(self.pivots, self.density, self.k, self.insert_every) < 1 or self.max_pivots < self.pivots:
            raise InputError("pivots, density, k and insert_every must be at least 1, and max_pivots >= pivots")
        if not 0 < self.step_min <= self.step:
            raise InputError(f"path steps {self.step_min} to {self.step}: expected 0 < step_min <= step")

    def check_budget(self) -> None:
        """Refuses a budget too small for the straight path a search starts from.

        Raises:
            InputError: Saying how many evaluations the straight path needs.
        """
        straight = 2 + self.pivots + (self.pivots + 1) * self.density
        if self.budget < straight:
            raise InputError(f"a path budget of {self.budget} evaluations: the straight path alone needs {straight}")


@dataclass(frozen=True)
class Path:
    """A path found between two genomes, and its profile.

    Attributes:
        space: ``free`` or ``frozen``.
        pivots: The pivots, A first and B last, shape ``(n, genes)``.
        points: Every profile point in order (pivots and the points between), shape ``(m, genes)``.
        fitness: The profile: fitness at each point.
        evaluations: Evaluations the search asked for.
        proposals: Moves proposed.
        accepted: Moves kept.
    """

    space: str
    pivots: np.ndarray
    points: np.ndarray
    fitness: np.ndarray
    evaluations: int
    proposals: int
    accepted: int

    def arc_length(self) -> np.ndarray:
        """Each profile point's distance along the path from A, gene units."""
        return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(self.points, axis=0), axis=1))])


def segment_points(p: np.ndarray, q: np.ndarray, density: int) -> np.ndarray:
    """``density`` evenly spaced points strictly between ``p`` and ``q``."""
    t = np.arange(1, density + 1) / (density + 1)
    return p + t[:, None] * (q - p)


class _Search:
    def __init__(self, evaluator: Evaluator, a: np.ndarray, b: np.ndarray, space: str, s: PathSettings,
                 rng: np.random.Generator) -> None:
        self.ev, self.s, self.rng, self.space = evaluator, s, rng, space
        layout = evaluator.problem.layout
        morph = np.zeros(len(layout), dtype=bool)
        morph[layout.morphology_loci] = True
        self.morph = morph
        self.a, self.b = a, b
        self.length = norm(b - a)
        self.scale = float(np.max(np.abs(b - a)))
        gap = np.abs(b - a)[~morph]
        weights = gap + (gap.mean() if gap.any() else 1.0)
        self.weights = weights / weights.sum()
        t = np.linspace(0, 1, s.pivots + 2)
        self.t = list(t)  # each pivot's fraction of the way, for a frozen body
        self.pivots = [a + ti * (b - a) for ti in t]
        self.pivots[-1] = b  # B itself (a + (b - a) may differ in the last bit, and a chaotic fitness with it)
        self.used = 0
        self.segments: list[tuple[np.ndarray, np.ndarray]] = []  # per segment: points, fitness
        ends = self._fit([a, b])
        self.fa, self.fb = float(ends[0]), float(ends[1])
        self.pfit = [self.fa, *self._fit(self.pivots[1:-1]), self.fb]
        for i in range(len(self.pivots) - 1):
            self.segments.append(self._segment(i, self.pivots[i], self.pivots[i + 1]))

    def _fit(self, genomes: list[np.ndarray]) -> list[float]:
        self.used += len(genomes)
        return [e.fitness for e in self.ev.evaluate(genomes)] if genomes else []

    def _segment(self, i: int, p: np.ndarray, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        pts = segment_points(p, q, self.s.density)
        return pts, np.array(self._fit(list(pts)))

    def body(self, t: float) -> np.ndarray:
        return (1 - t) * self.a[self.morph] + t * self.b[self.morph]

    def dip(self) -> tuple[int, int]:
        """(segment, point) of the lowest profile point between pivots; point -1 means a pivot."""
        best = (np.inf, 0, -1)
        for i, (_, f) in enumerate(self.segments):
            j = int(np.argmin(f))
            if f[j] < best[0]:
                best = (float(f[j]), i, j)
        for i in range(1, len(self.pivots) - 1):
            if self.pfit[i] < best[0]:
                best = (self.pfit[i], i, -1)
        return best[1], best[2]

    def propose(self) -> bool:
        n_inner = len(self.pivots) - 2
        seg, point = self.dip()
        if self.rng.random() < 0.7:
            i = seg if point == -1 else (seg + (1 if point >= self.s.density / 2 else 0))
            i = min(max(i, 1), n_inner)
        else:
            i = int(self.rng.integers(1, n_inner + 1))
        new = self.pivots[i].copy()
        body = np.flatnonzero(self.morph)
        if self.space == "free" and body.size and self.rng.random() < 0.5:
            loci = self.rng.choice(body, size=min(self.s.k, body.size), replace=False)
        else:
            control = np.flatnonzero(~self.morph)
            loci = self.rng.choice(control, size=min(self.s.k, control.size), replace=False, p=self.weights)
        sigma = self.scale * float(np.exp(self.rng.uniform(np.log(self.s.step_min), np.log(self.s.step))))
        new[loci] = np.clip(new[loci] + self.rng.normal(0, sigma, size=loci.size), GENE_LOW, GENE_HIGH)
        cost = 1 + 2 * self.s.density
        if self.used + cost > self.s.budget:
            return False
        (f_new,) = self._fit([new])
        left = self._segment(i - 1, self.pivots[i - 1], new)
        right = self._segment(i, new, self.pivots[i + 1])
        old = min(self.pfit[i], self.segments[i - 1][1].min(), self.segments[i][1].min())
        if min(f_new, left[1].min(), right[1].min()) >= old:
            self.pivots[i], self.pfit[i] = new, f_new
            self.segments[i - 1], self.segments[i] = left, right
            return True
        return False

    def insert(self) -> None:
        seg, point = self.dip()
        if point == -1 or len(self.pivots) - 2 >= self.s.max_pivots:
            return
        cost = 2 * self.s.density
        if self.used + cost > self.s.budget:
            return
        pts, f = self.segments[seg]
        t = self.t[seg] + (point + 1) / (self.s.density + 1) * (self.t[seg + 1] - self.t[seg])
        new = pts[point].copy()  # a frozen body is already on the line between A's and B's (to rounding)
        self.pivots.insert(seg + 1, new)
        self.pfit.insert(seg + 1, float(f[point]))
        self.t.insert(seg + 1, t)
        left = self._segment(seg, self.pivots[seg], new)
        right = self._segment(seg + 1, new, self.pivots[seg + 2])
        self.segments[seg:seg + 1] = [left, right]

    def result(self, proposals: int, accepted: int) -> Path:
        points, fitness = [self.pivots[0]], [self.pfit[0]]
        for i, (pts, f) in enumerate(self.segments):
            points += [*list(pts), self.pivots[i + 1]]
            fitness += [*list(f), self.pfit[i + 1]]
        return Path(self.space, np.array(self.pivots), np.array(points), np.array(fitness), self.used, proposals,
                    accepted)


def points_on(p: np.ndarray, q: np.ndarray, density: int, spacing: float | None) -> int:
    """Points to sample strictly inside a segment: ``density``, or more to keep them ``spacing`` apart."""
    if spacing is None:
        return density
    return max(density, int(np.ceil(norm(q - p) / spacing)) - 1)


def remeasure(evaluator: Evaluator, path: Path, density: int, *, spacing: float | None = None) -> Path:
    """The same pivots, profiled afresh at ``density`` points per segment (none of them the search's own).

    With ``density`` coprime to the search's ``density + 1``, the new interior points fall between
    the old ones, so the barrier of the new profile is an honest estimate for the path, not one
    the search selected. With ``spacing`` (gene units), a long segment gets more points, at most
    that far apart, so that paths of long segments are not sampled more coarsely than others: a
    narrow valley crossed by a long segment is not skipped between its points.
    """
    points, fitness = [path.pivots[0]], []
    for p, q in zip(path.pivots[:-1], path.pivots[1:], strict=True):
        points += [*segment_points(p, q, points_on(p, q, density, spacing)), q]
    fitness = np.array([e.fitness for e in evaluator.evaluate(points)])
    return Path(path.space, path.pivots, np.array(points), fitness, path.evaluations + len(points), path.proposals,
                path.accepted)


def best_path(evaluator: Evaluator, a: np.ndarray, b: np.ndarray, *, space: str, settings: PathSettings | None = None,
              seed: int = 0) -> Path:
    """The highest path found from A to B on the settings' budget, with the body ``free`` or ``frozen``.

    Raises:
        InputError: On an unknown space, A equal to B, genomes the layout refuses, or a budget too
            small for the straight path.
    """
    if space not in ("free", "frozen"):
        raise InputError(f"path space {space!r}: expected free or frozen")
    s = settings or PathSettings()
    layout = evaluator.problem.layout
    a, b = layout.validate(a), layout.validate(b)
    if np.array_equal(a, b):
        raise InputError("A and B are the same genome: there is no path to find")
    s.check_budget()
    search = _Search(evaluator, a, b, space, s, np.random.default_rng(seed))
    proposals = accepted = 0
    while search.used + 1 + 2 * s.density <= s.budget:
        proposals += 1
        accepted += search.propose()
        if proposals % s.insert_every == 0:
            search.insert()
    return search.result(proposals, accepted)


def detection_evaluations(budget: int, replicates: int, *, measured: bool = False,
                          settings: PathSettings | None = None) -> tuple[int, int]:
    """The evaluations of one bypass detection: (path searches, profiles).

    Each search spends at most ``budget``. The straight segment's profile is counted exactly, each
    re-measured path at ``max_pivots + 1`` segments of ``2 * density + 2`` points: a true bound for
    the random search, and for the body search the length its paths take on the bypass family and
    the synthetic bypass (planned over spent 1.04-2.84 there, ``docs/budget.md``),
    so the plan calls it ``about``. ``measured``: the profiles are also taken on the measuring
    problem (``--measure-starts``).
    """
    s = settings or PathSettings(budget=budget)
    straight = s.pivots + 2 + (s.pivots + 1) * (2 * s.density + 1)
    path = (s.max_pivots + 1) * (2 * s.density + 2) + 1
    profiles = straight + replicates * 2 * path
    if measured:  # the straight segment and each frozen path once more, on the search's problem
        profiles += straight + replicates * path
    return 2 * replicates * budget, profiles
