"""Walks from many starts, in the full space and with morphology frozen, each summarised.

The control-only space of a start is the problem with every morphological locus held at that
start's body (:func:`landscape.freeze_morphology`), so a walk in it begins at the same genome as
its twin in the full space, and the two can be compared start by start. Replicates are what the
uncertainty is taken over: :func:`spread` gives the median of each measure over a space's walks
with a bootstrap confidence interval.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, replace
from typing import Any

import numpy as np

from analyses.projection.pca import fit_pca
from analyses.stats.bootstrap import median_interval
from analyses.walks.information import information_content
from analyses.walks.measures import autocorrelation, correlation_length, fitness_distance_correlation, neutrality
from analyses.walks.steps import Step
from analyses.walks.walk import Walk, adaptive_walk, random_walk, ridge_walk
from evolve.cache import EvaluationCache
from evolve.evaluator import Evaluator
from evolve.executors import Where
from landscape.errors import InputError
from landscape.problem import Problem
from landscape.seeds import derived_seed
from landscape.subspace import freeze_morphology

KINDS = ("random", "adaptive", "ridge")
SPACES = ("full", "control")


@dataclass(frozen=True)
class WalkSettings:
    """What every walk of a study does.

    Attributes:
        kind: ``random``, ``adaptive`` or ``ridge``.
        step: The move.
        length: Steps of a random walk, or accepted steps at most of a ridge walk.
        share: A ridge walk's threshold, as a share of its start's fitness.
        patience: Tries in a row an adaptive or ridge walk may fail before it stops.
        budget: Evaluations at most per walk.
        seed: The study's seed; walk ``r`` draws from ``(seed, r)``.
        batch: Candidates of an adaptive or ridge walk evaluated at once (the walk is the same
            for any batch; with workers, a batch of their number keeps them busy).
    """

    kind: str
    step: Step
    length: int = 200
    share: float = 0.9
    patience: int = 50
    budget: int = 10_000
    seed: int = 0
    batch: int = 1

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise InputError(f"walk kind {self.kind!r}: expected one of {', '.join(KINDS)}")
        if min(self.length, self.patience) < 1:
            raise InputError("a walk's length and patience must each be at least 1")
        if self.budget < 2:
            raise InputError(f"a budget of {self.budget} evaluations a walk: expected at least 2 (a start and a step)")


@dataclass(frozen=True)
class WalkSummary:
    """One walk's measures.

    Attributes:
        start: Where it started (``random 0``, or a store's run and individual).
        space: ``full`` or ``control``.
        kind: The walk's kind.
        steps: Accepted steps.
        evaluations: Evaluations it asked for.
        ended: Why it stopped.
        start_fitness: Fitness of its start.
        end_fitness: Fitness where it ended.
        best_fitness: The best fitness it stood on.
        r1: Autocorrelation at lag 1 (``None`` if undefined).
        correlation_length: ``-1 / ln |r(1)|`` (``None`` if undefined or infinite).
        h_max: Largest information content on the walk's order (``None`` under 3 genomes, and
            for an adaptive walk, which only rises).
        eps_s: Settling sensitivity, log10 (``None`` also where the walk is flat already at
            sensitivity 0, which flacco reports as -inf).
        m0: Partial information content at sensitivity 0.
        neutral_share: Share of its steps that left fitness unchanged.
        acceptance: Accepted steps over candidates tried.
        max_distance: Farthest it got from its start (Euclidean, gene units).
        final_distance: Distance from its start where it ended.
        plane_spread: Root of the variance of its genomes in the plane of their first two
            principal axes (gene units): how widely it roamed, not only how far (``None`` with
            fewer than 3 distinct genomes).
        fdc_to_start: Correlation of fitness with the distance from the start.
    """

    start: str
    space: str
    kind: str
    steps: int
    evaluations: int
    ended: str
    start_fitness: float
    end_fitness: float
    best_fitness: float
    r1: float | None
    correlation_length: float | None
    h_max: float | None
    eps_s: float | None
    m0: float | None
    neutral_share: float | None
    acceptance: float
    max_distance: float
    final_distance: float
    plane_spread: float | None
    fdc_to_start: float | None

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready."""
        return asdict(self)


def _finite(x: float) -> float | None:
    return float(x) if np.isfinite(x) else None


def _plane_spread(genomes: np.ndarray) -> float | None:
    if len(np.unique(genomes, axis=0)) < 3:
        return None
    xy = fit_pca(genomes).project(genomes)
    return float(np.sqrt(xy.var(axis=0).sum()))


