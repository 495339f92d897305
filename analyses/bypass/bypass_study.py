"""The bypass study of pairs of genomes as one object: its settings, its own plan, its run, a writer, a summary.

``landscape bypass`` is these five steps and nothing else; a notebook takes the same ones:

    study = BypassStudy(problem, ((a, b),), BypassSettings(budget=500))
    plan = study.plan(Where())
    result = study.run(Where())
    write_bypass(result, "bypass/")
    print(bypass_summary(result))

where ``a`` and ``b`` are stored individuals (:class:`evolve.lineage.Individual`).
"""

from __future__ import annotations

import contextlib
import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np

from analyses.budget.plan import Part, Plan, make_plan
from analyses.budget.power import pairs_warning
from analyses.bypass.align import Alignment, align_hidden
from analyses.bypass.detector import SEARCHES, Detection, check_quantile, detect
from analyses.bypass.pairs import PairsTest, pairs_test
from analyses.bypass.path import PathSettings, detection_evaluations
from analyses.bypass.validated import (
    VALIDATED_REPLICATES,
    advised_for,
    budget_warning,
    landscape_for,
    own_starts,
    smoothing_for,
)
from analyses.bypass.verdict import RULES, check_settings
from analyses.walks.smoothing import smoothed
from evolve.cache import EvaluationCache
from evolve.evaluator import Evaluator
from evolve.executors import Where
from evolve.lineage import Individual
from landscape.errors import InputError
from landscape.problem import Problem, Simulated

TRIAL_BUDGET = 200
"""Evaluations a path, at most, of the plan's trial detection (on a free stand-in: the detector's own work)."""


@dataclass(frozen=True)
class BypassSettings:
    """What every pair's detection does; ``landscape bypass``'s flags take their defaults from these fields.

    Attributes:
        budget: Evaluations a path search, the same in both spaces (``None``: the search's advised budget
            for the problem, its body and its smoothing, which :class:`BypassStudy` fills in,
            :func:`~analyses.bypass.validated.advised_budget`: the one the power curve validated on the
            chaotic twin for a simulation, else the one it measured best at there, else the smooth
            family's; the path search's own default where there is none).
        replicates: Path searches a space (``None``: the power curve's for the search,
            :data:`~analyses.bypass.validated.VALIDATED_REPLICATES`).
        search: ``body``, ``follow`` or ``random`` (:func:`~analyses.bypass.detector.detect`).
        rule: ``best`` or ``median`` (``None``: the search's own).
        tolerance: The barrier that counts as none, fitness units (``None``: 5 % of the straight
            segment's fitness range).
        alpha: One minus the confidence of the difference's interval over replicates.
        quantile: The profile's low point (0: its minimum).
        align: Relabel B's hidden neurons to A's first (the biped only).
        seed: The first search's seed.
        starts: Search on the problem scored over this many starts (``None``: 5 for a simulated problem,
            whose single start hides bypasses, else as stored; :func:`~analyses.bypass.validated.smoothing_for`).
        measure_starts: Profile the paths over this many starts (``None``: 15 for a simulated problem, else
            on the searched problem).
    """

    budget: int | None = None
    replicates: int | None = None
    search: str = "follow"
    rule: str | None = None
    tolerance: float | None = None
    alpha: float = 0.05
    quantile: float = 0.0
    align: bool = True
    seed: int = 0
    starts: int | None = None
    measure_starts: int | None = None

    def __post_init__(self) -> None:
        """Refuses every value out of range, before any store is read.

        Raises:
            InputError: A budget under 1 or under the straight path, a search, rule or count out of range.
        """
        if self.search not in SEARCHES:
            raise InputError(f"--search {self.search!r}: expected one of {', '.join(SEARCHES)}")
        if self.budget is not None:
            if self.budget < 1:
                raise InputError(f"--budget {self.budget}: expected at least 1 evaluation a path")
            self.path.check_budget()
        if self.rule is not None and self.rule not in RULES:
            raise InputError(f"--rule {self.rule!r}: expected one of {', '.join(RULES)}")
        if self.replicates is not None and self.replicates < 1:
            raise InputError(f"--replicates {self.replicates}: expected at least 1")
        check_quantile(self.quantile)
        check_settings(self.tolerance, self.alpha)

    @property
    def path(self) -> PathSettings:
        """Every path search's settings (the budget filled in by :class:`BypassStudy` when not given)."""
        return PathSettings(budget=self.budget or PathSettings.budget)

    @property
    def searches(self) -> int:
        """Path searches a space: the replicates given, else the power curve's for the search."""
        return self.replicates if self.replicates is not None else VALIDATED_REPLICATES[self.search]


