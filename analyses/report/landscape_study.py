"""The landscape study of stored runs: every analysis of the landscape report, as results.

For each group of runs (a biped run set, or a synthetic problem) of the given stores, on each
landscape asked for (the single-start one the GA climbs, and the biped smoothed over K leaned
starts, ``SimConfig.starts``): random and ridge walks in the full space and with the body
frozen, a Fig. 6 plane, and bypass verdicts on pairs taken within runs, one per event
(:mod:`analyses.report.landscape_group`). Before them, the lineages in one PCA frame (no
evaluation) and, when asked, the smoothing study that chooses K.

This module evaluates and returns; it writes nothing. :mod:`analyses.report.landscape`
writes the report from what it returns. All evaluations go through one cache (a file, if given,
so that a killed study run again simulates nothing it had already simulated).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from analyses.budget.plan import Part, Plan, make_plan
from analyses.budget.power import pairs_warning
from analyses.output.groups import RunSetGroup, group_of
from analyses.output.tables import group_name, group_order
from analyses.projection.figure import Chain
from analyses.projection.lineages import read_lineages
from analyses.projection.pca import Projection, fit_pca
from analyses.report.landscape_group import Cost, GroupStudy, analyse_group, group_evaluations
from analyses.selection import open_lineage, within_run_pairs
from analyses.stats.multiplicity import HolmFamily, holm
from analyses.walks.smoothing import SmoothingSettings, SmoothingStudy, smoothed
from evolve.cache import MEMORY, EvaluationCache
from evolve.executors import Where
from evolve.lineage import Individual
from landscape.errors import InputError
from landscape.problem import Problem, Smoothable


@dataclass(frozen=True)
class LandscapeSettings:
    """The budgets of a landscape report.

    Attributes:
        walks: Random starts per group.
        length: Steps of each random and ridge walk.
        ridge_sigma: Gaussian step of the ridge walks, gene units.
        grid: Plane grid points from A's side to B's.
        budget: Evaluations per path search of the detector.
        replicates: Path searches per space and pair.
        improvements: Bypass pairs per group: up to this many best-so-far improvements that edit the
            body (parent and child, one pair an event), largest gains first.
        seed: Seed of the random starts, walks and searches.
        batch: Candidates of a ridge walk evaluated at once (the walks are the same for any batch).
        starts: The landscapes: 1 is the problem as evolved with a single start, K > 1 the biped
            scored over K starts (each evaluation costs K simulations).
        choose: The start counts of the smoothing study (none: no study).
        smoothing_sigma: The smoothing study's Gaussian step.
        smoothing_neighbours: Its steps around each final best.
    """

    walks: int = 4
    length: int = 100
    ridge_sigma: float = 0.01
    grid: int = 31
    budget: int = 1000
    replicates: int = 3
    improvements: int = 10
    seed: int = 0
    batch: int = 1
    starts: tuple[int, ...] = (1,)
    choose: tuple[int, ...] = ()
    smoothing_sigma: float = 1e-4
    smoothing_neighbours: int = 8

    def __post_init__(self) -> None:
        if self.budget < 1:
            raise InputError(f"--budget {self.budget}: expected at least 1 evaluation a path")

    def smoothing(self) -> SmoothingSettings:
        """The smoothing study's settings (K = 1 always among its start counts, the landscape the GA climbs)."""
        return SmoothingSettings(starts=tuple(sorted({1, *self.choose})), sigma=self.smoothing_sigma,
                                 neighbours=self.smoothing_neighbours, seed=self.seed)


@dataclass(frozen=True)
class StoredGroup:
    """One group's runs, as the stores hold them.

    Attributes:
        problem: The problem its runs evolved on.
        finals: Each run's final best.
        steps: ``(parent, child, gain)`` of each best-so-far improvement that edits the body.
    """

    problem: Problem
    finals: tuple[Individual, ...]
    steps: tuple[tuple[Individual, Individual, float], ...]