def summarize(walk: Walk, start: str, space: str) -> WalkSummary:
    """A walk's measures (those a walk too short for them cannot give are ``None``)."""
    f = walk.fitness
    d = walk.distances()
    moved = d > 0
    ic = None
    if walk.kind != "adaptive" and walk.steps >= 2 and moved.all():  # an adaptive walk only rises: H is 0
        ic = information_content(f, d)
    dist = walk.distance_from_start()
    return WalkSummary(
        start=start, space=space, kind=walk.kind, steps=walk.steps, evaluations=walk.evaluations, ended=walk.ended,
        start_fitness=float(f[0]), end_fitness=float(f[-1]), best_fitness=float(f.max()),
        r1=_finite(autocorrelation(f, 1)[0]) if walk.steps >= 3 else None,
        correlation_length=_finite(correlation_length(f)) if walk.steps >= 3 else None,
        h_max=None if ic is None else ic.h_max,
        eps_s=None if ic is None or ic.eps_s is None or not np.isfinite(ic.eps_s) else ic.eps_s,
        m0=None if ic is None else ic.m0,
        neutral_share=neutrality(f).share if walk.steps >= 1 else None,
        acceptance=float(walk.steps / max(1, int(walk.tries.sum()))) if walk.steps else 0.0,
        max_distance=float(dist.max()), final_distance=float(dist[-1]), plane_spread=_plane_spread(walk.genomes),
        fdc_to_start=_finite(fitness_distance_correlation(walk.genomes, f, walk.genomes[0])),
    )


def walk_seed(seed: int, replicate: int) -> int:
    """The seed of walk ``replicate`` of a study seeded ``seed`` (independent streams)."""
    return derived_seed(seed, replicate)


def _one(evaluator: Any, genome: np.ndarray, s: WalkSettings, seed: int) -> Walk:
    if s.kind == "random":
        return random_walk(evaluator, genome, min(s.length, s.budget - 1), s.step, seed=seed)
    if s.kind == "adaptive":
        return adaptive_walk(evaluator, genome, s.step, seed=seed, patience=s.patience, budget=s.budget,
                             batch=s.batch)
    return ridge_walk(evaluator, genome, s.length, s.step, seed=seed, share=s.share, patience=s.patience,
                      budget=s.budget, batch=s.batch)


def run_walks(
    problem: Problem,
    starts: Sequence[tuple[str, np.ndarray]],
    settings: WalkSettings,
    *,
    spaces: Sequence[str] = SPACES,
    where: Where | None = None,
    cache: EvaluationCache | None = None,
    progress: Callable[[int], None] | None = None,
) -> list[tuple[WalkSummary, Walk]]:
    """One walk per start and space, start ``r`` seeded by :func:`walk_seed` ``(seed, r)`` in both spaces.

    Args:
        problem: The problem (its full space).
        starts: ``(label, genome)`` of each start, genomes of the full space.
        settings: What every walk does.
        spaces: ``full``, ``control`` (morphology frozen at the start's body), or both.
        where: Where evaluations run.
        cache: An evaluation cache shared by every walk (in memory if ``None``).
        progress: Called with 1 after each walk.

    Raises:
        InputError: On an unknown space, or ``control`` for a problem without morphological loci.
    """
    bad = [s for s in spaces if s not in SPACES]
    if bad:
        raise InputError(f"space {bad[0]!r}: expected full or control")
    if "control" in spaces and problem.layout.morphology_loci.size == 0:
        raise InputError(f"{problem.name} has no morphological locus, so no control-only space; use --space full")
    shared = cache if cache is not None else EvaluationCache(":memory:")
    out = []
    try:
        with Evaluator(problem, shared, where=where) as whole:
            for space in spaces:
                for r, (label, genome) in enumerate(starts):
                    g = problem.layout.validate(genome)
                    if space == "full":
                        walk = _one(whole, g, settings, walk_seed(settings.seed, r))
                    else:
                        sub = freeze_morphology(problem, g)
                        walk = _one(_Embedded(whole, sub), g[sub.free], settings, walk_seed(settings.seed, r))
                        # whole genomes, so both spaces' walks are written and compared locus by locus
                        walk = replace(walk, genomes=np.array([sub.embed(x) for x in walk.genomes]))
                    out.append((summarize(walk, label, space), walk))
                    if progress is not None:
                        progress(1)
    finally:
        if cache is None:
            shared.close()
    return out


class _Embedded:
    """A subspace evaluated through the whole problem's evaluator.

    One executor and one cache serve both spaces: a subspace's genome is scored as its
    embedding, which is what ``Subspace.evaluate`` does, so the bits are the same.
    """

    def __init__(self, whole: Evaluator, sub: Any) -> None:
        self.whole, self.problem = whole, sub

    def evaluate(self, genomes: Sequence[np.ndarray]) -> list[Any]:
        return self.whole.evaluate([self.problem.embed(g) for g in genomes])


_MEASURES = ("r1", "correlation_length", "h_max", "eps_s", "m0", "neutral_share", "acceptance", "max_distance",
             "plane_spread", "best_fitness", "steps")


def spread(summaries: Sequence[WalkSummary], *, seed: int = 0) -> dict[str, dict[str, float | int | None]]:
    """Per measure: the median over the walks, a 95 % bootstrap interval of it, and how many walks gave it.

    The interval is scipy's percentile bootstrap of the median (2000 resamples); with fewer than
    3 walks giving a measure it is ``None``; with all walks equal it is that value.
    """
    out: dict[str, dict[str, float | int | None]] = {}
    for name in _MEASURES:
        x = np.array([v for v in (getattr(s, name) for s in summaries) if v is not None], dtype=float)
        low, high = median_interval(x, seed)
        out[name] = {"median": float(np.median(x)) if len(x) else None, "low": low, "high": high, "walks": len(x)}
    return out
