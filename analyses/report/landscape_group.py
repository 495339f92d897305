"""One group of runs (a run set, a problem) on one landscape: walks, a Fig. 6 plane, bypass verdicts.

:mod:`analyses.report.landscape_study` calls this once per group and landscape (single start,
and each smoothed one). It evaluates and returns what it found, and writes nothing: the
renderer (:mod:`analyses.report.landscape`) turns it into tables, figures and prose, so
a report can be drawn again from its results without simulating anything.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from analyses.budget.counts import walk_evaluations
from analyses.bypass.align import align_hidden
from analyses.bypass.detector import Detection, detect
from analyses.bypass.pairs import PairsTest, pairs_test
from analyses.bypass.path import PathSettings, detection_evaluations
from analyses.output.tables import plural
from analyses.projection.plane import PlaneSample, axis, grid_for, plane_along, sample_plane
from analyses.report.conclusions import Finding, bypass_finding, paired_finding
from analyses.walks.steps import GaussianStep, ReplaceStep
from analyses.walks.study import WalkSettings, WalkSummary, run_walks, spread
from evolve.cache import EvaluationCache
from evolve.evaluator import Evaluator
from evolve.executors import Where
from evolve.lineage import Individual
from landscape.problem import Problem, Simulated

BYPASS_LABEL = "best-so-far improvements that edit the body"


@dataclass(frozen=True)
class Cost:
    """What one analysis spent: evaluations asked for and wall time."""

    analysis: str
    evaluations: int
    minutes: float


@dataclass(frozen=True)
class WalkSet:
    """The walks of one kind from every start, in every space, and their spreads.

    Attributes:
        label: ``random walks`` or ``ridge walks``.
        kind: The walk's kind (``random``, ``ridge``).
        move: The step, as the CLI spells it (``replace:1``, ``gaussian:0.01``).
        walks: Every walk's measures.
        spreads: Per ``"<space>, from <origin>s (<walks>)"``: each measure's median over walks,
            its 95 % bootstrap interval and the walks that gave it (:func:`spread`).
    """

    label: str
    kind: str
    move: str
    walks: tuple[WalkSummary, ...]
    spreads: dict[str, dict[str, Any]]


@dataclass(frozen=True)
class PlaneStudy:
    """A Fig. 6 plane through the two fittest final bests and a body axis.

    Attributes:
        sample: Fitness on its grid.
        a: The fittest final best.
        b: The second.
        axis: The body locus the plane's second axis runs along.
        starts: The starts each evaluation was scored over (1: the landscape the GA climbed).
        simulated: Whether the problem is simulated (its fitness in ul).
    """

    sample: PlaneSample
    a: Individual
    b: Individual
    axis: str
    starts: int
    simulated: bool


@dataclass(frozen=True)
class BypassStudy:
    """Bypass verdicts on pairs taken within runs, one per event, and their paired test.

    Attributes:
        pairs: ``(parent, child, kind)`` of each pair, largest gains first.
        detections: The detector's answer for each pair, in the same order.
        test: The one-sided Wilcoxon test over the pairs, with its effect size.
        finding: The test as a finding, for the comparison of landscapes.
    """

    pairs: tuple[tuple[Individual, Individual, str], ...]
    detections: tuple[Detection, ...]
    test: PairsTest
    finding: Finding


@dataclass(frozen=True)
class GroupStudy:
    """What one group gave on one landscape.

    Attributes:
        name: The group's name (``run set 2``, ``problem bypass-4c2m``).
        tag: Prefix of its files.
        title: Its heading.
        runs: Its runs (one final best each).
        physics: The physics of a biped run set (None for other problems).
        simulated: Whether fitness is a simulation's (in ul).
        body_loci: Its morphological loci (what the bypass detector's power depends on).
        walks: Random walks, then ridge walks.
        plane: The Fig. 6 plane (None without a body or with one run).
        bypass: The bypass verdicts (None without a body or a body-editing improvement).
        findings: Full against control-only, walks first, then the bypass test.
        costs: Each analysis's cost, in the order it ran.
    """

    name: str
    tag: str
    title: str
    runs: int
    physics: dict[str, Any] | None
    simulated: bool
    body_loci: int
    walks: tuple[WalkSet, ...]
    plane: PlaneStudy | None
    bypass: BypassStudy | None
    findings: tuple[Finding, ...]
    costs: tuple[Cost, ...]


def _walks(problem: Problem, finals: Sequence[Individual],
           s: Any) -> tuple[tuple[str, WalkSettings, list[tuple[str, np.ndarray]]], ...]:
    """``(label, settings, starts)`` of each walk set: random walks, then ridge walks.

    Random walks start from random genomes and the final bests, ridge walks from the final bests:
    what :func:`_walk_sets` runs and :func:`group_evaluations` counts.
    """
    rng = np.random.default_rng(s.seed)
    starts = [(f"random {r}", problem.layout.random(rng)) for r in range(s.walks)]
    from_finals = [(f"final best id {f.id}", f.genome) for f in finals]
    return (("random walks", WalkSettings("random", ReplaceStep(1), length=s.length, seed=s.seed, batch=s.batch),
             starts + from_finals),
            ("ridge walks", WalkSettings("ridge", GaussianStep(s.ridge_sigma), length=s.length, seed=s.seed,
                                         batch=s.batch), from_finals))


def _walk_count(w: WalkSettings, starts: Sequence[Any], spaces: tuple[str, ...]) -> int:
    """A walk set's evaluations (:mod:`analyses.budget.counts`' count: a ridge walk at its patience a step)."""
    return len(starts) * len(spaces) * walk_evaluations(w.kind, w.length, w.budget, w.patience, w.batch)


def _plane_count(problem: Problem, finals: Sequence[Individual], s: Any) -> int:
    """The Fig. 6 plane's grid points."""
    xs, ys = grid_for(_plane_of(problem, finals)[2], s.grid)
    return len(xs) * len(ys)