@dataclass(frozen=True)
class Smoothing:
    """The smoothing study of every biped final best, and its cost."""

    study: SmoothingStudy
    genomes: int
    simulations: int
    minutes: float


@dataclass(frozen=True)
class Lineages:
    """The lineages in one PCA frame fitted on the populations of a few generations.

    Attributes:
        generations: The generations whose populations the PCA was fitted on.
        projection: The PCA (None when the runs share no frame).
        chains: Each run's best of every generation.
        clouds: The populations of ``generations``.
        refusal: Why there is no frame (None when there is).
    """

    generations: tuple[int, ...]
    projection: Projection | None
    chains: tuple[Chain, ...]
    clouds: tuple[Chain, ...]
    refusal: str | None = None


@dataclass(frozen=True)
class Landscape:
    """One landscape's groups: ``k`` starts an evaluation (1: the GA's own landscape)."""

    k: int
    name: str
    groups: tuple[GroupStudy, ...]


@dataclass(frozen=True)
class LandscapeStudy:
    """Everything the landscape report shows.

    Attributes:
        stores: The stores, as given.
        settings: Its budgets.
        smoothing: The smoothing study (None unless asked and a group is the biped).
        lineages: The PCA of the lineages.
        landscapes: Each landscape's groups, in the order of ``settings.starts``.
        families: Holm's correction over each family of the report's paired tests (each finding's
            test, labelled ``<landscape>, <group>: <claim>``), by the findings' kind: ``bypass``, the
            paper's question, one test a group and landscape; ``walk``, the walk measures. Two
            families, so that the secondary measures do not take the bypass test's power.
    """

    stores: tuple[str, ...]
    settings: LandscapeSettings
    smoothing: Smoothing | None
    lineages: Lineages
    landscapes: tuple[Landscape, ...]
    families: dict[str, HolmFamily] = field(default_factory=dict)

    def costs(self) -> list[Cost]:
        """Every analysis's cost, in simulations (an evaluation over K starts counts K), in order."""
        out = [] if self.smoothing is None else [Cost("smoothing study", self.smoothing.simulations,
                                                      self.smoothing.minutes)]
        return out + [Cost(f"{ls.name}, {g.name}: {c.analysis}", c.evaluations * ls.k, c.minutes)
                      for ls in self.landscapes for g in ls.groups for c in g.costs]


def landscape_name(k: int) -> str:
    """How a landscape is called in the README."""
    return "single start" if k == 1 else f"smoothed over {k} starts"


def landscape_of(problem: Problem, k: int) -> Problem:
    """The group's problem on landscape ``k`` (a problem without starts only has its own).

    Raises:
        InputError: If ``k > 1`` and the problem has no starts.
    """
    if not isinstance(problem, Smoothable):
        if k != 1:
            raise InputError(f"--starts {k}: {problem.name} has no starts to smooth over; use --starts 1")
        return problem
    return smoothed(problem, k)


def read_groups(stores: Sequence[str], run_set: int | None = None) -> dict[Any, StoredGroup]:
    """Each group's problem, final bests and body-editing improvements (one pair an event: independent).

    Raises:
        InputError: If no run holds an evaluated generation.
    """
    found: dict[Any, dict[str, Any]] = {}
    for path in stores:
        with open_lineage(path, run_set) as lin:
            for run in lin.evaluated_runs():
                g = found.setdefault(lin.group(run), {"problem": lin.rebuild(run), "finals": [], "steps": []})
                g["finals"].append(lin.best(run))
            for parent, child in within_run_pairs(lin, "body"):
                found[lin.group(child.run)]["steps"].append((parent, child, child.fitness - parent.fitness))
    if not found:
        raise InputError(f"{', '.join(stores)}: no run holds an evaluated generation; evolve first")
    return {k: StoredGroup(g["problem"], tuple(g["finals"]), tuple(g["steps"])) for k, g in found.items()}


