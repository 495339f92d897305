"""How many starts smooth the biped enough: the spread of fitness under tiny steps, against K.

The biped's single-start fitness is chaotic near its optima: a Gaussian step of 1e-4 a locus can
move an evolved genome by several ul, so every path between two genomes shows barriers at every
resolution. Scoring each genome by the lower median of K leaned starts (``SimConfig.starts``)
smooths it at K times the cost. K is chosen by measuring what it buys: for each of a set of
genomes (final bests, say), the same ``neighbours`` Gaussian steps of ``sigma`` are scored under
each K, and the median |f(neighbour) - f(genome)| is the genome's spread at that K. Over genomes
the median spread and its bootstrap interval show how the spread shrinks with K. The suggested K
is where it stops shrinking: the smallest K whose median *relative* spread (spread over the
genome's own K-start score, since smoothing lowers the scores too) is within ``plateau``
(default 1.25) times that of the largest K measured. More starts than that buy little for their
cost; if the spread still falls at the largest K, that K is suggested and more should be measured.

The neighbours are drawn once, from ``(seed, genome index)``, so every K scores the same genomes
and the comparison is paired.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from analyses.stats.bootstrap import median_interval
from analyses.walks.steps import GaussianStep
from evolve.cache import MEMORY, EvaluationCache
from evolve.evaluator import Evaluator
from evolve.executors import Where
from landscape.errors import InputError
from landscape.problem import Problem, Smoothable
from landscape.seeds import stream


def smoothed(problem: Problem, starts: int | None) -> Problem:
    """The problem scored over ``starts`` starts (the biped's ``SimConfig.starts``), for a smoothed landscape.

    The biped's single-start fitness is chaotic; scoring each genome by the lower median of K
    leaned starts smooths it at K times the cost. ``None`` leaves the problem as it is.

    Raises:
        InputError: For a problem that has no starts (not :class:`~landscape.problem.Smoothable`).
    """
    if starts is None:
        return problem
    if not isinstance(problem, Smoothable):
        raise InputError(f"--starts smooths the biped's fitness; {problem.name} has no starts")
    if starts < 1:
        raise InputError(f"--starts {starts}: expected 1 or more")
    return problem.with_starts(starts)


@dataclass(frozen=True)
class SmoothingLevel:
    """The spread at one K, over the genomes.

    Attributes:
        k: Starts per evaluation.
        median_spread: Median over genomes of each genome's median |delta f| per step, ul.
        low: 95 % percentile-bootstrap interval of that median, low end (None under 3 genomes).
        high: Its high end.
        relative_spread: Median over genomes of (median |delta f|) / |f(genome)|.
        median_fitness: Median over genomes of the genome's own K-start score.
        simulations: Simulations spent at this K (K per evaluation).
    """

    k: int
    median_spread: float
    low: float | None
    high: float | None
    relative_spread: float
    median_fitness: float
    simulations: int


@dataclass(frozen=True)
class SmoothingSettings:
    """What a smoothing study measures; ``landscape smoothing``'s flags take their defaults from these fields.

    Attributes:
        starts: The start counts K to compare.
        sigma: The Gaussian step a locus.
        neighbours: Steps scored around each genome.
        plateau: How close to the largest K's relative spread the suggested K must come.
        seed: Seed of the steps.
    """

    starts: tuple[int, ...] = (1, 3, 5, 9)
    sigma: float = 1e-4
    neighbours: int = 8
    plateau: float = 1.25
    seed: int = 0

    def plan(self, genomes: Sequence[tuple[str, Any, np.ndarray]], where: Where) -> Any:
        """Each genome and its neighbours under each K (an evaluation over K starts counts K), timed on the genomes."""
        from analyses.budget.counts import smoothing_evaluations
        from analyses.budget.plan import Part, make_plan

        per_problem: dict[str, tuple[Any, list[np.ndarray]]] = {}
        for _, problem, genome in genomes:
            smoothed(problem, max(self.starts))  # a problem without starts is refused before the plan
            per_problem.setdefault(json.dumps(problem.describe(), sort_keys=True), (problem, []))[1].append(genome)
        parts = [Part(problem, smoothing_evaluations(len(chosen), self.neighbours, self.starts), chosen)
                 for problem, chosen in per_problem.values()]
        return make_plan("smoothing", parts, where, bound="at most",
                         timed_on="the final bests (an evaluation over K starts counted as K)")

    def run(self, genomes: Sequence[tuple[str, Any, np.ndarray]], *, where: Where | None = None,
            cache: EvaluationCache | str = MEMORY) -> SmoothingStudy:
        """The study of these genomes (:func:`smoothing_study`)."""
        return smoothing_study(genomes, self.starts, sigma=self.sigma, neighbours=self.neighbours,
                               plateau=self.plateau, seed=self.seed, where=where, cache=cache)


@dataclass(frozen=True)
class SmoothingStudy:
    """How the spread shrinks with K, and the K it suggests.

    Attributes:
        sigma: The Gaussian step, gene units a locus.
        neighbours: Steps scored around each genome.
        plateau: How close to the largest K's relative spread the suggested K must come.
        levels: One per K, in increasing K.
        per_genome: ``(label, k, fitness, median |delta f|)`` for each genome and K.
        suggested: The smallest K whose median relative spread is at most ``plateau`` times the
            largest K's (None with a single K measured).
    """

    sigma: float
    neighbours: int
    plateau: float
    levels: tuple[SmoothingLevel, ...]
    per_genome: tuple[tuple[str, int, float, float], ...]
    suggested: int | None

    @property
    def plateaued(self) -> bool:
        """Whether a K short of the largest measured already reaches the plateau."""
        return self.suggested is not None and self.suggested < max(lv.k for lv in self.levels)

    def to_dict(self) -> dict[str, Any]:
        """Plain data for JSON."""
        return {"plateaued": self.plateaued, "sigma": self.sigma, "neighbours": self.neighbours,
                "plateau": self.plateau, "suggested": self.suggested,
                "levels": [asdict(level) for level in self.levels],
                "per_genome": [dict(zip(("genome", "k", "fitness", "spread"), row, strict=True))
                               for row in self.per_genome]}


def smoothing_study(genomes: Sequence[tuple[str, Any, np.ndarray]], ks: Sequence[int], *,
                    sigma: float = SmoothingSettings.sigma, neighbours: int = SmoothingSettings.neighbours,
                    plateau: float = SmoothingSettings.plateau, seed: int = SmoothingSettings.seed,
                    where: Where | None = None, cache: EvaluationCache | str = MEMORY) -> SmoothingStudy:
    """Scores each genome and its neighbours under each K and summarises the spread.

    Args:
        genomes: ``(label, problem, genome)``: each genome with the biped it evolved on (any
            config; its ``starts`` is replaced by each K), so final bests of several run sets
            can be pooled.
        ks: The start counts to compare (1 is the single-start landscape the GA climbs).
        sigma: The Gaussian step a locus.
        neighbours: Steps around each genome.
        plateau: How close to the largest K's relative spread the suggested K must come.
        seed: Seed of the steps.
        where: Where the simulations run.
        cache: The evaluation cache (keyed by problem, so each K has its own entries).

    Raises:
        InputError: For an empty genome list or K list, K < 1, or a problem other than the biped.
    """
    if not genomes:
        raise InputError("the smoothing study needs at least one genome")
    if not ks or min(ks) < 1:
        raise InputError(f"starts {list(ks)}: expected one or more counts, each at least 1")
    if neighbours < 1:
        raise InputError(f"{neighbours} neighbours: expected at least 1")
    ks = sorted(set(ks))
    step = GaussianStep(sigma)
    points: dict[str, tuple[Any, list[tuple[int, list[np.ndarray]]]]] = {}
    for index, (_, problem, genome) in enumerate(genomes):
        rng = stream(seed, index)
        g = np.asarray(genome, dtype=float)
        key = json.dumps(problem.describe(), sort_keys=True)
        points.setdefault(key, (problem, []))[1].append((index, [g] + [step(rng, g) for _ in range(neighbours)]))
    levels, per_genome = [], []
    for k in ks:
        fitness = np.empty((len(genomes), neighbours + 1))
        for problem, chosen in points.values():
            with Evaluator(smoothed(problem, k), cache, where=where) as ev:
                got = [e.fitness for e in ev.evaluate([x for _, near in chosen for x in near])]
            for n, (index, _) in enumerate(chosen):
                fitness[index] = got[n * (neighbours + 1):(n + 1) * (neighbours + 1)]
        spreads = np.median(np.abs(fitness[:, 1:] - fitness[:, :1]), axis=1)
        relative = spreads / np.maximum(np.abs(fitness[:, 0]), 1e-12)
        low, high = median_interval(spreads, seed)
        levels.append(SmoothingLevel(k, float(np.median(spreads)), low, high, float(np.median(relative)),
                                     float(np.median(fitness[:, 0])), k * fitness.size))
        per_genome += [(label, k, float(f), float(sp)) for (label, _, _), f, sp in
                       zip(genomes, fitness[:, 0], spreads, strict=True)]
    return SmoothingStudy(sigma, neighbours, plateau, tuple(levels), tuple(per_genome), suggest(levels, plateau))


def suggest(levels: Sequence[SmoothingLevel], plateau: float = 1.25) -> int | None:
    """The smallest K whose median relative spread is within ``plateau`` times the largest K's.

    None with fewer than two K measured: a plateau needs something to compare with.
    """
    ordered = sorted(levels, key=lambda lv: lv.k)
    if len(ordered) < 2:
        return None
    floor = ordered[-1].relative_spread
    return next(lv.k for lv in ordered if lv.relative_spread <= plateau * floor)


def smoothing_table(study: SmoothingStudy) -> str:
    """The spread at each K, with its interval, and the K suggested."""
    lines = [f"{len(study.per_genome) // len(study.levels)} final bests, {study.neighbours} Gaussian steps of "
             f"{study.sigma:g} each; spread = median |f(step) - f(genome)|, median over the genomes [95 % bootstrap "
             "interval]",
             f"{'K':>3}  {'spread (ul)':>26}  {'spread/fitness':>14}  {'fitness':>8}  {'simulations':>11}"]
    for lv in study.levels:
        ci = "" if lv.low is None else f" [{lv.low:.3g}, {lv.high:.3g}]"
        lines.append(f"{lv.k:>3}  {f'{lv.median_spread:.3g}{ci}':>26}  {lv.relative_spread:>14.3g}  "
                     f"{lv.median_fitness:>8.3g}  {lv.simulations:>11}")
    if study.plateaued:
        lines.append(f"suggested K: {study.suggested} (the smallest K whose relative spread is within "
                     f"{study.plateau:g} times the largest K's)")
    else:
        lines.append("suggested K: none yet (the spread may still shrink at the largest K: measure larger K)"
                     if study.suggested else "suggested K: none (measure two K or more)")
    return "\n".join(lines)


def final_best_genomes(paths: Sequence[str], run_set: int | None = None) -> list[tuple[str, Any, np.ndarray]]:
    """``(label, problem, genome)`` of every run's final best in the stores (of ``run_set``'s runs, if given).

    Raises:
        InputError: If no run holds an evaluated generation.
    """
    from analyses.selection import final_bests, open_lineage

    genomes = []
    for path in paths:
        with open_lineage(path, run_set) as lin:
            for best in final_bests(lin):
                genomes.append((f"{path} id {best.id}", lin.rebuild(best.run), best.genome))
    if not genomes:
        raise InputError(f"{', '.join(paths)}: no run holds an evaluated generation; evolve first")
    return genomes
