"""Sampling a local optima network: iterated local search (basin hopping) without derivatives.

Each run starts from a random genome and climbs to a local optimum by first-improvement hill
climbing with the GA's own move (``climb``, one locus replaced by default), stopping after
``patience`` candidates in a row fail to improve. Then, until its budget is spent: a stronger
``kick`` (more loci replaced, or a uniform step), a climb from there to an optimum o', the
attempt (o, o') recorded, and o' accepted when it is at least as fit (``>=``, so the search
drifts across plateaus as the LON literature's samplers do). A climb cut short by the budget
ends no attempt. The trace keeps the accepted moves (:func:`analyses.lon.identity.trace_of`), as
lonkit and the continuous-LON scripts log them; the rejected ones are kept too, for a LON of every
escape attempt.

All runs advance in lockstep: each round every run still going contributes its next candidates
(``batch`` of a climb, or its one start or kick) and all are evaluated in one call, so workers
stay busy across runs. A run's every candidate is seeded by ``(seed, run, climb, step, try)``
and consumed in order, so the sample is the same bits for any batch, executor or worker count.
The optima are kept as genomes: node identity (:func:`analyses.lon.identity.trace_of`) is a
choice made afterwards, at any precision, without sampling again.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass, field

import numpy as np

from analyses.walks.steps import ReplaceStep, Step
from analyses.walks.study import walk_seed
from evolve.cache import MEMORY, EvaluationCache
from evolve.evaluator import Evaluator
from evolve.executors import Where
from landscape.errors import InputError
from landscape.problem import Problem
from landscape.seeds import stream

_KICK = 1 << 30  # the kick of climb c draws from (run seed, _KICK + c): apart from every climb's stream


@dataclass(frozen=True)
class LonSettings:
    """What every run of a LON sample does.

    Attributes:
        runs: Independent runs.
        budget: Evaluations per run (candidates consumed, starts and kicks included).
        climb: The local search's move.
        kick: The perturbation.
        patience: Failed candidates in a row that end a climb at a local optimum.
        seed: The sample's seed.
        batch: Candidates of a climb evaluated at once (the sample is the same for any batch).
    """

    runs: int = 10
    budget: int = 1000
    climb: Step = field(default_factory=lambda: ReplaceStep(1))
    kick: Step = field(default_factory=lambda: ReplaceStep(6))
    patience: int = 30
    seed: int = 0
    batch: int = 1

    def __post_init__(self) -> None:
        if self.runs < 1:
            raise InputError(f"{self.runs} runs: expected at least 1")
        if self.budget < 2:
            raise InputError(f"a budget of {self.budget} evaluations a run: expected at least 2 (a start and a step)")
        if self.patience < 1 or self.batch < 1:
            raise InputError("patience and batch must each be at least 1")

    def check_moves(self, spaces: Iterable[Problem]) -> None:
        """Tries the climb and the kick once on a genome of each space: a move a space cannot take, refused now.

        Raises:
            InputError: The move's own refusal (a replacement of more loci than the space has), before any work.
        """
        rng = np.random.default_rng(0)
        for problem in spaces:
            for step in (self.climb, self.kick):
                step(rng, np.zeros(len(problem.layout)))


@dataclass(frozen=True)
class LonRun:
    """One run's optima and transitions.

    Attributes:
        optima: The local optima it reached, in order (the first from its random start).
        fitness: Their fitness.
        transitions: ``(from, to, accepted)``: from the optimum it stood on (an index into
            ``optima``), the kick and climb reached ``to``, which it then stood on if ``accepted``.
        evaluations: Candidates it consumed.
    """

    optima: np.ndarray
    fitness: np.ndarray
    transitions: tuple[tuple[int, int, bool], ...]
    evaluations: int


@dataclass(frozen=True)
class LonSample:
    """A whole sample: its settings, its problem's name, its runs.

    ``candidates`` counts every candidate evaluated, consumed or not: a climb evaluates
    ``batch`` candidates at once and drops those after the first improvement, so it exceeds
    :attr:`evaluations` (the budget spent) by those, and it is what the simulator ran.
    """

    settings: LonSettings
    problem: str
    runs: tuple[LonRun, ...]
    candidates: int = 0

    @property
    def evaluations(self) -> int:
        """Candidates consumed over all runs."""
        return sum(r.evaluations for r in self.runs)


class _Run:
    """One run as a state machine: it asks for candidates, and is told their fitness in order."""

    def __init__(self, index: int, problem: Problem, s: LonSettings) -> None:
        self.s, self.seed = s, walk_seed(s.seed, index)
        self.start = problem.layout.random(stream(self.seed, 2 * _KICK))
        self.optima: list[np.ndarray] = []
        self.values: list[float] = []
        self.transitions: list[tuple[int, int, bool]] = []
        self.stand: int | None = None  # index of the optimum the run stands on
        self.climb_no, self.step, self.tries = 0, 0, 0
        self.current: np.ndarray | None = None
        self.fitness = 0.0
        self.consumed = 0

    @property
    def done(self) -> bool:
        return self.consumed >= self.s.budget

    def ask(self) -> list[np.ndarray]:
        if self.current is None:  # a start or a kick, to be evaluated
            return [self.start if self.climb_no == 0 else self._kicked()]
        n = min(self.s.batch, self.s.patience - self.tries, self.s.budget - self.consumed)
        rngs = (stream(self.seed, self.climb_no, self.step, self.tries + t) for t in range(n))
        return [self.s.climb(rng, self.current) for rng in rngs]

    def _kicked(self) -> np.ndarray:
        assert self.stand is not None
        return self.s.kick(stream(self.seed, _KICK + self.climb_no), self.optima[self.stand])

    def tell(self, candidates: list[np.ndarray], fitness: np.ndarray) -> None:
        if self.current is None:
            self.current, self.fitness = candidates[0], float(fitness[0])
            self.consumed += 1
            self.step = self.tries = 0
            return
        for cand, f in zip(candidates, fitness, strict=True):
            self.consumed += 1
            if f > self.fitness:
                self.current, self.fitness = cand, float(f)
                self.step, self.tries = self.step + 1, 0
                return  # the rest of the batch is not consumed: the next step draws its own
            self.tries += 1
            if self.tries >= self.s.patience:
                self._optimum()
                return

    def _optimum(self) -> None:
        assert self.current is not None
        self.optima.append(self.current)
        self.values.append(self.fitness)
        here = len(self.optima) - 1
        if self.stand is None:
            self.stand = here
        else:
            accepted = self.values[here] >= self.values[self.stand]
            self.transitions.append((self.stand, here, accepted))
            if accepted:
                self.stand = here
        self.climb_no += 1
        self.current = None

    def result(self) -> LonRun:
        return LonRun(np.array(self.optima), np.array(self.values), tuple(self.transitions), self.consumed)


def climb_run(index: int, problem: Problem, settings: LonSettings) -> _Run:
    """Run ``index`` of a sample as its state machine (``ask``, ``tell``), for a pilot to step alone."""
    return _Run(index, problem, settings)


def sample_lon(problem: Problem, settings: LonSettings, *, where: Where | None = None,
               cache: EvaluationCache | str = MEMORY, progress: Callable[[int], None] | None = None) -> LonSample:
    """Runs the iterated local search of every run, in lockstep, and returns the optima it found.

    Args:
        problem: Any problem (a frozen subspace gives the control-only space).
        settings: Runs, budget, moves.
        where: Where evaluations run.
        cache: The evaluation cache.
        progress: Called with the evaluations consumed by each round.
    """
    runs = [_Run(r, problem, settings) for r in range(settings.runs)]
    candidates = 0
    with Evaluator(problem, cache, where=where) as ev:
        while True:
            going = [r for r in runs if not r.done]
            if not going:
                break
            asked = [(r, r.ask()) for r in going]
            flat = [g for _, cands in asked for g in cands]
            candidates += len(flat)
            got = np.array([e.fitness for e in ev.evaluate(flat)], dtype=float)
            at, before = 0, sum(r.consumed for r in going)
            for r, cands in asked:
                r.tell(cands, got[at:at + len(cands)])
                at += len(cands)
            if progress is not None:
                progress(sum(r.consumed for r in going) - before)
    return LonSample(settings, problem.name, tuple(r.result() for r in runs), candidates)
