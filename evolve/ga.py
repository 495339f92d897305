"""The paper's genetic algorithm, as ask and tell over a population, and its run into a lineage store.

Generation 0 is ``population`` uniform random genomes. Each later generation keeps the
``elites`` fittest of the previous one (not evaluated again) and breeds the rest from them:
``crossover_pairs`` one-point crossings, then ``mutants`` mutated copies, every parent picked by
a tournament among the elites. Generation ``g`` of run ``r`` draws all its random numbers from
``SeedSequence(seed, spawn_key=(r, g))``, and breeds from the elites its sink gives back, so a run
stopped after any generation resumes to exactly the lineage it would have had.

:class:`GeneticAlgorithm` is pure: :meth:`~GeneticAlgorithm.ask` breeds a generation's children
from its parents, :meth:`~GeneticAlgorithm.tell` takes their evaluations and gives the
:class:`Generation`. :func:`evolve_into` drives it generation by generation into a :class:`Sink`; the
lineage store's is :class:`evolve.lineage_sink.LineageSink` (all of the SQL), which
:func:`evolve.runs.evolve_runs` feeds, and :func:`evolve_run` evolves one run of a store.
"""

from __future__ import annotations

import sqlite3
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np

from evolve.config import GAConfig
from evolve.executors import Executor
from evolve.lineage_sink import LineageSink
from evolve.operators import Mutation, mutate, one_point_crossover, tournament
from evolve.records import gait_to_dict, genome_to_blob
from evolve.store import NewIndividual
from landscape.evaluation import Evaluation
from landscape.genome import GenomeLayout
from landscape.seeds import spawned


def generation_rng(seed: int, run: int, generation: int) -> np.random.Generator:
    """The random stream of one generation of one run."""
    return spawned(seed, run, generation)


@dataclass(frozen=True)
class Offspring:
    """A bred genome and how it was made (before evaluation)."""

    origin: str
    parent1: int | None
    parent2: int | None
    crossover_point: int | None
    genome: np.ndarray
    mutations: tuple[Mutation, ...] = ()


def breed(
    rng: np.random.Generator, ids: list[int], genomes: np.ndarray, fitness: np.ndarray, ga: GAConfig
) -> list[Offspring]:
    """The new individuals of one generation, bred from the elites.

    Args:
        rng: The generation's random stream.
        ids: Elite ids, fittest first.
        genomes: Elite genomes, one per row, in the same order.
        fitness: Elite fitnesses, in the same order.
        ga: The GA settings.
    """
    out: list[Offspring] = []
    for _ in range(ga.crossover_pairs):
        i = tournament(rng, fitness, ga.tournament)
        j = tournament(rng, fitness, ga.tournament)
        a, b, point = one_point_crossover(rng, genomes[i], genomes[j])
        out.append(Offspring("crossover", ids[i], ids[j], point, a))
        out.append(Offspring("crossover", ids[j], ids[i], point, b))
    for _ in range(ga.mutants):
        i = tournament(rng, fitness, ga.tournament)
        child, muts = mutate(rng, genomes[i], ga.mutations_mean)
        out.append(Offspring("mutation", ids[i], None, None, child, tuple(muts)))
    return out


@dataclass(frozen=True)
class GenerationStats:
    """What the progress bar (and ``landscape bench``) sees after each generation.

    ``evaluations`` counts the individuals born, ``simulated`` those simulated (the rest were
    clones that took an evaluation the run already had); ``seconds`` is the evaluation wall time;
    ``checkpoint_seconds`` the time to copy the generation into the ``.db`` file.
    """

    run: int
    generation: int
    best: float
    mean: float
    evaluations: int
    seconds: float
    checkpoint_seconds: float
    simulated: int


def _evaluate(executor: Executor, bred: list[Offspring],
              known: dict[bytes, Evaluation] | None) -> tuple[list[Evaluation], int]:
    """The evaluations of a generation's children, and how many were simulated.

    With ``known`` (``GAConfig.reuse_clones``), a child whose genome the run has evaluated, or that
    repeats a sibling, takes that evaluation; each distinct new genome is simulated once, and
    ``known`` learns it. Without it, every child is simulated, as stores before the setting were.
    """
    if known is None:
        return executor.map([b.genome for b in bred]), len(bred)
    blobs = [genome_to_blob(b.genome) for b in bred]
    todo: dict[bytes, np.ndarray] = {}
    for blob, b in zip(blobs, bred, strict=True):
        if blob not in known and blob not in todo:
            todo[blob] = b.genome
    fresh = executor.map(list(todo.values())) if todo else []
    known.update(zip(todo, fresh, strict=True))
    return [known[blob] for blob in blobs], len(todo)


@dataclass(frozen=True)
class Population:
    """The elites a generation breeds from.

    Attributes:
        ids: Their ids, fittest first.
        genomes: Their genomes, one a row, in the same order.
        fitness: Their fitnesses, in the same order.
    """

    ids: list[int]
    genomes: np.ndarray
    fitness: np.ndarray


