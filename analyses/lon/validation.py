"""The basin identity validated where the funnels are known: do runs that end in one funnel share it?

On :func:`landscape.funnels.funnel_problem` (two cones whose tops differ on every locus, bumps
that make each a cluster of local optima; or one cone), each case samples a LON, names its nodes
by rounding and by basin, and compares both with the planted answer (:func:`funnel_of` of each
run's last optimum):

- ``reached``: the planted funnels the runs ended in (the count a right identity gives);
- ``rounded``, ``basin``: the funnel counts (CMLON sinks) under each identity;
- ``agreement``: the share of pairs of runs that the basin identity gets right: two runs end at
  the same node exactly when they end in the same planted funnel (1.0: every run that ended in
  a funnel shares its node with every other run that ended there, and with no other);
- the cost: the sample's evaluations and the basins' segment points.

Beside it, :func:`tolerance_sweep` (the funnel count against the tolerance and the neighbours)
and :func:`barrier_split` (the barriers of every pair of optima, within a funnel and across).
``python -m analyses.lon.validation`` prints the three tables of ``docs/lon.md``.
"""

from __future__ import annotations

import time
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass, field
from itertools import combinations
from typing import Any

import numpy as np

from analyses.lon.basin import Basins, BasinSettings, barrier, basin_identity
from analyses.lon.identity import names_of, node_name, trace_of, used_optima
from analyses.lon.metrics import lon_metrics
from analyses.lon.sample import LonRun, LonSample, LonSettings, sample_lon
from analyses.walks.steps import ReplaceStep
from evolve.cache import MEMORY, EvaluationCache
from evolve.evaluator import Evaluator
from landscape.funnels import funnel_of, funnel_problem
from landscape.problem import Problem

LANDSCAPE = {"n_control": 60, "second": 0.95, "amplitude": 0.3}
"""The validation's landscape: 60 loci; the local funnel's top nearly as high as the global one's,
so random starts drain into both; bumps large enough that each funnel is a cluster of optima
with barriers between them."""


@dataclass(frozen=True)
class FunnelCase:
    """One sample on a landscape of known funnels, under both identities.

    Attributes:
        funnels: Funnels planted (1 or 2).
        seed: The sample's seed.
        runs: Its runs.
        reached: Planted funnels its runs ended in.
        rounded: Funnels (CMLON sinks) with nodes rounded at the precision.
        basin: Funnels with nodes by basin.
        agreement: Share of pairs of runs whose sharing of an end node (basin identity) matches
            their sharing of a planted funnel.
        basins: Basins the rounded nodes formed.
        evaluations: The sample's evaluations.
        segment_points: The basins' evaluations.
        minutes: Wall time of the case.
    """

    funnels: int
    seed: int
    runs: int
    reached: int
    rounded: int
    basin: int
    agreement: float
    basins: int
    evaluations: int
    segment_points: int
    minutes: float = field(compare=False)


def end_optimum(run: LonRun) -> int:
    """The optimum a run stood on when it ended (an index into its optima)."""
    stand = 0
    for _, b, accepted in run.transitions:
        if accepted:
            stand = b
    return stand


DEFAULT = LonSettings(climb=ReplaceStep(1), kick=ReplaceStep(6), budget=2000, patience=30)
"""The sampling of every case: the LON command's moves (the GA's), 2,000 evaluations a run."""


def funnel_sample(funnels: int, seed: int, *, runs: int = 10, settings: LonSettings | None = None,
                  landscape: dict[str, Any] | None = None) -> tuple[Any, LonSample]:
    """The landscape of ``funnels`` planted funnels and a LON sample of it."""
    problem = funnel_problem(funnels=funnels, **(landscape or LANDSCAPE))
    s = settings or DEFAULT
    return problem, sample_lon(problem, LonSettings(runs=runs, budget=s.budget, climb=s.climb, kick=s.kick,
                                                    patience=s.patience, seed=seed, batch=s.batch))


def score(problem: Problem, sample: LonSample, found: Basins) -> tuple[int, int, float]:
    """Planted funnels the runs ended in, the basin identity's funnels, and its pairs of runs right."""
    names = names_of(sample, found)
    ends = [(funnel_of(problem, r.optima[end_optimum(r)]), names[i][end_optimum(r)])
            for i, r in enumerate(sample.runs) if len(r.optima)]
    pairs = list(combinations(ends, 2))
    agreement = sum((a[0] == b[0]) == (a[1] == b[1]) for a, b in pairs) / len(pairs) if pairs else 1.0
    return len({f for f, _ in ends}), lon_metrics(trace_of(sample, found)).funnels, agreement


def funnel_case(funnels: int, seed: int, *, runs: int = 10, settings: LonSettings | None = None,
                basin: BasinSettings | None = None, precision: int = 3,
                landscape: dict[str, Any] | None = None) -> FunnelCase:
    """Samples one case and scores both identities against the planted funnels (module docstring)."""
    t = time.perf_counter()
    problem, sample = funnel_sample(funnels, seed, runs=runs, settings=settings, landscape=landscape)
    found = basin_identity(problem, sample, basin, precision=precision)
    reached, funnels_found, agreement = score(problem, sample, found)
    return FunnelCase(funnels, seed, runs, reached, lon_metrics(trace_of(sample, precision)).funnels, funnels_found,
                      agreement, found.basins, sample.evaluations, found.evaluations, (time.perf_counter() - t) / 60)


