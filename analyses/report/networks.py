"""The network report's study: local optima networks, body free against frozen, and search trajectory networks.

For a problem with a body (the biped of run set 2, say), on each landscape asked for (the single
start, and the biped smoothed over K starts): LONs sampled on one budget in the full space and
in the control-only space with the body frozen at the range midpoints and, if given, at an
evolved genome's body; their metrics with bootstrap intervals over runs; the difference of each
control-only space from the full space with its interval; the metrics' sensitivity to the node
precision. Then the STNs of the given stores (one per run set and merged) and their sensitivity
to the partition. :func:`study_networks` computes all of it and writes nothing;
:mod:`analyses.report.networks_render` writes the README (what the intervals allow on the
paper's claim, and what everything cost), summary.json, traces, GraphML and figures from it.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from analyses.budget.plan import Plan
from analyses.lon.basin import BasinSettings
from analyses.lon.bootstrap import bootstrap_difference
from analyses.lon.sample import LonSample, LonSettings
from analyses.lon.study import LonStudy, lon_study
from analyses.output.settings import physics_text
from analyses.stats.multiplicity import HolmFamily, holm
from analyses.stats.two_groups import GroupComparison, compare_groups
from analyses.stn.study import Partition, StnStudy, stn_study
from analyses.walks.smoothing import smoothed
from evolve.cache import MEMORY, EvaluationCache
from evolve.executors import Where
from landscape.errors import InputError
from landscape.problem import Problem, Simulated
from landscape.subspace import freeze_morphology


@dataclass(frozen=True)
class NetworkSettings:
    """The budgets and choices of a network report.

    Attributes:
        lon: The LON sampling of every space (runs, budget per run, moves, seed).
        precision: Decimals of node identity of the study (the basins start from it).
        identity: ``rounded`` (genes rounded at the precision) or ``basin`` (those joined by
            barrier-free segments, :mod:`analyses.lon.basin`).
        basin: The basin identity's tolerance, neighbours and points.
        precisions: The precision sensitivity.
        fitness_precision: Decimals fitness is rounded to (None: exact).
        resamples: Bootstrap resamples of the runs.
        starts: The landscapes (1: single start; K > 1: the biped over K starts).
        stn_precision: Decimals of the STN's hypercube.
        stn_precisions: Its sensitivity, hypercubes.
        stn_grids: Its sensitivity, PCA grids.
    """

    lon: LonSettings = field(default_factory=LonSettings)
    precision: int = 2
    identity: str = "rounded"
    basin: BasinSettings = field(default_factory=BasinSettings)
    precisions: tuple[int, ...] = (0, 1, 2, 3, 4)
    fitness_precision: int | None = None
    resamples: int = 200
    starts: tuple[int, ...] = (1,)
    stn_precision: int = 1
    stn_precisions: tuple[int, ...] = (0, 1, 2)
    stn_grids: tuple[int, ...] = (10, 20)

    def __post_init__(self) -> None:
        from analyses.lon.identity import check_precision

        for p in (self.stn_precision, *self.stn_precisions):  # an STN's hypercube: decimals as a LON node's
            check_precision(p)


def spaces_of(problem: Problem, body: tuple[str, np.ndarray] | None) -> dict[str, Any]:
    """Full; control with the body at the midpoints; and, given ``(label, genome)``, at that genome's body.

    Raises:
        InputError: If the problem has no morphological locus.
    """
    if problem.layout.morphology_loci.size == 0:
        raise InputError(f"{problem.name} has no morphological locus: nothing to free or freeze")
    out = {"full": problem, "control (midpoints)": freeze_morphology(problem)}
    if body is not None:
        out[f"control (body of {body[0]})"] = freeze_morphology(problem, body[1])
    return out


def _tag(space: str, k: int) -> str:
    base = space.replace(" (", "-").replace(")", "").replace(" ", "-")
    return base if k == 1 else f"{base}-k{k}"


@dataclass(frozen=True)
class LandscapeNetworks:
    """The LONs of one landscape: its study, and each control-only space against the full one.

    Attributes:
        starts: The landscape (1: single start; K > 1: the biped over K starts).
        labels: The spaces' names as the report shows them, in the study's order (``full`` first).
        study: Its LON study (the spaces named as their files are: :func:`_tag`).
        differences: ``{label: {metric: difference, interval, shown}}`` of each control-only space.
        per_run: Each control-only space against the full one on each of :data:`PER_RUN`, run by
            run (two-sided Mann-Whitney, A12 and what it could detect).
    """

    starts: int
    labels: tuple[str, ...]
    study: LonStudy = field(repr=False)
    differences: dict[str, dict[str, Any]]
    per_run: tuple[GroupComparison, ...] = ()


@dataclass(frozen=True)
class NetworkReport:
    """Everything the network report shows, computed.

    Attributes:
        problem: The problem's name.
        physics: The physics its LONs were sampled under (:func:`physics_text`), or None (not simulated).
        settings: The budgets and choices.
        landscapes: ``{K: its LONs}``, in the order of ``settings.starts``.
        stn: The STNs of the stores, or None without stores.
        family: Holm's correction over every per-run test of the report (None without any).
        body: Where the frozen evolved body comes from among the STN stores' final bests (None without a
            body or stores): "the fittest of their N runs" or which it is, so a reader knows of which runs.
        loci: The genome's loci (how many dimensions a location of the STNs is shared in).
    """

    problem: str
    physics: str | None
    settings: NetworkSettings
    landscapes: dict[int, LandscapeNetworks]
    stn: StnStudy | None
    family: HolmFamily | None = None
    body: str | None = None
    loci: int = 0

    def per_run(self) -> list[GroupComparison]:
        """Every per-run test, landscape by landscape."""
        return [c for ls in self.landscapes.values() for c in ls.per_run]


PER_RUN = ("best fitness", "optima reached", "kicks accepted")
"""What a run gives on its own, so spaces compare run against run: the fittest optimum it reached,
how many distinct optima it stood on (at the study's precision), and the share of its kicks whose
climb ended at an optimum at least as fit (how easily it left the funnel it was in). Network
metrics such as the funnel count are one number per sample; these have a value per run, so a
rank test, its effect size and its detectable effect apply."""


def run_rows(sample: LonSample, precision: int) -> list[dict[str, Any]]:
    """Each run's values behind the per-run tests (None where a run gives none), and what they come from."""
    rows = []
    for i, r in enumerate(sample.runs):
        accepted = sum(a for *_, a in r.transitions)
        rows.append({"run": i, "best fitness": float(np.max(r.fitness)) if len(r.fitness) else None,
                     "optima reached": len(np.unique(np.round(r.optima, precision), axis=0))
                     if len(r.fitness) else None,
                     "kicks": len(r.transitions), "kicks climbing at least as fit": int(accepted),
                     "kicks accepted": accepted / len(r.transitions) if r.transitions else None,
                     "evaluations": r.evaluations})
    return rows


def body_source(stores: Sequence[str], genome: np.ndarray) -> str:
    """Which of the stores' final bests the body is (by its body genes), and its rank by fitness among them."""
    from analyses.selection import final_bests
    from evolve.lineage import Lineage

    finals = []
    for path in stores:
        with Lineage(path) as lin:
            for best in final_bests(lin):
                morph = lin.rebuild(best.run).layout.morphology_loci
                finals.append((best, path, morph))
    ranked = sorted(finals, key=lambda f: -f[0].fitness)
    for rank, (best, path, morph) in enumerate(ranked, start=1):
        if len(best.genome) == len(genome) and np.array_equal(best.genome[morph], np.asarray(genome)[morph]):
            which = ("the fittest" if rank == 1 else f"number {rank} by fitness") + f" of the {len(finals)} runs' " \
                "final bests of the STN stores"
            return (f"the body of the final best of run {best.run} of {path} (fitness {best.fitness:.4g}), {which} "
                    "(the runs this report read, not necessarily every run of its run set)")
    return f"a body that is no final best of the {len(finals)} runs of the STN stores"


def run_measures(sample: LonSample, precision: int) -> dict[str, list[float]]:
    """Each run's value of every :data:`PER_RUN` measure (a run with no optimum or no kick gives none)."""
    out: dict[str, list[float]] = {m: [] for m in PER_RUN}
    for r in sample.runs:
        if len(r.fitness):
            out["best fitness"].append(float(np.max(r.fitness)))
            out["optima reached"].append(float(len(np.unique(np.round(r.optima, precision), axis=0))))
        if r.transitions:
            out["kicks accepted"].append(sum(accepted for *_, accepted in r.transitions) / len(r.transitions))
    return out


def _per_run(k: int, labels: Sequence[str], samples: dict[str, LonSample], s: NetworkSettings) -> list[GroupComparison]:
    full = run_measures(samples["full"], s.precision)
    tests = []
    for name in labels[1:]:
        mine = run_measures(samples[name], s.precision)
        for m in PER_RUN:
            if len(mine[m]) >= 2 and len(full[m]) >= 2:
                tests.append(compare_groups(mine[m], full[m], names=(name, "full"), alternative="two-sided",
                                            seed=s.lon.seed, label=f"{_landscape_name(k)}, {name} vs full: {m}"))
    return tests


def _landscape_name(k: int) -> str:
    return "single start" if k == 1 else f"{k} starts"


def _base(problem: Problem, k: int) -> Problem:
    """The landscape ``k``: the problem itself at one start, else smoothed over ``k`` (refused without starts)."""
    return problem if k == 1 else smoothed(problem, k)


def _landscape(problem: Problem, body: tuple[str, np.ndarray] | None, k: int, s: NetworkSettings,
               cache: EvaluationCache, where: Where | None,
               progress: Callable[[int], None] | None) -> LandscapeNetworks:
    spaces = spaces_of(_base(problem, k), body)
    named = {_tag(name, k): space for name, space in spaces.items()}
    study = lon_study(named, s.lon, precision=s.precision, precisions=s.precisions,
                      fitness_precision=s.fitness_precision, resamples=s.resamples, identities=(s.identity,),
                      basin=s.basin, where=where, cache=cache, progress=progress)
    labels = tuple(spaces)
    by_label = dict(zip(labels, study.spaces, strict=True))
    full = by_label["full"]
    differences = {name: bootstrap_difference(by_label[name].sample, full.sample, by_label[name].namings[s.identity],
                                              identity_b=full.namings[s.identity],
                                              fitness_precision=s.fitness_precision, resamples=s.resamples,
                                              seed=s.lon.seed)
                   for name in labels[1:]}
    per_run = _per_run(k, labels, {label: r.sample for label, r in by_label.items()}, s)
    return LandscapeNetworks(k, labels, study, differences, tuple(per_run))


def study_networks(problem: Problem, settings: NetworkSettings, *, body: tuple[str, np.ndarray] | None = None,
                   stores: Sequence[str] = (), where: Where | None = None, cache: str | Path = MEMORY,
                   progress: Callable[[int], None] | None = None) -> NetworkReport:
    """Samples every LON and builds every STN of the module docstring; writes nothing.

    Raises:
        InputError: If the problem has no body, a landscape K > 1 is asked of a problem other
            than the biped, or the STN stores hold runs of layouts that share no frame (all before
            any evaluation).
    """
    s = settings
    spaces_of(problem, body)  # refuse a problem without a body before any work
    for k in s.starts:
        if k > 1:
            smoothed(problem, k)
    stn = None
    if stores:  # first: it evaluates nothing, and stores it cannot read are refused before the sampling
        stn = stn_study(stores, Partition("hypercube", s.stn_precision),
                        [Partition("hypercube", p) for p in s.stn_precisions] +
                        [Partition("pca", c) for c in s.stn_grids])
    landscapes: dict[int, LandscapeNetworks] = {}
    shared = EvaluationCache(cache)
    try:
        for k in s.starts:
            landscapes[k] = _landscape(problem, body, k, s, shared, where, progress)
    finally:
        shared.close()
    physics = physics_text(problem.physics()) if isinstance(problem, Simulated) else None
    tests = [c for ls in landscapes.values() for c in ls.per_run]
    family = holm(tests, family="the report's per-run tests") if tests else None
    source = body_source(stores, body[1]) if body is not None and stores else None
    return NetworkReport(problem.name, physics, s, landscapes, stn, family, source, len(problem.layout))


@dataclass(frozen=True)
class NetworkReportStudy:
    """The network report's study: its own plan, then its run (``landscape report-networks``).

    Attributes:
        problem: The problem of the LONs (with a body).
        settings: The budgets and choices.
        body: ``(label, genome)`` of an evolved body to freeze as well (None: the midpoints alone).
        stores: Lineage stores for the STNs.
    """

    problem: Problem
    settings: NetworkSettings = NetworkSettings()
    body: tuple[str, np.ndarray] | None = None
    stores: tuple[str, ...] = ()

    @property
    def spaces(self) -> dict[str, Any]:
        """The spaces sampled on every landscape (:func:`spaces_of`)."""
        return spaces_of(self.problem, self.body)

    def plan(self, where: Where) -> Plan:
        """Every run's budget in every space of every landscape (its STNs evaluate nothing), and the pilot's warning.

        An evaluation over K starts counts K. The pilot (:func:`analyses.lon.pilot.pilot_climb`) climbs
        run 0's first climb in the full space through a cache of its own, so the report's counts stay as
        they were: it costs at most one climb, or one run's budget.

        Raises:
            InputError: What the run refuses, before any work: a problem without a body, K > 1 starts
                of a problem without starts, a move a space cannot take.
        """
        from analyses.budget.counts import lon_evaluations
        from analyses.budget.plan import Part, make_plan
        from analyses.lon.pilot import pilot_climb

        s, n = self.settings, 0
        spaces_of(self.problem, self.body)  # a problem without a body is refused first, as the run refuses it
        basin = s.basin if s.identity == "basin" else None
        landscapes = {k: spaces_of(_base(self.problem, k), self.body) for k in s.starts}  # as _landscape samples
        for k, spaces in landscapes.items():
            s.lon.check_moves(spaces.values())
            n += k * len(spaces) * lon_evaluations(s.lon.runs, s.lon.budget, s.lon.patience, basin)
        line = pilot_climb(self.problem, s.lon, where=where).warning()
        return make_plan("report-networks", [Part(self.problem, n)], where, bound="at most",
                         warnings=[] if line is None else [f"full: {line}"])

    def run(self, where: Where | None = None, *, cache: str | Path = MEMORY,
            progress: Callable[[int], None] | None = None) -> NetworkReport:
        """Every LON and STN (:func:`study_networks`)."""
        return study_networks(self.problem, self.settings, body=self.body, stores=self.stores, where=where,
                              cache=cache, progress=progress)
