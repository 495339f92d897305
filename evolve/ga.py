"""The paper's genetic algorithm, run generation by generation into a lineage store.

Generation 0 is ``population`` uniform random genomes. Each later generation keeps the
``elites`` fittest of the previous one (not evaluated again) and breeds the rest from them:
``crossover_pairs`` one-point crossings, then ``mutants`` mutated copies, every parent picked by
a tournament among the elites. Generation ``g`` of run ``r`` draws all its random numbers from
``SeedSequence(seed, spawn_key=(r, g))``, and reads its parents from the store, so a run stopped
after any generation resumes to exactly the lineage it would have had.
"""

from __future__ import annotations

import json
import sqlite3
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from evolve.config import GAConfig
from evolve.executors import Executor
from evolve.operators import Mutation, mutate, one_point_crossover, tournament
from evolve.records import blob_to_genome, evaluation_from_row, gait_to_dict, genome_to_blob
from evolve.store import NewIndividual, checkpoint, write_generation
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


def _population(
    con: sqlite3.Connection, run: int, generation: int, top: int
) -> tuple[list[int], np.ndarray, np.ndarray]:
    rows = con.execute(
        "SELECT i.id, i.genome, i.fitness FROM populations p JOIN individuals i ON i.id = p.individual "
        "WHERE p.run = ? AND p.generation = ? AND p.rank < ? ORDER BY p.rank",
        (run, generation, top),
    ).fetchall()
    return [r[0] for r in rows], np.array([blob_to_genome(r[1]) for r in rows]), np.array([r[2] for r in rows])


def _evaluated(con: sqlite3.Connection, run: int) -> dict[bytes, Evaluation]:
    """Every genome the run has evaluated so far, by its bytes (rebuilt from the store on a resume)."""
    rows = con.execute("SELECT genome, fitness, steps, halt, gait FROM individuals WHERE run = ?", (run,))
    return {blob: evaluation_from_row(*rest) for blob, *rest in rows}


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


def evolve_run(
    con: sqlite3.Connection,
    run: int,
    layout: GenomeLayout,
    executor: Executor,
    *,
    on_generation: Callable[[GenerationStats], None] | None = None,
) -> None:
    """Runs (or resumes) one run of a store to its last generation.

    Args:
        con: The store, writable.
        run: The run number.
        layout: The problem's genome layout (for mutation kinds).
        executor: Where evaluations run.
        on_generation: Called after each generation is committed and checkpointed.
    """
    seed, ga_json, done = con.execute(
        "SELECT seed, ga, generations_completed FROM runs WHERE run = ?", (run,)
    ).fetchone()
    ga = GAConfig.from_dict(json.loads(ga_json))
    kinds = layout.kinds
    known = _evaluated(con, run) if ga.reuse_clones else None
    for g in range(done + 1, ga.generations + 1):
        rng = generation_rng(seed, run, g)
        if g == 0:
            survivors: list[tuple[int, float]] = []
            bred = [Offspring("initial", None, None, None, layout.random(rng)) for _ in range(ga.population)]
        else:
            ids, genomes, fitness = _population(con, run, g - 1, ga.elites)
            survivors = list(zip(ids, fitness.tolist(), strict=True))
            bred = breed(rng, ids, genomes, fitness, ga)
        t = time.perf_counter()
        evaluations, simulated = _evaluate(executor, bred, known)
        seconds = time.perf_counter() - t
        born = [
            NewIndividual(
                origin=b.origin, parent1=b.parent1, parent2=b.parent2, crossover_point=b.crossover_point,
                genome=b.genome, fitness=e.fitness, steps=e.steps, halt=e.halt,
                gait=gait_to_dict(e.gait),
                mutations=[(m.locus, kinds[m.locus], m.old, m.new) for m in b.mutations],
            )
            for b, e in zip(bred, evaluations, strict=True)
        ]
        write_generation(con, run, g, survivors, born, seconds, completed=g == ga.generations)
        t = time.perf_counter()
        checkpoint(con)
        checkpoint_seconds = time.perf_counter() - t
        if on_generation is not None:
            values = [f for _, f in survivors] + [e.fitness for e in evaluations]
            on_generation(GenerationStats(run, g, max(values), float(np.mean(values)), len(bred), seconds,
                                          checkpoint_seconds, simulated))