def _pair_count(s: Any) -> int:
    """A bypass detection's evaluations at its typical length."""
    return sum(detection_evaluations(s.budget, s.replicates))


def _walk_sets(problem: Problem, finals: Sequence[Individual], spaces: tuple[str, ...], s: Any, cache: EvaluationCache,
               where: Where | None, say: Callable[[str, int], None], costs: list[Cost],
               findings: list[Finding]) -> tuple[WalkSet, ...]:
    sets = []
    for label, settings, from_ in _walks(problem, finals, s):
        kind, step = settings.kind, settings.step
        say(label, _walk_count(settings, from_, spaces))
        t = time.perf_counter()
        done = run_walks(problem, from_, settings, spaces=spaces, where=where, cache=cache)
        walks = tuple(w for w, _ in done)
        costs.append(Cost(label, sum(w.evaluations for w in walks), (time.perf_counter() - t) / 60))
        by = {}
        for space in spaces:
            for origin in ("random", "final best"):
                chosen = [w for w in walks if w.space == space and w.start.startswith(origin)]
                if chosen:
                    by[f"{space}, from {origin}s ({len(chosen)})"] = spread(chosen, seed=s.seed)
        move = f"replace:{step.k}" if isinstance(step, ReplaceStep) else f"gaussian:{step.sigma:g}"
        sets.append(WalkSet(label, kind, move, walks, by))
        if len(spaces) > 1:
            for origin in ("random", "final best") if kind == "random" else ("final best",):
                for measure in (("correlation_length", "h_max") if kind == "random" else
                                ("max_distance", "plane_spread", "acceptance")):
                    findings.append(paired_finding(f"{label} from {origin}s: {measure}", list(walks), measure, origin,
                                                   seed=s.seed))
    return tuple(sets)


def _plane_of(problem: Problem, finals: Sequence[Individual]) -> tuple[Individual, Individual, Any]:
    """The two fittest final bests and the Fig. 6 plane through them along the first body locus."""
    a, b = sorted(finals, key=lambda f: -f.fitness)[:2]
    return a, b, plane_along(a.genome, b.genome, axis(len(problem.layout), int(problem.layout.morphology_loci[0])))


def _plane(problem: Problem, finals: Sequence[Individual], s: Any, cache: EvaluationCache, where: Where | None,
           costs: list[Cost]) -> PlaneStudy:
    a, b, plane = _plane_of(problem, finals)
    locus = int(problem.layout.morphology_loci[0])
    t = time.perf_counter()
    with Evaluator(problem, cache, where=where) as ev:
        sample = sample_plane(ev, plane, *grid_for(plane, s.grid))
    costs.append(Cost("Fig. 6 plane", sample.evaluations, (time.perf_counter() - t) / 60))
    simulated = isinstance(problem, Simulated)
    starts = int(problem.physics().get("starts", 1)) if isinstance(problem, Simulated) else 1
    return PlaneStudy(sample, a, b, problem.layout.loci[locus].name, starts, simulated)


