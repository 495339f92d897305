"""Settings of the paper's genetic algorithm."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields
from typing import Any


@dataclass(frozen=True)
class GAConfig:
    """The GA of Bongard & Paul (2001), section 2; the defaults are the paper's.

    Each generation keeps the ``elites`` fittest individuals unchanged (they are not evaluated
    again), and fills the rest of the population with ``2 * crossover_pairs`` children of
    one-point crossings and ``mutants`` mutated copies. Every parent is drawn by a tournament of
    ``tournament`` among the elites.

    Attributes:
        population: Individuals per generation (300).
        generations: Generations after the initial one (299: the paper's 300 generations count the
            initial population, so a full run evaluates 300 + 299 * 150 = 45,150 individuals).
        elites: Survivors per generation (150).
        crossover_pairs: Pairwise one-point crossings per generation (38, giving 76 children).
        mutants: Mutated copies per generation (74).
        tournament: Tournament size (3).
        mutations_mean: Mean point mutations per mutant (5): each locus is replaced, by a new
            uniform gene in [-1, 1], with probability ``mutations_mean / genome_length``; a mutant
            that drew none gets one at a uniformly chosen locus, so no mutant is a clone. The
            realised mean is therefore ``L p + (1 - p) ** L`` with ``p = min(1, mean / L)`` on
            ``L`` loci (5.005 for the paper's 5 on 63 loci, 1.36 for 1): the paper's "on average
            five" is kept as its operator, not rescaled, so every store resumes exactly as it began.
        reuse_clones: A child whose genome the run has already evaluated (a crossover of an elite
            with itself, or at a point where the parents agree) takes that evaluation instead of
            being simulated again; it is still logged as its own individual. Fitness is
            deterministic, so the store is bit for bit the one that re-simulating would write; only
            the time differs. Stores written before this setting read it as ``False``
            (:data:`LEGACY_GA_VALUES`), so their cost models count what they simulated.
    """

    population: int = 300
    generations: int = 299
    elites: int = 150
    crossover_pairs: int = 38
    mutants: int = 74
    tournament: int = 3
    mutations_mean: float = 5.0
    reuse_clones: bool = True

    def __post_init__(self) -> None:
        if self.population < 4:
            raise ValueError(f"population is {self.population}; expected at least 4")
        if self.generations < 0:
            raise ValueError(f"generations is {self.generations}; expected 0 or more")
        if not 1 <= self.elites < self.population:
            raise ValueError(f"elites is {self.elites}; expected 1 to population - 1")
        if self.crossover_pairs < 0 or self.mutants < 0:
            raise ValueError("crossover_pairs and mutants must not be negative")
        if self.elites + 2 * self.crossover_pairs + self.mutants != self.population:
            raise ValueError(
                f"elites + 2 * crossover_pairs + mutants = {self.elites + 2 * self.crossover_pairs + self.mutants}; "
                f"it must equal the population ({self.population})"
            )
        if self.tournament < 1:
            raise ValueError(f"tournament is {self.tournament}; expected at least 1")
        if not (math.isfinite(self.mutations_mean) and self.mutations_mean > 0):
            raise ValueError(f"mutations_mean is {self.mutations_mean}; expected a positive finite number")

    @classmethod
    def scaled(cls, population: int, **overrides: Any) -> GAConfig:
        """The paper's proportions for another population size.

        Half the population survives; 38/300 of it is crossover pairs (rounded); mutants fill
        the rest. Any field can be overridden; if elites or pairs are, mutants follow.
        """
        elites = overrides.pop("elites", population // 2)
        most = max(0, (population - elites) // 2)
        if "crossover_pairs" in overrides and overrides["crossover_pairs"] > most:
            raise ValueError(f"crossover_pairs is {overrides['crossover_pairs']}; population {population} with "
                             f"{elites} elites has room for at most {most} (2 children each)")
        pairs = min(overrides.pop("crossover_pairs", round(population * 38 / 300)), most)
        mutants = overrides.pop("mutants", population - elites - 2 * pairs)
        return cls(population=population, elites=elites, crossover_pairs=pairs, mutants=mutants, **overrides)

    @property
    def evaluations(self) -> int:
        """Evaluations in a whole run: the initial population, then the new individuals of each generation."""
        return self.population + self.generations * (self.population - self.elites)

    def to_dict(self) -> dict[str, Any]:
        """The settings as JSON-ready values."""
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> GAConfig:
        """Rebuilds a stored config; a key it lacks takes the value it meant before it existed.

        Raises:
            ValueError: On a key that is not a setting.
        """
        known = {f.name for f in fields(cls)}
        unknown = set(data) - known
        if unknown:
            raise ValueError(f"unknown GA settings {sorted(unknown)}; expected some of {sorted(known)}")
        return cls(**{**LEGACY_GA_VALUES, **data})



LEGACY_GA_VALUES: dict[str, Any] = {"reuse_clones": False}
"""Settings added after stores were first written, with the value a stored config without them meant."""

