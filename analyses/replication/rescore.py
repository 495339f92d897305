"""Final bests scored again: on the smoothed landscape (the winner's curse), and on the default body.

The biped's single-start fitness is chaotic, so a run's final best is partly the luck of the one
start it was selected on; scoring it again as the lower median of K leaned starts
(``SimConfig.starts``) shows what it keeps. A variable-body run's final controller scored on the
default body (every body gene 0, the fixed body of set 1) shows what its body contributes (H3).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from analyses.replication.collect import StudyRuns
from evolve.cache import MEMORY
from evolve.evaluator import Evaluator
from evolve.executors import Where
from landscape.biped.problem import make_problem
from landscape.registry import rebuild, run_set_of


@dataclass(frozen=True)
class Rescore:
    """One final best, scored again.

    Attributes:
        label: Its set.
        seed: Its run's seed.
        fitness: Its fitness as evolved (one start).
        smoothed: The lower median over ``starts`` leaned starts.
        default_body: Its controller on the default body, one start (``None`` for a fixed-body set).
        default_body_smoothed: The same over the ``starts`` leaned starts, to compare with ``smoothed``
            (against the one-start score the comparison carries the winner's curse).
    """

    label: str
    seed: int
    fitness: float
    smoothed: float
    default_body: float | None
    default_body_smoothed: float | None = None


@dataclass(frozen=True)
class Rescores:
    """Every final best scored again, and what it cost.

    Attributes:
        rows: One a run, in the study's order.
        starts: K of the smoothed landscape.
        evaluations: Genomes evaluated (a smoothed one counts once).
        simulations: Simulations (a smoothed evaluation takes ``starts``).
        seconds: Wall time.
        simulated: Of those, the genomes simulated this time (the rest came from the cache, so ``seconds``
            is not what they cost).
    """

    rows: tuple[Rescore, ...]
    starts: int
    evaluations: int
    simulations: int
    seconds: float
    simulated: int | None = None

    def of(self, label: str, field: str) -> np.ndarray:
        """One field of a set's rows."""
        return np.array([getattr(r, field) for r in self.rows if r.label == label], dtype=float)


def biped_description(description: dict[str, Any]) -> dict[str, Any] | None:
    """The description of the biped a run evolves (a transplant's: the biped its body came from), or ``None``."""
    while description.get("factory") == "subspace":
        description = description["args"]["problem"]
    return description if run_set_of(description) is not None else None


def _biped(description: dict[str, Any]) -> tuple[int, Any]:
    """The run set and physics of a run's biped."""
    base = biped_description(description)
    assert base is not None
    return int(run_set_of(base)), rebuild(base).config


def rescore(runs: StudyRuns, *, starts: int = 5, where: Where | None = None,
            cache: str | Path = MEMORY) -> Rescores:
    """Scores every archived final best on the smoothed landscape and (variable bodies) on the default body."""
    t0 = time.perf_counter()
    jobs: dict[tuple[int, str, int], list[tuple[tuple[str, int], np.ndarray]]] = {}
    configs: dict[str, Any] = {}
    for i, run in enumerate(runs.runs):
        run_set, config = _biped(run.problem)
        configs[repr(config)] = config
        key = (run_set, repr(config), starts)
        jobs.setdefault(key, []).append((("smoothed", i), run.full_genome))
        if run.body_genes.size:
            body_free = rebuild(run.problem)
            default = run.full_genome.copy()
            default[body_free.layout.morphology_loci] = 0.0
            jobs.setdefault((run_set, repr(config), 1), []).append((("default", i), default))
            jobs[key].append((("default smoothed", i), default))
    scores: dict[str, dict[int, float]] = {"smoothed": {}, "default": {}, "default smoothed": {}}
    evaluations = simulations = simulated = 0
    for (run_set, config_key, k), items in jobs.items():
        problem = make_problem(run_set, replace(configs[config_key], starts=k))
        with Evaluator(problem, cache, where=where or Where()) as ev:
            results = ev.evaluate([g for _, g in items])
            simulated += ev.simulated
        evaluations += len(items)
        simulations += len(items) * k
        for ((what, i), _), e in zip(items, results, strict=True):
            scores[what][i] = float(e.fitness)
    rows = tuple(Rescore(label=r.label, seed=r.seed, fitness=r.fitness, smoothed=scores["smoothed"][i],
                         default_body=scores["default"].get(i), default_body_smoothed=scores["default smoothed"].get(i))
                 for i, r in enumerate(runs.runs))
    return Rescores(rows=rows, starts=starts, evaluations=evaluations, simulations=simulations,
                    seconds=time.perf_counter() - t0, simulated=simulated)
