"""The smoothed chaos of one study: how far final bests' fitness moves under steps of 1e-4, at 1 start and at K.

The biped's single-start fitness is chaotic near its optima, and the project's landscape analyses
score it over K leaned starts to smooth it (``SimConfig.starts``, :mod:`analyses.walks.smoothing`).
Whether that holds on a second engine is a conclusion of its own: every final best of the shared
run sets gets ``neighbours`` Gaussian steps of ``sigma`` on every locus and ``neighbours`` one-gene
steps (:func:`analyses.bench.chaos.one_gene_step`, as ``bench --part chaos`` draws them), each scored
at one start and over ``starts``; a best's spread is the median |f(step) - f(best)| at that K. The
conclusion "smoothing tempers the chaos" is a one-sided Wilcoxon signed-rank over the bests, the
single-start Gaussian spread above the smoothed one, with r_rb and its interval. The steps come from
``(seed, run's seed)``, so a run gets the same steps whatever else is measured.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from analyses.bench.chaos import one_gene_step
from analyses.replication.collect import ArchivedRun
from analyses.stats import PairedComparison, compare_pairs, median_interval
from analyses.walks.smoothing import smoothed
from analyses.walks.steps import GaussianStep
from evolve.cache import EvaluationCache
from evolve.evaluator import Evaluator
from evolve.executors import Where
from landscape.registry import rebuild
from landscape.seeds import stream


@dataclass(frozen=True)
class ChaosSettings:
    """What the chaos measures.

    Attributes:
        starts: The smoothed landscape's starts K (the replication's re-scoring takes 5).
        neighbours: Steps of each kind around each final best.
        sigma: The step: Gaussian standard deviation a locus, and the one-gene step's size.
        seed: Seed of the steps.
    """

    starts: int = 5
    neighbours: int = 8
    sigma: float = 1e-4
    seed: int = 0

    def evaluations(self, bests: int) -> tuple[int, int]:
        """``(evaluations, simulations)`` for ``bests`` final bests (an evaluation over K starts counts K)."""
        points = bests * (1 + 2 * self.neighbours)
        return 2 * points, points * (1 + self.starts)


@dataclass(frozen=True)
class BestChaos:
    """One final best's spreads, ul.

    Attributes:
        label: Its set.
        seed: Its run's seed.
        gaussian: Median |fitness change| under the Gaussian steps, at 1 start then at K.
        one_gene: The same under the one-gene steps.
    """

    label: str
    seed: int
    gaussian: tuple[float, float]
    one_gene: tuple[float, float]


@dataclass(frozen=True)
class StudyChaos:
    """One study's chaos.

    Attributes:
        settings: How it was measured.
        bests: One a final best, in the study's order.
        test: Single-start Gaussian spread above the smoothed one (None under 2 bests).
        evaluations: Genomes asked for.
        simulated: Of those, simulated this time (the rest came from the cache).
    """

    settings: ChaosSettings
    bests: tuple[BestChaos, ...]
    test: PairedComparison | None
    evaluations: int
    simulated: int = 0

    def medians(self) -> dict[str, Any]:
        """Median spread over bests with its bootstrap interval, by kind of step and K."""
        out: dict[str, Any] = {}
        for kind in ("gaussian", "one_gene"):
            for i, k in enumerate((1, self.settings.starts)):
                values = [getattr(b, kind)[i] for b in self.bests]
                low, high = median_interval(values, seed=self.settings.seed) if len(values) >= 3 else (None, None)
                out[f"{kind}_{k}"] = {"median": float(np.median(values)) if values else None, "low": low,
                                      "high": high}
        return out


def _spreads(ev: Evaluator, points: list[np.ndarray], neighbours: int) -> tuple[float, float]:
    f = np.array([e.fitness for e in ev.evaluate(points)], dtype=float)
    gaussian, one_gene = f[1:1 + neighbours], f[1 + neighbours:]
    return float(np.median(np.abs(gaussian - f[0]))), float(np.median(np.abs(one_gene - f[0])))


def study_chaos(runs: Sequence[ArchivedRun], settings: ChaosSettings, cache: EvaluationCache,
                where: Where | None = None) -> StudyChaos:
    """Every final best's spreads at 1 start and at ``settings.starts``, and the test that smoothing tempers them."""
    s = settings
    gaussian = GaussianStep(s.sigma)
    groups: dict[str, tuple[Any, list[tuple[ArchivedRun, list[np.ndarray]]]]] = {}
    for run in runs:
        rng = stream(s.seed, run.seed)
        g = np.asarray(run.genome, dtype=float)
        points = [g, *(gaussian(rng, g) for _ in range(s.neighbours)),
                  *(one_gene_step(rng, g, s.sigma) for _ in range(s.neighbours))]
        problem = rebuild(run.problem)
        groups.setdefault(json.dumps(run.problem, sort_keys=True), (problem, []))[1].append((run, points))
    measured: dict[int, BestChaos] = {}
    evaluations = simulated = 0
    for problem, chosen in groups.values():
        with Evaluator(problem, cache, where=where) as raw, Evaluator(smoothed(problem, s.starts), cache,
                                                                       where=where) as smooth:
            for run, points in chosen:
                g1, o1 = _spreads(raw, points, s.neighbours)
                gk, ok = _spreads(smooth, points, s.neighbours)
                measured[id(run)] = BestChaos(run.label, run.seed, (g1, gk), (o1, ok))
                evaluations += 2 * len(points)
            simulated += raw.simulated + smooth.simulated
    bests = tuple(measured[id(r)] for r in runs)
    test = None
    if len(bests) >= 2:
        test = compare_pairs([b.gaussian[0] for b in bests], [b.gaussian[1] for b in bests],
                             names=("single start", f"{s.starts} starts"), alternative="greater", seed=s.seed)
    return StudyChaos(s, bests, test, evaluations, simulated)
