"""A study's plan before it starts: its evaluations, the seconds one takes here, its workers, its warnings.

The seconds come from a short timing of the problem at hand: a few of the genomes the study starts
from (evolved genomes walk longer than random ones), or random genomes when it starts from none,
each evaluated by ``problem.evaluate`` directly, outside every evaluator and cache, so the timing
changes no result and no count. It costs at most :data:`TIMED` evaluations a problem, and no more
once :data:`TIMING_SECONDS` have passed. The study's own work an evaluation (steps proposed,
genomes checked, the cache, the measures), which on a cheap problem is most of its time, is timed
apart: a small trial of the study (a part's ``trial``; by default its evaluations through an
:class:`~evolve.evaluator.Evaluator`, one at a time) on :class:`~analyses.budget.free.FreeProblem`.
:func:`advise` prints the plan in one line and each warning in one line on stderr, so stdout and
``--json`` stay clean.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from analyses.budget.free import FreeProblem
from analyses.output.progress import duration_text
from evolve.executors import Where
from landscape.problem import Problem

TIMED = 3
"""Evaluations timed a problem, at most."""

TIMING_SECONDS = 2.0
"""No further genome is timed once this much has been spent (an evolved biped walks ~0.3 s)."""

TRIAL_EVALUATIONS = 200
"""Evaluations of the default trial (through an evaluator, one at a time) that times a study's own work."""

BOUNDS = ("exactly", "at most", "about")


@dataclass(frozen=True)
class Part:
    """A share of a study's evaluations on one problem.

    Attributes:
        problem: What is evaluated.
        evaluations: How many (in this problem's evaluations).
        genomes: The genomes the work starts from, timed (``None``: random genomes are timed).
        trial: A small run of the study on the problem it is given (a :class:`FreeProblem`), returning
            the evaluations it asked for: its own work an evaluation. ``None``: the evaluations
            through an evaluator, one at a time (:func:`evaluator_trial`).
    """

    problem: Problem
    evaluations: int
    genomes: Sequence[np.ndarray] | None = None
    trial: Callable[[Problem], int] | None = None


@dataclass(frozen=True)
class Plan:
    """What a study will spend, before it starts.

    Attributes:
        command: The command (``walks``, ``bypass``, ...).
        evaluations: The evaluations it will ask for (cache hits and clones included: an upper
            bound on what it simulates).
        bound: ``exactly``, ``at most`` (the search may stop sooner) or ``about`` (a search's
            re-measured paths are counted at a typical length; see :func:`analyses.bypass.path.detection_evaluations`).
        seconds: Seconds an evaluation, measured (None when nothing could be timed).
        overhead: Seconds of the study's own work an evaluation, in this process (not shared by the
            workers), measured by the parts' trials.
        timed: Evaluations timed (not counted in the study's results).
        timed_on: What was timed, in words (``random genomes``, ``the pairs' stored genomes``).
        workers: Workers the evaluations are shared by.
        warnings: One line each: a budget below the validated one, a test that cannot reject.
    """

    command: str
    evaluations: int
    bound: str
    seconds: float | None
    timed: int
    timed_on: str
    workers: int
    warnings: tuple[str, ...] = ()
    overhead: float = 0.0

    @property
    def estimate(self) -> float | None:
        """Seconds the study should take: evaluations shared by the workers, its own work in this process."""
        if self.seconds is None:
            return None
        return self.evaluations * (self.seconds / max(self.workers, 1) + self.overhead)


def time_problem(problem: Problem, genomes: Sequence[np.ndarray] | None = None, *, most: int = TIMED,
                 within: float = TIMING_SECONDS, seed: int = 0) -> tuple[float | None, int]:
    """Seconds an evaluation (the mean over those timed) and how many were timed.

    Takes up to ``most`` of ``genomes`` spread over the list (random genomes of the layout when
    none), evaluates each by ``problem.evaluate`` (no cache, no executor: nothing is recorded),
    and stops early once ``within`` seconds are spent. A genome that fails is not timed.
    """
    if genomes is not None and len(genomes):
        picks = sorted({round(i) for i in np.linspace(0, len(genomes) - 1, min(most, len(genomes)))})
        chosen = [np.asarray(genomes[i], dtype=float) for i in picks]
    else:
        rng = np.random.default_rng(seed)
        chosen = [problem.layout.random(rng) for _ in range(most)]
    spent, n = 0.0, 0
    for g in chosen:
        t = time.perf_counter()
        try:
            problem.evaluate(g)
        except Exception:  # the study's own evaluation reports it, as the command always has
            continue
        spent += time.perf_counter() - t
        n += 1
        if spent >= within:
            break
    return (spent / n if n else None), n


