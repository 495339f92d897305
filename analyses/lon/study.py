"""A LON study: the same sampling in several spaces of one problem, side by side, with its uncertainty.

For each space (the full space; the control-only space with the body frozen at the range
midpoints or at an evolved genome's body) on the same budget: the sample; then, for each node
identity asked (``rounded``: genes rounded at the chosen precision; ``basin``: those nodes joined
by barrier-free segments, :mod:`analyses.lon.basin`), its trace (CSV in the shared format), the
LON, MLON and CMLON (GraphML, and a figure of the CMLON) and the metrics with a bootstrap over
runs; and the metrics at every precision of the sensitivity list (rounded). Files of the basin
identity carry ``-basin`` after the space's name, with ``{space}-basins.csv`` mapping each
rounded node to its basin. The spaces share one evaluation cache (keyed by problem, so they do
not mix), and the basins' segment points go through it too, counted in the result.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, fields
from typing import Any

from analyses.lon.basin import Basins, BasinSettings, basin_identity
from analyses.lon.bootstrap import bootstrap_metrics
from analyses.lon.figure import plot_network, write_graphml
from analyses.lon.identity import check_precision, precision_sensitivity, trace_of
from analyses.lon.metrics import networks
from analyses.lon.sample import LonSample, LonSettings, sample_lon
from analyses.output.report_folder import ReportFolder
from evolve.cache import MEMORY, EvaluationCache
from evolve.executors import Where
from landscape.errors import InputError

IDENTITIES = ("rounded", "basin")


def check_identities(identities: Sequence[str]) -> tuple[str, ...]:
    """The identities asked, each once, in order.

    Raises:
        InputError: On none, or on a name other than ``rounded`` and ``basin``.
    """
    unknown = [i for i in identities if i not in IDENTITIES]
    if unknown or not identities:
        raise InputError(f"node identity {unknown[0] if unknown else ''!r}: expected rounded, basin or both "
                         "(rounded,basin)")
    return tuple(dict.fromkeys(identities))


@dataclass(frozen=True)
class SpaceResult:
    """One space of a study.

    Attributes:
        space: Its name.
        problem: Its problem's name.
        evaluations: Candidates consumed over its runs (the budget spent).
        candidates: Candidates evaluated, consumed or not (what was simulated).
        minutes: Wall time of its sampling.
        metrics: ``{metric: {"value", "low", "high"}}`` under the first identity asked.
        sensitivity: ``[{"precision", metric: value, ...}]``, coarse to fine (rounded identity).
        identities: ``{identity: metrics}`` for every identity asked, in order.
        basins: The basin identity's settings and cost (``Basins.to_dict`` and its minutes), or None.
        sample: The sample itself (for comparisons; not written).
        namings: Each identity's naming of the sample (a precision, or its :class:`Basins`; not written).
    """

    space: str
    problem: str
    evaluations: int
    candidates: int
    minutes: float
    metrics: dict[str, Any]
    sensitivity: list[dict[str, Any]]
    identities: dict[str, dict[str, Any]]
    basins: dict[str, Any] | None
    sample: LonSample = field(repr=False, compare=False)
    namings: dict[str, int | Basins] = field(repr=False, compare=False, default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready (without the sample and the namings)."""
        return {f.name: getattr(self, f.name) for f in fields(self) if f.name not in ("sample", "namings")}