def _smoothing_count(groups: Iterable[StoredGroup], s: LandscapeSettings) -> int:
    """The smoothing study's simulations, as the plan counts them (0 when it does not run)."""
    from analyses.budget.counts import smoothing_evaluations

    if not s.choose:
        return 0
    return sum(smoothing_evaluations(len(g.finals), s.smoothing_neighbours, s.smoothing().starts)
               for g in groups if isinstance(g.problem, Smoothable))


def _smoothing(groups: dict[Any, StoredGroup], s: LandscapeSettings, cache: EvaluationCache,
               where: Where | None) -> Smoothing | None:
    biped = [g for g in groups.values() if isinstance(g.problem, Smoothable)]
    if not s.choose or not biped:
        return None
    t = time.perf_counter()
    genomes = [(f"final best id {f.id}", g.problem, f.genome) for g in biped for f in g.finals]
    study = s.smoothing().run(genomes, where=where, cache=cache)
    return Smoothing(study, len(genomes), sum(level.simulations for level in study.levels),
                     (time.perf_counter() - t) / 60)


def _lineages(stores: Sequence[str], run_set: int | None = None) -> Lineages:
    """The lineages in one PCA frame: fitted on the populations of the first, middle and last generation."""
    done = []
    for path in stores:
        with open_lineage(path, run_set) as lin:
            completed = lin.runs().set_index("run")["generations_completed"]
            done += [int(completed[run]) for run in lin.evaluated_runs()]
    last = min(done)  # every run has its first, middle and last generation
    generations = tuple(dict.fromkeys((0, last // 2, last)))
    try:
        chains, clouds = read_lineages(list(stores), generations, run_set=run_set)
    except InputError as e:
        return Lineages(generations, None, (), (), refusal=str(e))
    projection = fit_pca(np.vstack([c.genomes for c in clouds]))
    return Lineages(generations, projection, tuple(chains), tuple(clouds))


FAMILIES = {"bypass": "the bypass verdicts (one test a group and landscape)",
            "walk": "the walk comparisons (every measure, group and landscape)"}


def with_families(landscapes: Sequence[Landscape]) -> tuple[tuple[Landscape, ...], dict[str, HolmFamily]]:
    """The landscapes with each finding's test labelled by its landscape and group, and Holm over each family."""
    out: list[Landscape] = []
    tests: dict[str, list[Any]] = {kind: [] for kind in FAMILIES}
    for ls in landscapes:
        groups = []
        for g in ls.groups:
            findings = []
            for f in g.findings:
                if f.test is not None:
                    f = replace(f, test=replace(f.test, label=f"{ls.name}, {g.name}: {f.claim}"))
                    tests[f.kind].append(f.test)
                findings.append(f)
            bypass = g.bypass and replace(g.bypass, finding=next(f for f in findings if f.kind == "bypass"))
            groups.append(replace(g, findings=tuple(findings), bypass=bypass))
        out.append(replace(ls, groups=tuple(groups)))
    return tuple(out), {kind: holm(t, family=FAMILIES[kind]) for kind, t in tests.items() if t}


def study_landscape(stores: Sequence[str], *, settings: LandscapeSettings, where: Where | None = None,
                    cache: str | Path = MEMORY, progress: Callable[[str, int], None] | None = None,
                    run_set: int | None = None) -> LandscapeStudy:
    """Runs every analysis on every group of the stores and landscape.

    Args:
        stores: Lineage stores.
        settings: Budgets and landscapes.
        where: Where evaluations run.
        cache: The evaluation cache (a file keeps what a killed study simulated).
        progress: Called with the name of each analysis as it starts and the simulations the plan
            counts for it (a K-start evaluation counts K): they sum to the plan's total.
        run_set: Only the stores' runs of this run set.

    Raises:
        InputError: If no run has an evaluated generation, or a landscape cannot be made (K > 1
            for a problem without starts).
    """
    s = settings
    groups = read_groups(stores, run_set)
    problems = {(group, k): landscape_of(g.problem, k) for group, g in groups.items() for k in s.starts}
    landscapes = []
    shared = EvaluationCache(cache)
    try:
        if progress is not None and s.choose:
            progress("smoothing study", _smoothing_count(groups.values(), s))
        smoothing = _smoothing(groups, s, shared, where)
        lineages = _lineages(stores, run_set)
        for k in s.starts:
            studies = []
            for group in sorted(groups, key=group_order):
                g, problem, name = groups[group], problems[(group, k)], group_name(group)
                tag = str(group).replace(" ", "-") + ("" if k == 1 else f"-k{k}")
                title = name if problem.name in name else f"{name} ({problem.name})"
                physics = problem.config.to_dict() if isinstance(group_of(group), RunSetGroup) else None
                studies.append(analyse_group(problem, name, tag, title, g.finals, g.steps, settings=s, cache=shared,
                                             where=where, physics=physics, progress=None if progress is None else
                                             (lambda text, n, k=k: progress(f"K={k} {text}", n * k))))
            landscapes.append(Landscape(k, landscape_name(k), tuple(studies)))
    finally:
        shared.close()
    labelled, families = with_families(landscapes)
    return LandscapeStudy(tuple(stores), s, smoothing, lineages, labelled, families)


@dataclass(frozen=True)
class LandscapeReportStudy:
    """The landscape report's study of stores: its own plan, then its run (``landscape report-landscape``).

    Attributes:
        stores: Lineage stores.
        settings: Budgets and landscapes.
        run_set: Only the stores' runs of this run set.
    """

    stores: tuple[str, ...]
    settings: LandscapeSettings = LandscapeSettings()
    run_set: int | None = None

    def plan(self, where: Where) -> Plan:
        """Walks, planes, bypass verdicts and the smoothing study of every group, as :func:`study_landscape` runs them.

        Counted in single-start evaluations (one scored over K starts counts K, as the report's cost
        table counts simulations), timed on each group's final bests. Warns when the bypass budget is
        below the validated one, and when a group has too few pairs for its Wilcoxon test.

        Raises:
            InputError: What the run refuses first, before any work: no evaluated run, or K > 1 starts
                of a problem without starts.
        """
        from analyses.bypass.validated import budget_warning, landscape_for

        s = self.settings
        groups = read_groups(self.stores, self.run_set)
        landscapes = {(group, k): landscape_of(g.problem, k) for group, g in groups.items() for k in s.starts}
        chaotic = any(landscape_for(g.problem) == "chaotic" for g in groups.values())
        first = budget_warning(s.budget, s.replicates, "body", landscape="chaotic" if chaotic else "smooth")
        parts, warnings = [], [first]
        for group, g in groups.items():
            n, pairs = 0, 0
            for k in s.starts:
                evaluations, pairs = group_evaluations(landscapes[(group, k)], g.finals, g.steps, s)
                n += evaluations * k
            n += _smoothing_count([g], s)
            parts.append(Part(g.problem, n, [f.genome for f in g.finals]))
            loci = int(g.problem.layout.morphology_loci.size)
            if loci:
                warnings.append(pairs_warning(pairs, f" of bypass verdicts in {group_name(group)}"))
                line = budget_warning(s.budget, s.replicates, "body", loci, landscape=landscape_for(g.problem))
                if pairs and line != warnings[0]:
                    warnings.append(None if line is None else
                                    f"warning: {group_name(group)}: {line.removeprefix('warning: ')}")
        return make_plan("report-landscape", parts, where, bound="about", warnings=warnings,
                         timed_on="the final bests (an evaluation over K starts counted as K)")

    def run(self, where: Where | None = None, *, cache: str | Path = MEMORY,
            progress: Callable[[str, int], None] | None = None) -> LandscapeStudy:
        """Every analysis of every group and landscape (:func:`study_landscape`)."""
        return study_landscape(self.stores, settings=self.settings, where=where, cache=cache, progress=progress,
                               run_set=self.run_set)