def detection_trial(a: np.ndarray, b: np.ndarray, search: str, budget: int, seed: int = 0) -> Callable[[Problem], int]:
    """A plan's trial (:class:`~analyses.budget.plan.Part`): one small detection of A and B on the problem given."""
    def trial(free: Problem) -> int:
        with Evaluator(free) as ev:
            return detect(ev, a, b, replicates=1, search=search, seed=seed,
                          settings=PathSettings(budget=min(budget, TRIAL_BUDGET))).evaluations

    return trial


@dataclass(frozen=True)
class BypassPair:
    """One pair's detection.

    Attributes:
        a: Individual A.
        b: Individual B.
        alignment: B's hidden neurons relabelled to A's (used when ``aligned``).
        aligned: Whether the detection took B relabelled.
        detection: The detector's answer.
    """

    a: Individual
    b: Individual
    alignment: Alignment
    aligned: bool
    detection: Detection

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: the two individuals, the relabelling, the detection."""
        a, b, al = self.a, self.b, self.alignment
        return {"a": a.id, "b": b.id, "run_a": a.run, "run_b": b.run, "logged_a": a.fitness, "logged_b": b.fitness,
                "aligned": self.aligned, "permutation": list(al.permutation), "distance_before": al.distance_before,
                "distance_after": al.distance_after, **self.detection.to_dict()}


@dataclass(frozen=True)
class BypassResult:
    """Every pair's detection and what they say together.

    Attributes:
        problem: The problem searched.
        settings: What every detection did.
        pairs: Each pair's detection, in order.
        test: The share of bypasses and the paired test of the barriers.
        warning: The budget's warning (below the validated one), or ``None``.
        minutes: Wall time of the detections.
        smoothing: (starts searched on, starts profiled on or None: as searched), as resolved for the problem.
    """

    problem: Problem
    settings: BypassSettings
    pairs: tuple[BypassPair, ...]
    test: PairsTest
    warning: str | None
    minutes: float
    smoothing: tuple[int, int | None] = (1, None)

    @property
    def evaluations(self) -> int:
        """Evaluations asked for, every pair's."""
        return sum(p.detection.evaluations for p in self.pairs)

    @property
    def rule(self) -> str | None:
        """The verdicts' rule."""
        first = self.pairs[0].detection.decision
        return first.rule if first is not None else None

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready (``summary.json``): the problem, every pair, the test, the settings, the cost."""
        s = self.settings
        return {"problem": self.problem.name, "pairs": [p.to_dict() for p in self.pairs], "test": self.test.to_dict(),
                "warning": self.warning,
                "settings": {"budget_per_path": s.budget, "replicates": s.searches, "quantile": s.quantile,
                             "search": s.search, "rule": self.rule, "tolerance": s.tolerance, "alpha": s.alpha,
                             "align": s.align, "seed": s.seed, "starts": self.smoothing[0],
                             "measure_starts": self.smoothing[1]},
                "evaluations": self.evaluations, "minutes": self.minutes}


@dataclass(frozen=True)
class BypassStudy:
    """One detection a pair, then the paired test over the pairs.

    Attributes:
        problem: The pairs' problem, as stored (smoothed by the settings' starts).
        pairs: ``(A, B)`` of each pair.
        settings: What every detection does.

    Raises:
        InputError: No pair, a problem without a body, or starts the problem does not have.
    """

    problem: Problem
    pairs: tuple[tuple[Individual, Individual], ...]
    settings: BypassSettings = BypassSettings()

    def __post_init__(self) -> None:
        if not self.pairs:
            raise InputError("no pair to test: give at least one pair of individuals")
        searched, _ = self.searched, self.measured  # starts a problem does not have are refused first
        if searched.layout.morphology_loci.size == 0:
            raise InputError(f"{searched.name} has no morphological locus: there is no body to free")
        s = self.settings
        if s.budget is None:  # the advised budget for this problem, body and smoothing (test-bypass's too)
            budget = advised_for(self.problem, s.search, *self.smoothing)
            object.__setattr__(self, "settings", replace(s, budget=budget or PathSettings.budget))
            self.settings.path.check_budget()

    @cached_property
    def smoothing(self) -> tuple[int, int | None]:
        """(starts searched on, starts profiled on or None): the settings', else by problem."""
        return smoothing_for(self.problem, self.settings.starts, self.settings.measure_starts)

    @cached_property
    def searched(self) -> Problem:
        """The problem the paths are searched on."""
        k = self.smoothing[0]
        return smoothed(self.problem, None if self.settings.starts is None and k == own_starts(self.problem) else k)

    @cached_property
    def measured(self) -> Problem | None:
        """The problem the paths are profiled on (``None``: the searched one)."""
        k = self.smoothing[1]
        return smoothed(self.problem, k) if k is not None else None

    @property
    def warning(self) -> str | None:
        """One line when the budget is below the one the power curve validated, else ``None``."""
        s = self.settings
        k, m = self.smoothing
        return budget_warning(s.budget, s.searches, s.search, int(self.problem.layout.morphology_loci.size),
                              landscape=landscape_for(self.problem), starts=k, measure_starts=m)

    def plan(self, where: Where) -> Plan:
        """The detections' evaluations, timed on the pairs' genomes, their own work by a trial detection."""
        s = self.settings
        search, profile = detection_evaluations(s.budget, s.searches, measured=self.measured is not None,
                                                settings=s.path)
        n = len(self.pairs)
        genomes = [ind.genome for pair in self.pairs for ind in pair]
        a, b = self.pairs[0]
        trial = detection_trial(a.genome, b.genome, s.search, s.budget, s.seed)
        if self.measured is not None:
            parts = [Part(self.searched, n * search, genomes, trial), Part(self.measured, n * profile, genomes, trial)]
        else:
            parts = [Part(self.searched, n * (search + profile), genomes, trial)]
        return make_plan("bypass", parts, where, bound="at most" if s.search == "random" else "about",
                         timed_on="the pairs' stored genomes", warnings=[self.warning, pairs_warning(n)])

    def run(self, where: Where, *, cache: str | None = None,
            progress: Callable[[int], None] | None = None) -> BypassResult:
        """Every pair's detection through one cache (``cache``: a file a rerun reads; default in memory)."""
        s = self.settings
        done = []
        started = time.perf_counter()
        with contextlib.ExitStack() as stack:
            shared = stack.enter_context(contextlib.closing(EvaluationCache(cache or ":memory:")))
            ev = stack.enter_context(Evaluator(self.searched, shared, where=where))
            measured = self.measured
            mv = None if measured is None else stack.enter_context(Evaluator(measured, shared, where=where))
            for a, b in self.pairs:
                al = align_hidden(self.searched.layout, a.genome, b.genome)
                d = detect(ev, a.genome, al.genome if s.align else b.genome, replicates=s.searches,
                           settings=s.path, quantile=s.quantile, seed=s.seed, search=s.search, rule=s.rule,
                           tolerance=s.tolerance, alpha=s.alpha, measure=mv)
                done.append(BypassPair(a, b, al, bool(s.align and al.applies), d))
                if progress is not None:
                    progress(1)
        minutes = (time.perf_counter() - started) / 60
        return BypassResult(self.searched, s, tuple(done), pairs_test([p.detection for p in done]), self.warning,
                            minutes, self.smoothing)