def write_space(sample: LonSample, space: str, folder: ReportFolder, *, precision: int, precisions: Sequence[int],
                fitness_precision: int | None, maximize: bool, minutes: float, resamples: int, seed: int,
                namings: dict[str, int | Basins] | None = None, basins: dict[str, Any] | None = None,
                limits: tuple[float, float] | None = None) -> SpaceResult:
    """Writes one space's traces, graphs and figures under each naming, and returns its numbers.

    ``namings`` maps each identity to its naming (default: rounded at ``precision`` alone); the
    first is the result's ``metrics``. ``limits`` is the figures' colour scale (shared by the
    spaces a study compares; by default each network's own).
    """
    namings = namings or {"rounded": precision}
    by_identity: dict[str, dict[str, Any]] = {}
    for identity, naming in namings.items():
        tag = space if identity == "rounded" else f"{space}-{identity}"
        trace = trace_of(sample, naming, fitness_precision=fitness_precision, maximize=maximize)
        trace.write(folder.file(f"{tag}-trace.csv"))
        nets = networks(trace, maximize=maximize)
        write_graphml(nets.lon, folder.file(f"{tag}-lon.graphml"))
        write_graphml(nets.mlon, folder.file(f"{tag}-mlon.graphml"))
        write_graphml(nets.cmlon, folder.file(f"{tag}-cmlon.graphml"))
        metrics = bootstrap_metrics(sample, naming, fitness_precision=fitness_precision, maximize=maximize,
                                    resamples=resamples, seed=seed)
        nodes = f"{metrics['optima']['value']} optima, precision {precision}" if identity == "rounded" else \
            f"{metrics['optima']['value']} basins of optima at precision {precision}"
        plot_network(nets.cmlon, folder.file(f"{tag}-cmlon.png"), maximize=maximize, limits=limits,
                     title=f"{space}: CMLON of {nodes}, {metrics['funnels']['value']} funnels\n{sample.problem}")
        if isinstance(naming, Basins):
            folder.write_csv(f"{space}-basins.csv", ["node", "basin"], sorted(naming.basin.items()))
        by_identity[identity] = metrics
    sensitivity = [{"precision": p, **m.to_dict()} for p, m in
                   precision_sensitivity(sample, precisions, fitness_precision=fitness_precision, maximize=maximize)]
    first = next(iter(by_identity.values()))
    return SpaceResult(space, sample.problem, sample.evaluations, sample.candidates, minutes, first, sensitivity,
                       by_identity, basins, sample, dict(namings))


def lon_study(spaces: Mapping[str, Any], settings: LonSettings, folder: ReportFolder, *, precision: int,
              precisions: Sequence[int] = (), fitness_precision: int | None = None, resamples: int = 200,
              identities: Sequence[str] = ("rounded",), basin: BasinSettings | None = None,
              where: Where | None = None, cache: EvaluationCache | str = MEMORY,
              progress: Callable[[int], None] | None = None) -> list[SpaceResult]:
    """Samples each space on the same settings and writes its files (see the module docstring).

    Args:
        spaces: ``{name: problem}``; every problem is maximised.
        settings: Runs, budget per run, moves, seed (the same for every space).
        folder: Where the files go.
        precision: Decimals of the node identity of the study (the basins start from it).
        precisions: Decimals of the sensitivity (the study's precision is always included).
        fitness_precision: Decimals fitness is rounded to, if any.
        resamples: Bootstrap resamples of the runs.
        identities: ``rounded``, ``basin`` or both, in the order they are reported.
        basin: The basin identity's tolerance, neighbours and points.
        where: Where evaluations run.
        cache: The evaluation cache, shared by the spaces.
        progress: Called with the evaluations of each round (and with each batch of segment points).

    Raises:
        InputError: On a precision out of range, an unknown identity, or a space where no run
            reached an optimum (before any file is written).
    """
    check_precision(precision)
    for p in precisions:
        check_precision(p)
    identities = check_identities(identities)
    shared = cache if isinstance(cache, EvaluationCache) else EvaluationCache(cache)
    out = []
    try:
        samples: dict[str, tuple[LonSample, float]] = {}
        for name, problem in spaces.items():  # every space sampled before a file is written
            t = time.perf_counter()
            sample = sample_lon(problem, settings, where=where, cache=shared, progress=progress)
            if not any(len(r.optima) for r in sample.runs):
                raise InputError(f"{name}: no run reached a local optimum in {settings.budget} evaluations: give its "
                                 "runs a larger --budget (or larger climb steps)")
            samples[name] = (sample, (time.perf_counter() - t) / 60)
        reached = [float(f) for s, _ in samples.values() for r in s.runs for f in r.fitness]
        limits = (min(reached), max(reached))  # one colour scale for the spaces a study compares
        for name, problem in spaces.items():
            sample, minutes = samples[name]
            namings: dict[str, int | Basins] = {}
            cost = None
            for identity in identities:
                if identity == "rounded":
                    namings[identity] = precision
                    continue
                t = time.perf_counter()
                found = basin_identity(problem, sample, basin, precision=precision, where=where, cache=shared,
                                       progress=progress)
                namings[identity] = found
                cost = {**found.to_dict(), "minutes": (time.perf_counter() - t) / 60}
            out.append(write_space(sample, name, folder, precision=precision,
                                   precisions=sorted({precision, *precisions}), fitness_precision=fitness_precision,
                                   maximize=True, minutes=minutes, resamples=resamples, seed=settings.seed,
                                   namings=namings, basins=cost, limits=limits))
    finally:
        if shared is not cache:
            shared.close()
    return out
