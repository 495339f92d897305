"""Walks through a problem's space: random walks, adaptive walks and ridge walks.

Every walk works on any :class:`~landscape.problem.Problem` (a frozen-morphology
:class:`~landscape.subspace.Subspace` is a problem too, which is how a walk is kept to the
control-only space) and evaluates through an :class:`evolve.Evaluator`, so its evaluations are
cached and may run on a pool or on Dask with the same bits.

Each candidate genome is drawn from its own generator, seeded by ``(seed, step, try)``: a walk is
the same walk whether its candidates are evaluated one at a time or ``batch`` at a time, with or
without a budget (a batch evaluated ahead of need costs evaluations, which ``Walk.evaluations``
counts, but the budget counts only the candidates the walk consumed).

- A **random walk** accepts every step; its genomes do not depend on fitness, so they are all
  drawn first and evaluated in one batch.
- An **adaptive walk** is first-improvement hill climbing: from the current genome, candidates
  are tried in order and the first that is fitter is taken; the walk ends at a local optimum of
  the step operator, when ``patience`` candidates in a row were not fitter, or at ``budget``
  evaluations.
- A **ridge walk** takes the first candidate whose fitness stays at or above ``threshold`` (a
  share of the start's fitness, or a number) and ends when ``patience`` tries in a row fell
  below it, or at the step or evaluation limit. How far such walks get from where they start,
  with morphology frozen against free, is the random-walk test for a ridge that only the body's
  dimensions open (issue 13).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from analyses.walks.steps import Step
from evolve.evaluator import Evaluator
from landscape.errors import InputError
from landscape.seeds import stream


@dataclass(frozen=True)
class Walk:
    """One walk: the genomes it stood on, in order, and their fitness.

    Attributes:
        kind: ``random``, ``adaptive`` or ``ridge``.
        genomes: The accepted genomes, the start first, shape ``(steps + 1, n)``.
        fitness: Their fitness.
        tries: Candidates drawn for each accepted step (1 for a random walk): the acceptance
            rate of a ridge walk is ``steps / sum(tries)``.
        evaluations: Evaluations the walk asked for, those a batch evaluated ahead of need included.
        ended: Why it stopped: ``steps`` (its length), ``patience`` (no acceptable candidate in
            ``patience`` tries: for an adaptive walk, a local optimum of the step) or ``budget``.
        step: The step operator's settings.
        seed: The seed of its candidates.
    """

    kind: str
    genomes: np.ndarray
    fitness: np.ndarray
    tries: np.ndarray
    evaluations: int
    ended: str
    step: dict[str, Any]
    seed: int

    @property
    def steps(self) -> int:
        """Accepted steps."""
        return len(self.fitness) - 1

    def distances(self) -> np.ndarray:
        """Euclidean length of each accepted step, in gene units."""
        return np.linalg.norm(np.diff(self.genomes, axis=0), axis=1)

    def distance_from_start(self) -> np.ndarray:
        """Euclidean distance of every genome of the walk from its start."""
        return np.linalg.norm(self.genomes - self.genomes[0], axis=1)

    def to_rows(self) -> list[list[Any]]:
        """One row per genome: index, tries, fitness, then the genes (for CSV)."""
        tries = [0, *self.tries.tolist()]
        return [[i, tries[i], float(f), *map(float, g)] for i, (f, g) in enumerate(zip(self.fitness, self.genomes,
                                                                                        strict=True))]


def _candidate(step: Step, seed: int, i: int, j: int, genome: np.ndarray) -> np.ndarray:
    return step(stream(seed, i, j), genome)


def _fitness(evaluator: Any, genomes: Sequence[np.ndarray]) -> np.ndarray:
    return np.array([e.fitness for e in evaluator.evaluate(list(genomes))], dtype=float)


def _check(start: np.ndarray, evaluator: Evaluator, limit: int, name: str) -> np.ndarray:
    if limit < 1:
        raise InputError(f"a walk of {limit} {name}: expected at least 1")
    return evaluator.problem.layout.validate(start)


def random_walk(evaluator: Evaluator, start: np.ndarray, steps: int, step: Step, *, seed: int) -> Walk:
    """A walk of ``steps`` steps that accepts every step.

    Raises:
        InputError: On ``steps`` below 1, or a start the problem's layout refuses.
    """
    genome = _check(start, evaluator, steps, "steps")
    genomes = [genome]
    for i in range(steps):
        genomes.append(_candidate(step, seed, i, 0, genomes[-1]))
    fitness = _fitness(evaluator, genomes)
    return Walk("random", np.array(genomes), fitness, np.ones(steps, dtype=int), len(genomes), "steps",
                step.describe(), seed)


def _climb(evaluator: Evaluator, start: np.ndarray, step: Step, *, seed: int, accept: Any, steps: int,
           patience: int, budget: int, batch: int, kind: str, start_fitness: float | None = None) -> Walk:
    """The walk of adaptive and ridge walks; ``budget`` counts the candidates the walk consumed.

    A batch evaluates candidates ahead of need; those after the accepted one are not consumed
    (the next step draws its own), so they count in ``Walk.evaluations`` but not against the
    budget, and the walk is the same for any batch, budget or not.
    """
    genome = start
    fitness = float(_fitness(evaluator, [start])[0]) if start_fitness is None else start_fitness
    genomes, values, tries = [genome], [fitness], []
    consumed, asked, ended = 1, 1, "steps"
    for i in range(steps):
        j, taken = 0, None
        while taken is None and j < patience and consumed < budget:
            n = min(batch, patience - j, budget - consumed)
            cands = [_candidate(step, seed, i, j + t, genome) for t in range(n)]
            fits = _fitness(evaluator, cands)
            asked += n
            for t in range(n):
                consumed += 1
                if accept(fits[t], fitness):
                    taken = (cands[t], float(fits[t]), j + t + 1)
                    break
            j += n
        if taken is None:
            ended = "patience" if j >= patience else "budget"
            break
        genome, fitness, n_tries = taken
        genomes.append(genome)
        values.append(fitness)
        tries.append(n_tries)
        if consumed >= budget:
            ended = "budget"
            break
    return Walk(kind, np.array(genomes), np.array(values), np.array(tries, dtype=int), asked, ended,
                step.describe(), seed)


def adaptive_walk(evaluator: Evaluator, start: np.ndarray, step: Step, *, seed: int, patience: int = 50,
                  budget: int = 10_000, batch: int = 1) -> Walk:
    """First-improvement hill climbing by ``step`` from ``start``.

    Args:
        evaluator: Evaluates the candidates (its problem is the space walked).
        start: The first genome.
        step: The move.
        seed: Seeds every candidate.
        patience: Candidates in a row that may fail to improve before the walk stops at a local
            optimum of the step.
        budget: Evaluations at most, the start's included.
        batch: Candidates evaluated at once (the walk is the same for any batch).

    Returns:
        The walk; its ``steps`` is the length to the local optimum.

    Raises:
        InputError: On a patience or budget below 1, or a start the layout refuses.
    """
    genome = _check(start, evaluator, min(patience, budget), "tries or evaluations")
    return _climb(evaluator, genome, step, seed=seed, accept=lambda f, current: f > current, steps=budget,
                  patience=patience, budget=budget, batch=batch, kind="adaptive")


def ridge_walk(evaluator: Evaluator, start: np.ndarray, steps: int, step: Step, *, seed: int,
               share: float | None = 0.9, threshold: float | None = None, patience: int = 50,
               budget: int = 10_000, batch: int = 1) -> Walk:
    """A walk that takes only steps whose fitness stays at or above a threshold.

    Args:
        evaluator: Evaluates the candidates.
        start: The first genome.
        steps: Accepted steps at most.
        step: The move.
        seed: Seeds every candidate.
        share: The threshold as a share of the start's fitness (used unless ``threshold`` is
            given); for a start of negative fitness the share is taken of its size below zero.
        threshold: The threshold as a fitness.
        patience: Tries in a row below the threshold before the walk stops.
        budget: Evaluations at most, the start's included.
        batch: Candidates evaluated at once (the walk is the same for any batch).

    Raises:
        InputError: On steps, patience or budget below 1, or a start the layout refuses.
    """
    genome = _check(start, evaluator, min(steps, patience, budget), "steps, tries or evaluations")
    f0 = float(_fitness(evaluator, [genome])[0])
    if threshold is None:
        if share is None:
            raise InputError("a ridge walk needs a threshold or a share of the start's fitness")
        threshold = f0 * share if f0 >= 0 else f0 * (2 - share)
    bar = float(threshold)
    walk = _climb(evaluator, genome, step, seed=seed, accept=lambda f, current: f >= bar, steps=steps,
                  patience=patience, budget=budget, batch=batch, kind="ridge", start_fitness=f0)
    return walk