def write_bypass(result: BypassResult, folder: str | Path) -> None:
    """A figure a pair (``pair-A-B.png``) and ``summary.json``."""
    from analyses.bypass.figure import plot_detection, summary_line
    from analyses.output.report_folder import ReportFolder

    out = ReportFolder(folder)
    unit = "ul" if isinstance(result.problem, Simulated) else None
    for p in result.pairs:
        plot_detection(p.detection, out.file(f"pair-{p.a.id}-{p.b.id}.png"),
                       title=f"{p.a.id} and {p.b.id}: {summary_line(p.detection)}", unit=unit)
    out.write_json("summary.json", result.to_dict())


def bypass_summary(result: BypassResult) -> str:
    """A head line, one row a pair, the share of bypasses and the paired test."""
    from analyses.stats.text import render

    s, test = result.settings, result.test
    n = len(result.pairs)
    rule = "best replicate" if result.rule == "best" else "median of replicates"
    lines = [f"{result.problem.name}: {n} pair{'s' if n != 1 else ''}, {s.searches} searches a space of {s.budget} "
             f"evaluations each ({s.search} search, {rule}); {result.evaluations} evaluations, "
             f"{result.minutes:.1f} min",
             f"   A       B     f(A)     f(B)  straight  frozen    free  difference [{1 - s.alpha:.0%} interval]  "
             "verdict"]
    for p in result.pairs:
        d, v = p.detection, p.detection.decision
        assert v is not None
        interval = "" if v.interval is None else f"[{v.interval[0]:5.2f}, {v.interval[1]:5.2f}]"
        lines.append(f"{p.a.id:6d}  {p.b.id:6d} {d.fitness_a:8.3f} {d.fitness_b:8.3f} {d.straight.below_lower:8.3f} "
                     f"{v.frozen:7.3f} {v.free:7.3f}  {v.relative:6.2f} {interval:16s}  {d.verdict}")
    p_text = "n/a" if test.wilcoxon_p is None else f"{test.wilcoxon_p:.3g}"
    lines.append(f"bypass in {test.bypasses} of {test.pairs} pairs; frozen minus free barrier, median "
                 f"{test.median_difference:.3g}; one-sided Wilcoxon p = {p_text}")
    if test.comparison is not None:
        lines.append(render(test.comparison))
    return "\n".join(lines)