def funnel_validation(seeds: Sequence[int] = range(10), runs: Sequence[int] = (10, 30),
                      **kwargs: Any) -> list[FunnelCase]:
    """Every case: one and two funnels, each number of runs, each seed."""
    return [funnel_case(f, seed, runs=n, **kwargs) for f in (2, 1) for n in runs for seed in seeds]


def tolerance_sweep(seeds: Sequence[int] = range(5), tolerances: Sequence[float] = (0, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5),
                    neighbours: Sequence[int] = (5, 20), *, runs: int = 10, precision: int = 3,
                    **kwargs: Any) -> list[str]:
    """Markdown: the basin funnels of two-funnel samples at each tolerance and number of neighbours.

    Each seed's sample is drawn once and grouped at every setting (one cache, so a segment is
    evaluated once however many settings test it).
    """
    cells: dict[tuple[float, int], list[tuple[int, int, float]]] = {}
    cache = EvaluationCache(MEMORY)
    try:
        for seed in seeds:
            problem, sample = funnel_sample(2, seed, runs=runs, **kwargs)
            for k in neighbours:
                for tol in tolerances:
                    found = basin_identity(problem, sample, BasinSettings(tolerance=tol, neighbours=k),
                                           precision=precision, cache=cache)
                    cells.setdefault((tol, k), []).append(score(problem, sample, found))
    finally:
        cache.close()
    lines = ["| tolerance | neighbours | basin funnels (one a seed) | = funnels reached | run pairs right (worst) |",
             "|---|---|---|---|---|"]
    for (tol, k), got in cells.items():
        lines.append(f"| {tol:g} | {k} | {', '.join(str(f) for _, f, _ in got)} | "
                     f"{sum(r == f for r, f, _ in got)} of {len(got)} | {min(a for *_, a in got):.2f} |")
    return lines


def barrier_split(seeds: Sequence[int] = range(3), *, runs: int = 10, points: int = 9, precision: int = 3,
                  **kwargs: Any) -> list[str]:
    """Markdown: the barriers of every pair of sampled optima, within a planted funnel and across.

    Every pair, not only the nearest: the barriers the tolerance must tell apart. Each is relative
    to the lower optimum's fitness, as the basin identity judges it.
    """
    lines = ["| seed | optima | pairs within a funnel | their barrier: median, 95th percentile, max | "
             "pairs across | their barrier: min, median |", "|---|---|---|---|---|---|"]
    t = np.arange(1, points + 1) / (points + 1)
    for seed in seeds:
        problem, sample = funnel_sample(2, seed, runs=runs, **kwargs)
        seen: dict[str, tuple[np.ndarray, float]] = {}
        for run in sample.runs:
            for i in used_optima(run):
                seen.setdefault(node_name(run.optima[i], precision), (run.optima[i], float(run.fitness[i])))
        optima = list(seen.values())
        within, across = [], []
        with Evaluator(problem) as ev:
            for (a, fa), (b, fb) in combinations(optima, 2):
                profile = np.array([e.fitness for e in ev.evaluate([a + u * (b - a) for u in t])])
                rel = barrier((fa, fb), profile) / abs(min(fa, fb))
                (within if funnel_of(problem, a) == funnel_of(problem, b) else across).append(rel)
        w, x = np.array(within), np.array(across)
        lines.append(f"| {seed} | {len(optima)} | {len(w)} | {np.median(w):.3f}, {np.quantile(w, 0.95):.3f}, "
                     f"{w.max():.3f} | {len(x)} | " + (f"{x.min():.3f}, {np.median(x):.3f} |" if len(x) else "none |"))
    return lines


def table(cases: Sequence[FunnelCase]) -> list[str]:
    """Markdown: a row per landscape and number of runs, over its seeds."""
    lines = ["| planted funnels | runs | seeds | funnels reached | rounded funnels | basin funnels | "
             "basin = reached | run pairs right | evaluations a case (sample + segments) |",
             "|---|---|---|---|---|---|---|---|---|"]
    groups: dict[tuple[int, int], list[FunnelCase]] = {}
    for c in cases:
        groups.setdefault((c.funnels, c.runs), []).append(c)

    def spread(values: list[int]) -> str:  # "2 x8, 1 x2": each value and how many seeds gave it
        counts = Counter(values)
        return str(values[0]) if len(counts) == 1 else ", ".join(f"{v} x{n}" for v, n in sorted(counts.items(),
                                                                                                reverse=True))

    for (funnels, runs), group in groups.items():
        right = sum(c.basin == c.reached for c in group)
        lines.append(f"| {funnels} | {runs} | {len(group)} | {spread([c.reached for c in group])} | "
                     f"{spread([c.rounded for c in group])} | {spread([c.basin for c in group])} | "
                     f"{right} of {len(group)} | {min(c.agreement for c in group):.2f} (worst) | "
                     f"{group[0].evaluations} + {min(c.segment_points for c in group)}-"
                     f"{max(c.segment_points for c in group)} |")
    return lines


if __name__ == "__main__":
    start = time.perf_counter()
    for part in (table(funnel_validation()), tolerance_sweep(), barrier_split()):
        print("\n".join(part), end="\n\n", flush=True)
    print(f"{(time.perf_counter() - start) / 60:.1f} min")
