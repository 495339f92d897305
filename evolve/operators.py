"""The GA's operators as small pure functions of a numpy ``Generator`` and arrays."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from landscape.genome import GENE_HIGH, GENE_LOW


def tournament(rng: np.random.Generator, fitness: np.ndarray, size: int) -> int:
    """Index of the fittest of ``size`` entries drawn uniformly with replacement.

    Ties go to the entry drawn first, so the result depends only on the draws.
    """
    picks = rng.integers(0, len(fitness), size=size)
    return int(picks[int(np.argmax(fitness[picks]))])


def one_point_crossover(
    rng: np.random.Generator, first: np.ndarray, second: np.ndarray
) -> tuple[np.ndarray, np.ndarray, int]:
    """Swaps the tails of two genomes after a uniform cut point.

    Returns:
        ``(child_a, child_b, point)``: ``child_a`` is ``first[:point]`` then ``second[point:]``,
        ``child_b`` the reverse; ``point`` lies in ``1 .. n - 1``.
    """
    n = len(first)
    point = int(rng.integers(1, n)) if n > 1 else 0
    a = np.concatenate([first[:point], second[point:]])
    b = np.concatenate([second[:point], first[point:]])
    return a, b, point


@dataclass(frozen=True)
class Mutation:
    """One point mutation: locus, the gene before, the gene after."""

    locus: int
    old: float
    new: float


def mutate(rng: np.random.Generator, genome: np.ndarray, mean: float) -> tuple[np.ndarray, list[Mutation]]:
    """Random replacement: each locus gets a new uniform gene with probability ``mean / n``.

    A mutant that drew no mutation gets one at a uniformly chosen locus (see ``GAConfig``).

    Returns:
        The mutant and its mutations, by ascending locus.
    """
    n = len(genome)
    hit = np.flatnonzero(rng.random(n) < min(1.0, mean / n))
    if hit.size == 0:
        hit = np.array([int(rng.integers(0, n))])
    new = rng.uniform(GENE_LOW, GENE_HIGH, size=hit.size)
    child = genome.copy()
    child[hit] = new
    return child, [Mutation(int(i), float(genome[i]), float(v)) for i, v in zip(hit, new, strict=True)]
