"""One evaluation path for every analysis: genomes in, evaluations out, cached, on any executor.

:class:`Evaluator` takes a problem, a cache (a file, or ``":memory:"``) and a :class:`Where`. Its
:meth:`Evaluator.evaluate` returns the evaluations of the genomes in their order, and simulates
only the distinct genomes that the cache lacks under the same problem description and package
versions; the rest come from the cache. Evaluation is deterministic, so the result is the same
bits whichever executor ran it, and however many workers. The executor starts on the first
genome that must be simulated, so an analysis whose answers are all cached starts no workers.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from evolve.cache import MEMORY, EvaluationCache, problem_key
from evolve.executors import Executor, Where
from evolve.records import genome_to_blob
from landscape.evaluation import Evaluation
from landscape.problem import Problem


class Evaluator:
    """Evaluates genomes of one problem through a cache, simulating only what it lacks.

    Args:
        problem: The problem (its description keys the cache).
        cache: An open :class:`EvaluationCache` (shared; not closed here), a path, or
            ``":memory:"`` (the default: nothing is kept after :meth:`close`).
        where: Where simulations run (default: in this process).
        progress: Called with the number of genomes done, for a progress bar.
        announce: Called with the number of distinct genomes a call to :meth:`evaluate` will
            deliver, before it starts (a progress bar's total).
        batch: Genomes per call to the executor (and per commit to the cache).

    Attributes:
        simulated: Genomes simulated so far.
        from_cache: Genomes found in the cache so far.
    """

    def __init__(self, problem: Problem, cache: EvaluationCache | str | Path = MEMORY, *, where: Where | None = None,
                 progress: Callable[[int], None] | None = None, announce: Callable[[int], None] | None = None,
                 batch: int = 64) -> None:
        self.problem = problem
        self.key = problem_key(problem.describe())
        self._own_cache = not isinstance(cache, EvaluationCache)
        self.cache = EvaluationCache(cache) if self._own_cache else cache  # type: ignore[arg-type]
        self.where = where if where is not None else Where()
        self.progress = progress
        self.announce = announce
        self.batch = batch
        self.simulated = 0
        self.from_cache = 0
        self._executor: Executor | None = None

    def __enter__(self) -> Evaluator:
        return self

    def __exit__(self, kind: object, *exc: object) -> None:
        self.close(now=kind is not None)

    def close(self, *, now: bool = False) -> None:
        """Stops the executor if one was started, and closes a cache this evaluator opened.

        Args:
            now: Kill the workers at once (leaving on an error or a Ctrl-C) instead of letting
                them finish their tasks.
        """
        if self._executor is not None:
            if now:
                self._executor.terminate()
            else:
                self._executor.close()
            self._executor = None
        if self._own_cache:
            self.cache.close()

    def seed(self, genomes: Sequence[np.ndarray], evaluations: Sequence[Evaluation]) -> None:
        """Adds evaluations known from elsewhere (a lineage log), without simulating them."""
        self.cache.put(self.key, genomes, evaluations)

    def _simulate(self, genomes: list[np.ndarray], trajectory: bool) -> list[Evaluation]:
        if trajectory:  # paths are wanted for a figure or two: this process draws them
            return [self.problem.evaluate(g, trajectory=True) for g in genomes]
        if self._executor is None:
            self._executor = self.where.start(self.problem)
        return self._executor.map(genomes)

    def evaluate(self, genomes: Sequence[np.ndarray], *, trajectory: bool = False) -> list[Evaluation]:
        """Evaluations of the genomes, in order; each distinct missing genome is simulated once.

        Args:
            genomes: Genomes of the problem's layout.
            trajectory: Also give each evaluation's centre-of-mass path (simulated in this
                process when the cache holds the evaluation without it).
        """
        found: dict[bytes, Evaluation] = {}
        missing: dict[bytes, np.ndarray] = {}
        blobs = [genome_to_blob(g) for g in genomes]
        for g, b in zip(genomes, blobs, strict=True):
            if b in found or b in missing:
                continue
            e = self.cache.get(self.key, g, trajectory=trajectory)
            if e is None:
                missing[b] = np.asarray(g, dtype=np.float64)
            else:
                found[b] = e
        self.from_cache += len(found)
        if self.announce is not None:
            self.announce(len(found) + len(missing))
        if self.progress is not None and found:
            self.progress(len(found))
        todo = list(missing.items())
        for i in range(0, len(todo), self.batch):
            part = todo[i:i + self.batch]
            done = self._simulate([g for _, g in part], trajectory)
            self.cache.put(self.key, [g for _, g in part], done)
            found.update({b: e for (b, _), e in zip(part, done, strict=True)})
            self.simulated += len(part)
            if self.progress is not None:
                self.progress(len(part))
        return [found[b] for b in blobs]


class Evaluators:
    """One :class:`Evaluator` a problem description, all on one cache argument, closed together.

    For a study over many stores of a few problems (the replication's runs, an engine's): each
    problem's workers start once, however many runs share it. Given an open
    :class:`~evolve.cache.EvaluationCache`, they all share it; given a path, each opens it (the
    entries are keyed by problem either way). Use as a context manager, or call :meth:`close`.
    """

    def __init__(self, cache: EvaluationCache | str | Path = MEMORY, *, where: Where | None = None) -> None:
        self.cache = cache
        self.where = where if where is not None else Where()
        self._by_key: dict[str, Evaluator] = {}

    def __call__(self, problem: Problem) -> Evaluator:
        """The evaluator of this problem's description (made on first use)."""
        key = problem_key(problem.describe())
        if key not in self._by_key:
            self._by_key[key] = Evaluator(problem, self.cache, where=self.where)
        return self._by_key[key]

    def __enter__(self) -> Evaluators:
        return self

    def __exit__(self, kind: object, *exc: object) -> None:
        self.close(now=kind is not None)

    def close(self, *, now: bool = False) -> None:
        """Closes every evaluator made (see :meth:`Evaluator.close`)."""
        for ev in self._by_key.values():
            ev.close(now=now)
        self._by_key.clear()
