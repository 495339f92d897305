"""The walks study as one object: its settings, its own plan, its run, its result, a writer and a summary.

``landscape walks`` is these five steps and nothing else; a notebook takes the same ones:

    study = WalksStudy(problem, starts, WalksSettings(kind="adaptive"))
    plan = study.plan(Where())
    result = study.run(Where())
    write_walks(result, "walks/")
    print(walks_summary(result))
"""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from analyses.budget.counts import walk_evaluations
from analyses.budget.plan import Part, Plan, make_plan, workers_of
from analyses.output.tables import plural
from analyses.walks.steps import step_of
from analyses.walks.study import KINDS, WalkSettings, WalkSummary, run_walks, spread
from analyses.walks.walk import Walk
from evolve.cache import EvaluationCache
from evolve.executors import Where
from landscape.errors import InputError
from landscape.problem import Problem
from landscape.subspace import freeze_morphology

SPACE_CHOICES = ("full", "control", "both")

TRIAL_LENGTH = 100
"""Steps of the plan's trial walk (on a free problem: its own work an evaluation)."""


@dataclass(frozen=True)
class WalksSettings:
    """What a walks study does; the command's flags take their defaults from these fields.

    Attributes:
        kind: ``random``, ``adaptive`` or ``ridge``.
        step: The move, as text (``replace:K``, ``gaussian:SIGMA``, ``uniform:SHARE``).
        length: Steps of a random walk, or accepted steps at most of a ridge walk.
        space: ``full``, ``control`` (morphology frozen at each start's body) or ``both``.
        share: A ridge walk's threshold, as a share of its start's fitness.
        patience: Failed tries in a row that end an adaptive or ridge walk.
        budget: Evaluations at most per walk.
        walks: Random starts (when no starts are given).
        seed: Seed of the random starts and of every step.
        batch: Candidates of an adaptive or ridge walk evaluated at once (``None``: the workers; the
            walk is the same for any batch).
    """

    kind: str = "random"
    step: str = "replace:1"
    length: int = WalkSettings.length  # a walk's own defaults stay WalkSettings'
    space: str = "both"
    share: float = WalkSettings.share
    patience: int = WalkSettings.patience
    budget: int = WalkSettings.budget
    walks: int = 4
    seed: int = WalkSettings.seed
    batch: int | None = None

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise InputError(f"walk kind {self.kind!r}: expected one of {', '.join(KINDS)}")
        if self.space not in SPACE_CHOICES:
            raise InputError(f"space {self.space!r}: expected full, control or both")
        if self.budget < 2:
            raise InputError(f"--budget {self.budget}: expected at least 2 evaluations a walk (a start and a step)")
        step_of(self.step)  # refused here, once

    def walk(self, workers: int) -> WalkSettings:
        """The settings of every walk, on this many workers."""
        return WalkSettings(kind=self.kind, step=step_of(self.step), length=self.length, share=self.share,
                            patience=self.patience, budget=self.budget, seed=self.seed,
                            batch=self.batch or max(1, workers))


@dataclass(frozen=True)
class WalksResult:
    """Every walk of a study, its measures, and their medians per space.

    Attributes:
        problem: The problem walked.
        settings: What every walk did.
        spaces: The spaces walked.
        walks: Each walk's summary and its genomes, in order (space by space, start by start).
        spread: Per space, per measure: the median over the walks and its bootstrap interval.
    """

    problem: Problem
    settings: WalkSettings
    spaces: tuple[str, ...]
    walks: tuple[tuple[WalkSummary, Walk], ...]
    spread: dict[str, Any]

    @property
    def summaries(self) -> list[WalkSummary]:
        """The walks' summaries."""
        return [s for s, _ in self.walks]

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: the problem, the settings, every walk's measures, the medians."""
        s = self.settings
        return {"problem": self.problem.describe(),
                "settings": {**{k: getattr(s, k) for k in ("kind", "length", "share", "patience", "budget", "seed")},
                             "step": s.step.describe()},
                "walks": [w.to_dict() for w in self.summaries], "spread": self.spread}


