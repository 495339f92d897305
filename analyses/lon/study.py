"""A LON study: the same sampling in several spaces of one problem, side by side, with its uncertainty.

For each space (the full space; the control-only space with the body frozen at the range
midpoints or at an evolved genome's body) on the same budget: the sample, its trace at the
chosen precision (CSV in the shared format), the LON and CMLON (GraphML, and a figure of the
CMLON), the metrics with a bootstrap over runs, and the metrics at every precision of the
sensitivity list. The spaces share one evaluation cache (keyed by problem, so they do not mix).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, fields
from typing import Any

from analyses.lon.bootstrap import bootstrap_metrics
from analyses.lon.figure import plot_network, write_graphml
from analyses.lon.identity import check_precision, precision_sensitivity, trace_of
from analyses.lon.metrics import networks
from analyses.lon.sample import LonSample, LonSettings, sample_lon
from analyses.output.report_folder import ReportFolder
from evolve.cache import MEMORY, EvaluationCache
from evolve.executors import Where


@dataclass(frozen=True)
class SpaceResult:
    """One space of a study.

    Attributes:
        space: Its name.
        problem: Its problem's name.
        evaluations: Candidates consumed over its runs (the budget spent).
        candidates: Candidates evaluated, consumed or not (what was simulated).
        minutes: Wall time of its sampling.
        metrics: ``{metric: {"value", "low", "high"}}`` at the study's precision.
        sensitivity: ``[{"precision", metric: value, ...}]``, coarse to fine.
        sample: The sample itself (for comparisons; not written).
    """

    space: str
    problem: str
    evaluations: int
    candidates: int
    minutes: float
    metrics: dict[str, Any]
    sensitivity: list[dict[str, Any]]
    sample: LonSample = field(repr=False, compare=False)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready (without the sample)."""
        return {f.name: getattr(self, f.name) for f in fields(self) if f.name != "sample"}


def write_space(sample: LonSample, space: str, folder: ReportFolder, *, precision: int, precisions: Sequence[int],
                fitness_precision: int | None, maximize: bool, minutes: float, resamples: int,
                seed: int) -> SpaceResult:
    """Writes one space's trace, graphs and figure, and returns its numbers."""
    trace = trace_of(sample, precision, fitness_precision=fitness_precision, maximize=maximize)
    trace.write(folder.file(f"{space}-trace.csv"))
    nets = networks(trace, maximize=maximize)
    write_graphml(nets.lon, folder.file(f"{space}-lon.graphml"))
    write_graphml(nets.mlon, folder.file(f"{space}-mlon.graphml"))
    write_graphml(nets.cmlon, folder.file(f"{space}-cmlon.graphml"))
    metrics = bootstrap_metrics(sample, precision, fitness_precision=fitness_precision, maximize=maximize,
                                resamples=resamples, seed=seed)
    plot_network(nets.cmlon, folder.file(f"{space}-cmlon.png"), maximize=maximize,
                 title=f"{space}: CMLON of {metrics['optima']['value']} optima, "
                       f"{metrics['funnels']['value']} funnels, precision {precision}\n{sample.problem}")
    sensitivity = [{"precision": p, **m.to_dict()} for p, m in
                   precision_sensitivity(sample, precisions, fitness_precision=fitness_precision, maximize=maximize)]
    return SpaceResult(space, sample.problem, sample.evaluations, sample.candidates, minutes, metrics, sensitivity,
                       sample)


def lon_study(spaces: Mapping[str, Any], settings: LonSettings, folder: ReportFolder, *, precision: int,
              precisions: Sequence[int] = (), fitness_precision: int | None = None, resamples: int = 200,
              where: Where | None = None, cache: EvaluationCache | str = MEMORY,
              progress: Callable[[int], None] | None = None) -> list[SpaceResult]:
    """Samples each space on the same settings and writes its files (see the module docstring).

    Args:
        spaces: ``{name: problem}``; every problem is maximised.
        settings: Runs, budget per run, moves, seed (the same for every space).
        folder: Where the files go.
        precision: Decimals of the node identity of the study.
        precisions: Decimals of the sensitivity (the study's precision is always included).
        fitness_precision: Decimals fitness is rounded to, if any.
        resamples: Bootstrap resamples of the runs.
        where: Where evaluations run.
        cache: The evaluation cache, shared by the spaces.
        progress: Called with the evaluations of each round.
    """
    check_precision(precision)
    for p in precisions:
        check_precision(p)
    shared = cache if isinstance(cache, EvaluationCache) else EvaluationCache(cache)
    out = []
    try:
        for name, problem in spaces.items():
            t = time.perf_counter()
            sample = sample_lon(problem, settings, where=where, cache=shared, progress=progress)
            minutes = (time.perf_counter() - t) / 60
            out.append(write_space(sample, name, folder, precision=precision,
                                   precisions=sorted({precision, *precisions}), fitness_precision=fitness_precision,
                                   maximize=True, minutes=minutes, resamples=resamples, seed=settings.seed))
    finally:
        if shared is not cache:
            shared.close()
    return out