@dataclass(frozen=True)
class Generation:
    """A generation told: the survivors it kept and its children, each with its evaluation.

    Attributes:
        number: The generation.
        survivors: ``(id, fitness)`` of the elites kept from the generation before (none for generation 0).
        children: The children bred, in order.
        evaluations: Their evaluations, in the same order.
        simulated: Children simulated (the rest took an evaluation the run had).
        seconds: The evaluations' wall time.
    """

    number: int
    survivors: list[tuple[int, float]]
    children: list[Offspring]
    evaluations: list[Evaluation]
    simulated: int
    seconds: float

    def born(self, kinds: Sequence[str]) -> list[NewIndividual]:
        """The children as the individuals a store writes (``kinds``: each locus's kind, for the mutations)."""
        return [
            NewIndividual(
                origin=b.origin, parent1=b.parent1, parent2=b.parent2, crossover_point=b.crossover_point,
                genome=b.genome, fitness=e.fitness, steps=e.steps, halt=e.halt,
                gait=gait_to_dict(e.gait),
                mutations=[(m.locus, kinds[m.locus], m.old, m.new) for m in b.mutations],
            )
            for b, e in zip(self.children, self.evaluations, strict=True)
        ]

    def stats(self, run: int, checkpoint_seconds: float) -> GenerationStats:
        """What the progress bar sees."""
        values = [f for _, f in self.survivors] + [e.fitness for e in self.evaluations]
        return GenerationStats(run, self.number, max(values), float(np.mean(values)), len(self.children),
                               self.seconds, checkpoint_seconds, self.simulated)


@dataclass(frozen=True)
class GeneticAlgorithm:
    """The paper's GA for one run: breeds children (``ask``) and takes their evaluations (``tell``).

    Attributes:
        ga: Its settings.
        layout: The problem's genome layout.
        seed: The experiment's seed.
        run: The run (generation ``g`` draws from ``(seed, run, g)``).
    """

    ga: GAConfig
    layout: GenomeLayout
    seed: int
    run: int

    def ask(self, generation: int, parents: Population | None) -> list[Offspring]:
        """The children of a generation: random genomes for generation 0, else bred from the parents."""
        rng = generation_rng(self.seed, self.run, generation)
        if generation == 0:
            return [Offspring("initial", None, None, None, self.layout.random(rng)) for _ in range(self.ga.population)]
        if parents is None:
            raise ValueError(f"generation {generation} breeds from the elites of generation {generation - 1}")
        return breed(rng, parents.ids, parents.genomes, parents.fitness, self.ga)

    def tell(self, generation: int, parents: Population | None, children: list[Offspring],
             evaluations: list[Evaluation], *, simulated: int, seconds: float) -> Generation:
        """The generation: the parents kept as survivors, the children with their evaluations."""
        survivors = [] if parents is None else list(zip(parents.ids, parents.fitness.tolist(), strict=True))
        return Generation(generation, survivors, children, evaluations, simulated, seconds)


class Sink(Protocol):
    """Where a run's generations come from and go (the lineage store's: :class:`LineageSink`)."""

    def start(self) -> tuple[int, dict[str, Any], int]:
        """The run's seed, its GA config (JSON) and its last completed generation."""

    def elites(self, generation: int, top: int) -> tuple[list[int], np.ndarray, np.ndarray]:
        """The ``top`` fittest of a generation: ids, genomes, fitnesses."""

    def evaluated(self) -> dict[bytes, Evaluation]:
        """Every genome the run has evaluated, by its bytes."""

    def write(self, generation: int, survivors: Sequence[tuple[int, float]], born: Sequence[NewIndividual],
              seconds: float, *, completed: bool) -> float:
        """Keeps a generation; returns the seconds it took to make it durable."""


def evolve_into(sink: Sink, run: int, layout: GenomeLayout, executor: Executor, *,
           on_generation: Callable[[GenerationStats], None] | None = None) -> None:
    """Evolves one run from where its sink stands to its last generation: ask, evaluate, tell, write.

    Args:
        sink: The run's source and sink.
        run: The run number.
        layout: The problem's genome layout (for mutation kinds).
        executor: Where evaluations run.
        on_generation: Called after each generation is written.
    """
    seed, ga_dict, done = sink.start()
    ga = GAConfig.from_dict(ga_dict)
    algorithm = GeneticAlgorithm(ga, layout, seed, run)
    known = sink.evaluated() if ga.reuse_clones else None
    for g in range(done + 1, ga.generations + 1):
        parents = None if g == 0 else Population(*sink.elites(g - 1, ga.elites))
        children = algorithm.ask(g, parents)
        t = time.perf_counter()
        evaluations, simulated = _evaluate(executor, children, known)
        generation = algorithm.tell(g, parents, children, evaluations, simulated=simulated,
                                    seconds=time.perf_counter() - t)
        checkpoint_seconds = sink.write(g, generation.survivors, generation.born(layout.kinds), generation.seconds,
                                        completed=g == ga.generations)
        if on_generation is not None:
            on_generation(generation.stats(run, checkpoint_seconds))


def evolve_run(
    con: sqlite3.Connection,
    run: int,
    layout: GenomeLayout,
    executor: Executor,
    *,
    on_generation: Callable[[GenerationStats], None] | None = None,
) -> None:
    """Runs (or resumes) one run of a store to its last generation (:func:`evolve_into` its :class:`LineageSink`).

    Args:
        con: The store, writable.
        run: The run number.
        layout: The problem's genome layout (for mutation kinds).
        executor: Where evaluations run.
        on_generation: Called after each generation is committed and checkpointed.
    """
    evolve_into(LineageSink(con, run), run, layout, executor, on_generation=on_generation)