def evaluator_trial(problem: Problem, evaluations: int = TRIAL_EVALUATIONS) -> int:
    """Random genomes through an evaluator (in-memory cache, this process), one at a time; returns the count."""
    from evolve.evaluator import Evaluator

    rng = np.random.default_rng(0)
    with Evaluator(problem) as evaluator:
        for _ in range(evaluations):
            evaluator.evaluate([problem.layout.random(rng)])
    return evaluations


def time_overhead(part: Part) -> float:
    """Seconds of a study's own work an evaluation: its trial on the part's problem made free."""
    trial = part.trial or evaluator_trial
    t = time.perf_counter()
    n = trial(FreeProblem.of(part.problem))
    return (time.perf_counter() - t) / max(n, 1)


def workers_of(where: Where) -> int:
    """The workers evaluations are shared by (a Dask scheduler's are unknown here: 1)."""
    if where.dask_workers is not None:
        return where.dask_workers
    return 1 if where.scheduler is not None else max(1, where.workers)


def make_plan(command: str, parts: Sequence[Part], where: Where, *, bound: str = "exactly",
              timed_on: str = "random genomes", warnings: Sequence[str | None] = ()) -> Plan:
    """Times each part's problem and sums the parts (seconds an evaluation weighted by their evaluations)."""
    if bound not in BOUNDS:
        raise ValueError(f"bound {bound!r}: expected one of {BOUNDS}")
    total = sum(p.evaluations for p in parts)
    spent, own, timed, weighted = 0.0, 0.0, 0, 0
    for p in parts:
        if p.evaluations <= 0:
            continue
        seconds, n = time_problem(p.problem, p.genomes)
        timed += n
        if seconds is not None:
            spent += seconds * p.evaluations
            own += time_overhead(p) * p.evaluations
            weighted += p.evaluations
    return Plan(command, int(total), bound, spent / weighted if weighted else None, timed, timed_on,
                workers_of(where), tuple(w for w in warnings if w), own / weighted if weighted else 0.0)


def _per_evaluation(seconds: float) -> str:
    return f"{seconds * 1000:.3g} ms" if seconds < 1 else f"{seconds:.3g} s"


def render(plan: Plan) -> list[str]:
    """The plan's line, then one line per warning, each ``landscape COMMAND: ...``."""
    head = f"landscape {plan.command}:"
    workers = f"{plan.workers} worker{'s' if plan.workers != 1 else ''}"
    if plan.estimate is None:
        when = f"not timed ({plan.timed_on} could not be evaluated here)"
    else:
        took = "under 1 s" if plan.estimate < 0.5 else \
            f"{'up to ' if plan.bound == 'at most' else ''}about {duration_text(plan.estimate)}"
        of = "of " if plan.timed_on.startswith("the ") else ""
        own = f", and {_per_evaluation(plan.overhead)} of the study's own work each" if plan.overhead else ""
        when = (f"{took} on {workers} ({_per_evaluation(plan.seconds or 0.0)} an evaluation, timed on {plan.timed} "
                f"{of}{plan.timed_on}{own}; not counted)")
    lines = [f"{head} plan: {plan.bound} {plan.evaluations:,} evaluations, {when}"]
    lines += [f"{head} warning: {w.removeprefix('warning: ')}" for w in plan.warnings]
    return lines


def advise(command: str, parts: Sequence[Part], where: Where, **kwargs: Any) -> Plan:
    """Makes the plan (:func:`make_plan`) and prints :func:`render` on stderr (nothing for no work); returns it."""
    plan = make_plan(command, parts, where, **kwargs)
    for line in render(plan) if plan.evaluations or plan.warnings else ():
        print(line, file=sys.stderr)
    return plan
