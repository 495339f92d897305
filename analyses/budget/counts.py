"""The evaluations each analysis asks for, counted from its settings before it runs.

Exact where the count is fixed (random walks, a plane's grid), a bound where a search or the
store decides (climbs that stop early, clones the GA does not simulate).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any


def walk_evaluations(kind: str, length: int, budget: int, patience: int, batch: int) -> int:
    """The evaluations one walk asks for: exactly for a random walk, at most for an adaptive or ridge one.

    A climb's step asks for at most ``patience`` candidates, and a batch evaluates at most
    ``batch - 1`` candidates beyond the one a step takes (``analyses.walks.walk``).
    """
    if kind == "random":
        return min(length, budget - 1) + 1
    steps = budget if kind == "adaptive" else length
    return min(1 + steps * patience, budget + (batch - 1) * min(steps, budget - 1))


def lon_evaluations(runs: int, budget: int, patience: int, basin: Any = None) -> int:
    """The evaluations of one space's LON sample (at most): every run's budget, and the basin identity's segments.

    A run finds at most ``budget // (patience + 1) + 1`` optima (each climb ends after ``patience``
    failures), and each optimum is tested against at most ``basin.neighbours`` others at
    ``basin.points`` points a segment.
    """
    out = runs * budget
    if basin is not None:
        out += runs * (budget // (patience + 1) + 1) * basin.neighbours * basin.points
    return out


def ga_evaluations(generations: int, population: int, elites: int, done: int) -> int:
    """Individuals a run still breeds: generation 0 if not evaluated, then ``population - elites`` a generation.

    Clones take the run's evaluation, so a run simulates at most that.
    """
    return (population if done < 0 else 0) + (generations - max(done, 0)) * (population - elites)


def smoothing_evaluations(genomes: int, neighbours: int, starts: Sequence[int]) -> int:
    """A smoothing study's: each genome and its neighbours under each K, an evaluation over K starts counted K."""
    return genomes * (neighbours + 1) * sum(sorted(set(starts)))