@dataclass(frozen=True)
class WalksStudy:
    """Walks from each start in each space.

    Attributes:
        problem: The problem (its full space; smoothed already, if it is to be).
        starts: ``(label, genome)`` of each start.
        settings: What the study does.
        timed_on: What the plan's timing evaluates, in words.
    """

    problem: Problem
    starts: tuple[tuple[str, np.ndarray], ...]
    settings: WalksSettings = WalksSettings()
    timed_on: str = "the walks' starts"

    @property
    def spaces(self) -> tuple[str, ...]:
        """The spaces walked (``both`` of a problem without a body: the full space alone)."""
        if self.settings.space != "both":
            return (self.settings.space,)
        return ("full", "control") if self.problem.layout.morphology_loci.size else ("full",)

    def memory(self) -> tuple[str, float]:
        """What the walks' results hold, in words and bytes (refused before any work when too much)."""
        steps = min(self.settings.length, self.settings.budget) + 1
        rows = len(self.starts) * len(self.spaces) * steps
        return (f"{plural(len(self.starts), 'walk')} x {plural(len(self.spaces), 'space')} x {plural(steps, 'step')}",
                rows * (len(self.problem.layout) + 6) * 8 * 2)

    def plan(self, where: Where) -> Plan | None:
        """Its evaluations, timed on its starts, with its own work timed by a trial walk; ``None`` if refused.

        Raises:
            InputError: The step's own refusal, before any work (a replacement of more loci than a space has).
        """
        if "control" in self.spaces and self.problem.layout.morphology_loci.size == 0:
            return None  # run refuses it, in one line
        settings = self.settings.walk(workers_of(where))
        spaces = [self.problem, *([freeze_morphology(self.problem)] if "control" in self.spaces else [])]
        for space in spaces:  # a move a space cannot take is refused now, not midway
            settings.step(np.random.default_rng(0), np.zeros(len(space.layout)))
        each = walk_evaluations(settings.kind, settings.length, settings.budget, settings.patience, settings.batch)
        trial_settings = replace(settings, length=min(settings.length, TRIAL_LENGTH),
                                 budget=min(settings.budget, TRIAL_LENGTH + 1))

        def trial(free: Problem) -> int:
            done = run_walks(free, self.starts[:1], trial_settings, spaces=self.spaces[:1])
            return sum(s.evaluations for s, _ in done)

        part = Part(self.problem, len(self.starts) * len(self.spaces) * each, [g for _, g in self.starts], trial)
        return make_plan("walks", [part], where, bound="exactly" if settings.kind == "random" else "at most",
                         timed_on=self.timed_on)

    def run(self, where: Where, *, cache: str | None = None,
            progress: Callable[[int], None] | None = None) -> WalksResult:
        """Every walk, through one cache (``cache``: a file a rerun reads; default in memory)."""
        settings = self.settings.walk(workers_of(where))
        with contextlib.closing(EvaluationCache(cache or ":memory:")) as shared:
            done = run_walks(self.problem, self.starts, settings, spaces=self.spaces, where=where,
                             progress=progress, cache=shared)
        by_space = {space: spread([s for s, _ in done if s.space == space], seed=settings.seed)
                    for space in self.spaces}
        return WalksResult(self.problem, settings, self.spaces, tuple(done), by_space)


def write_walks(result: WalksResult, folder: str | Path) -> None:
    """Each walk's genomes and fitness (``walk-NNN-SPACE.csv``) and every walk's measures (``walks.csv``)."""
    from analyses.output.report_folder import ReportFolder

    out = ReportFolder(folder)
    names = [locus.name for locus in result.problem.layout.loci]
    for i, (s, walk) in enumerate(result.walks):
        out.write_csv(f"walk-{i:03d}-{s.space}.csv", ["index", "tries", "fitness", *names], walk.to_rows())
    cols = list(result.summaries[0].to_dict())
    out.write_csv("walks.csv", cols, [[s.to_dict()[c] for c in cols] for s in result.summaries])


def _num(x: Any, fmt: str) -> str:
    return "n/a" if x is None else format(x, fmt)


def walks_summary(result: WalksResult, step: str) -> str:
    """A head line, one row per walk, and the medians per space."""
    summaries, s = result.summaries, result.settings
    spaces = result.spaces
    lines = [f"{result.problem.name}: {plural(len(summaries) // len(spaces), s.kind + ' walk')} by {step} in "
             f"{' and '.join(spaces)} space{'s' if len(spaces) > 1 else ''}, "
             f"{sum(w.evaluations for w in summaries)} evaluations asked for",
             "space    start                 steps  evals  ended     start f  best f   r(1)   corr len  H_max  "
             "accept  max dist"]
    for w in summaries:
        lines.append(f"{w.space:8s} {w.start[:21]:21s} {w.steps:5d} {w.evaluations:6d}  {w.ended:8s} "
                     f"{w.start_fitness:8.3f} {w.best_fitness:8.3f} {_num(w.r1, '6.3f'):>6s} "
                     f"{_num(w.correlation_length, '9.2f'):>9s} {_num(w.h_max, '6.3f'):>6s} {w.acceptance:6.2f} "
                     f"{w.max_distance:9.3f}")
    for space, measures in result.spread.items():
        lines.append(f"{space}: median over {plural(max(m['walks'] for m in measures.values()), 'walk')} "
                     "[95 % bootstrap interval]")
        for name, m in measures.items():
            if m["median"] is None:
                continue
            ci = "" if m["low"] is None else f" [{m['low']:.4g}, {m['high']:.4g}]"
            lines.append(f"  {name:20s} {m['median']:.4g}{ci}")
    return "\n".join(lines)


def random_starts(problem: Problem, walks: int, seed: int) -> tuple[tuple[str, np.ndarray], ...]:
    """``walks`` uniform random genomes of the problem, from ``seed`` (``random 0``, ``random 1``, ...)."""
    rng = np.random.default_rng(seed)
    return tuple((f"random {r}", problem.layout.random(rng)) for r in range(walks))


def given_starts(problem: Problem, genomes: Sequence[tuple[str, np.ndarray]]) -> tuple[tuple[str, np.ndarray], ...]:
    """Starts given as genomes, each checked against the problem's layout.

    Raises:
        InputError: Naming the start whose genome does not fit.
    """
    out = []
    for label, genome in genomes:
        try:
            out.append((label, problem.layout.validate(genome)))
        except ValueError as exc:
            raise InputError(f"--start {label}: {exc}") from None
    return tuple(out)
