"""The runs of a study, read from its archives: what every table, figure and test of the report uses.

Only archives are read (never the full stores), so the report is the same on any clone that
holds them, at any stage of the study.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from analyses.evolution.compare import final_bests
from analyses.replication.manifest import ArchiveSet, archive_set
from evolve.archive import final_population
from evolve.lineage import Lineage
from evolve.study import PlannedRun, check_archives, planned_runs
from evolve.study_file import StudyFile
from landscape.problem import Problem


@dataclass(frozen=True)
class ArchivedRun:
    """One finished run of a study.

    Attributes:
        label: Its set.
        index: Its place in the set.
        seed: Its seed.
        path: Its archive.
        fitness: Its final best's fitness, ul.
        steps: Its final best's steps.
        halt: Why its final best's evaluation stopped.
        walker: Whether its final best is a real walker (``GaitSummary.is_walk``).
        alternating_touchdowns: Its final best's touchdowns of the other foot.
        steps_upright: Its final best's steps with the waist upright.
        genome: Its final best's genome, in the run's own space.
        full_genome: The same in the biped's whole space (the body a transplant run holds filled in).
        best_curve: The best fitness of each generation's population.
        mean_curve: The mean fitness of each generation's population (the paper's Figs. 2c-d, 3c-d, 4).
        born: Individuals evaluated in each generation.
        walkers_born: Real walkers among them.
        body_genes: The final best's morphological genes (empty for a fixed body), in [-1, 1].
        population_body_genes: The final population's morphological genes, one row an individual.
        com_height_ratio: The final best's centre-of-mass height over body height.
        seconds: The run's evaluation time.
        problem: The run's problem description.
        start_body_genes: The body genes of generation 0's best (empty for a fixed body): where selection
            on random genomes started, for H2's test against generation 0.
    """

    label: str
    index: int
    seed: int
    path: Path
    fitness: float
    steps: int
    halt: str
    walker: bool
    alternating_touchdowns: int
    steps_upright: int
    genome: np.ndarray
    full_genome: np.ndarray
    best_curve: np.ndarray
    mean_curve: np.ndarray
    born: np.ndarray
    walkers_born: np.ndarray
    body_genes: np.ndarray
    population_body_genes: np.ndarray
    com_height_ratio: float
    seconds: float
    problem: dict[str, Any]
    start_body_genes: np.ndarray = field(default_factory=lambda: np.zeros(0))

    @property
    def first_walker(self) -> int | None:
        """Evaluations up to the end of the generation of the run's first real walker (``None``: none)."""
        hits = np.flatnonzero(self.walkers_born > 0)
        return None if hits.size == 0 else int(self.born[: hits[0] + 1].sum())

    @property
    def evaluations(self) -> int:
        """The run's evaluations."""
        return int(self.born.sum())


def biped_of(problem: Problem) -> tuple[Problem, Callable[[Any], np.ndarray]]:
    """(the biped, how a genome of ``problem`` becomes the biped's), for a biped or a subspace of one."""
    if hasattr(problem, "embed") and hasattr(problem, "problem"):
        return problem.problem, problem.embed
    return problem, lambda g: np.asarray(g, dtype=float)


def read_run(run: PlannedRun, path: Path) -> ArchivedRun:
    """One run from its archive."""
    with Lineage(path) as lin:
        (best,) = final_bests(lin)
        genome = lin.best(0).genome
        start = lin.best(0, 0).genome
        problem = lin.rebuild(0)
        stats = lin.generation_stats(0)
        runs = lin.runs()
        description = lin.problem(0)
    _, population_bodies = final_population(path)
    biped, embed = biped_of(problem)
    full = embed(genome)
    morph = biped.layout.morphology_loci
    body = full[morph]
    ratio = biped.morphology(full).com_height_ratio if hasattr(biped, "morphology") else float("nan")
    # A transplant run's body is held, not evolved: its own space has no body loci.
    own_morph = problem.layout.morphology_loci
    return ArchivedRun(
        label=run.label, index=run.index, seed=run.seed, path=path, fitness=best.fitness, steps=best.steps,
        halt=best.halt, walker=best.walker, alternating_touchdowns=best.alternating_touchdowns,
        steps_upright=best.steps_upright, genome=genome, full_genome=full,
        best_curve=stats["best"].to_numpy(dtype=float), mean_curve=stats["mean"].to_numpy(dtype=float),
        born=stats["born"].to_numpy(dtype=int),
        walkers_born=stats["real_walkers"].to_numpy(dtype=int),
        body_genes=body if own_morph.size else np.zeros(0),
        population_body_genes=population_bodies if own_morph.size else np.zeros((len(population_bodies), 0)),
        com_height_ratio=float(ratio), seconds=float(runs["seconds"].iloc[0]), problem=description,
        start_body_genes=embed(start)[morph] if own_morph.size else np.zeros(0))


@dataclass(frozen=True)
class StudyRuns:
    """The archived runs of a study, by set, and how far the study has come.

    Attributes:
        study: The study file.
        runs: Every archived run, in the study's order.
        planned: Runs planned per set.
        archives: The archives read, by name and SHA-256 (what the report records it was made from).
    """

    study: StudyFile
    runs: tuple[ArchivedRun, ...]
    planned: dict[str, int]
    archives: ArchiveSet = field(default_factory=lambda: ArchiveSet(()))

    def of(self, label: str) -> list[ArchivedRun]:
        """The archived runs of a set."""
        return [r for r in self.runs if r.label == label]

    def fitness(self, label: str) -> np.ndarray:
        """The final bests' fitness of a set."""
        return np.array([r.fitness for r in self.of(label)], dtype=float)

    @property
    def stage_text(self) -> str:
        """``runs so far per set (1, 2, 3, 4, 1t): 10, 10, 10, 10, 10 of 30, 30, 20, 20, 30`` (the file's order)."""
        return self.stage_of([s.label for s in self.study.sets])

    def stage_of(self, labels: Sequence[str]) -> str:
        """:attr:`stage_text` of these sets only (a report that reads only some of the study's sets)."""
        done = ", ".join(str(len(self.of(x))) for x in labels)
        of = ", ".join(str(self.planned[x]) for x in labels)
        return f"runs so far per set ({', '.join(labels)}): {done} of {of}"


def collect(study: StudyFile) -> StudyRuns:
    """Every archived run of the study (unarchived runs are left out).

    The archives are first checked against the study file as ``study status`` checks them
    (:func:`evolve.study.check_archives`): a file with its sets swapped, or another population,
    physics, problem or seeds, would label the data by the file, so it is refused in one line.

    Raises:
        InputError: If an archive is of no planned run, or contradicts the study file.
    """
    archives = check_archives(study)
    runs = [read_run(run, archives[run.name]) for run in planned_runs(study) if run.name in archives]
    return StudyRuns(study=study, runs=tuple(runs), planned={s.label: len(s.seeds) for s in study.sets},
                     archives=archive_set(r.path for r in runs))