def _bypass(problem: Problem, pairs: Sequence[tuple[Individual, Individual, str]], s: Any, cache: EvaluationCache,
            where: Where | None, costs: list[Cost], say: Callable[[str, int], None]) -> BypassStudy:
    t = time.perf_counter()
    found: list[Detection] = []
    with Evaluator(problem, cache, where=where) as ev:
        for k, (pa, pb, _) in enumerate(pairs):
            if k:  # a detection takes minutes on the biped: the log says which pair it is on
                pace = (time.perf_counter() - t) / k / 60
                say(f"bypass verdicts, pair {k + 1} of {len(pairs)} ({pace:.1f} min a pair so far)", _pair_count(s))
            genome_b = align_hidden(problem.layout, pa.genome, pb.genome).genome
            found.append(detect(ev, pa.genome, genome_b, replicates=s.replicates,
                                settings=PathSettings(budget=s.budget), seed=s.seed))
    costs.append(Cost("bypass verdicts", sum(d.evaluations for d in found), (time.perf_counter() - t) / 60))
    test = pairs_test(found)
    diffs = [d.difference for d in found]  # the verdict's barriers (the best replicates), as the test ranks them
    finding = bypass_finding(f"bypass verdicts, {BYPASS_LABEL}: frozen minus free barrier", test, diffs, seed=s.seed)
    return BypassStudy(tuple(pairs), tuple(found), test, finding)


def _spaces(problem: Problem) -> tuple[str, ...]:
    """The spaces walked: the full one, and with the body frozen when there is a body."""
    return ("full", "control") if problem.layout.morphology_loci.size else ("full",)


def _pairs(steps: Sequence[tuple[Individual, Individual, float]],
           s: Any) -> list[tuple[Individual, Individual, str]]:
    """The bypass pairs: the ``s.improvements`` largest gains (ties by the child's id), one pair an event."""
    return [(p, c, "improvement") for p, c, _ in sorted(steps, key=lambda x: (-x[2], x[1].id))[:s.improvements]]


def group_evaluations(problem: Problem, finals: Sequence[Individual],
                      steps: Sequence[tuple[Individual, Individual, float]], settings: Any) -> tuple[int, int]:
    """What :func:`analyse_group` will ask of one landscape (``problem``): its evaluations and its bypass pairs.

    The walk sets, plane and pairs are the ones it runs; the counts are :mod:`analyses.budget.counts`' (a ridge
    walk at its patience a step, a detection's searches at their typical length: about, not at most).
    """
    s, spaces = settings, _spaces(problem)
    n = sum(_walk_count(w, starts, spaces) for _, w, starts in _walks(problem, finals, s))
    if len(spaces) > 1 and len(finals) >= 2:
        n += _plane_count(problem, finals, s)
    pairs = len(_pairs(steps, s)) if len(spaces) > 1 else 0
    return n + pairs * _pair_count(s), pairs


def analyse_group(problem: Problem, name: str, tag: str, title: str, finals: Sequence[Individual],
                  steps: Sequence[tuple[Individual, Individual, float]], *, settings: Any, cache: EvaluationCache,
                  where: Where | None = None, physics: dict[str, Any] | None = None,
                  progress: Callable[[str, int], None] | None = None) -> GroupStudy:
    """Runs the walks, the plane and the bypass verdicts of one group on one landscape.

    Args:
        problem: The landscape (the group's problem, or its smoothed version).
        name: The group's name in the README.
        tag: Prefix of its files.
        title: Its heading.
        finals: The runs' final bests.
        steps: ``(parent, child, gain)`` of the lineages' morphological improvements.
        settings: The report's :class:`analyses.report.landscape_study.LandscapeSettings`.
        cache: The evaluation cache every analysis shares (keyed by problem, so landscapes do not mix).
        where: Where evaluations run.
        physics: The physics to state (a biped run set's).
        progress: Called with the name of each analysis as it starts and the evaluations
            :func:`group_evaluations` plans for it (so that a bar has a total and an ETA).
    """
    s = settings
    has_body = problem.layout.morphology_loci.size > 0
    spaces = _spaces(problem)
    costs: list[Cost] = []
    findings: list[Finding] = []

    def say(what: str, planned: int) -> None:
        if progress is not None:
            progress(f"{name}: {what}", planned)

    walks = _walk_sets(problem, finals, spaces, s, cache, where, say, costs, findings)
    plane = None
    if has_body and len(finals) >= 2:
        say("plane", _plane_count(problem, finals, s))
        plane = _plane(problem, finals, s, cache, where, costs)
    bypass = None
    if has_body:
        pairs = _pairs(steps, s)
        if pairs:
            say(f"bypass verdicts over {plural(len(pairs), 'pair')}", _pair_count(s))
            bypass = _bypass(problem, pairs, s, cache, where, costs, say)
            findings.append(bypass.finding)
    return GroupStudy(name, tag, title, len(finals), physics, isinstance(problem, Simulated),
                      int(problem.layout.morphology_loci.size), walks, plane, bypass, tuple(findings), tuple(costs))
