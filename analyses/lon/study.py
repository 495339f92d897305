"""A LON study: the same sampling in several spaces of one problem, side by side, with its uncertainty.

For each space (the full space; the control-only space with the body frozen at the range
midpoints or at an evolved genome's body) on the same budget: the sample; then, for each node
identity asked (``rounded``: genes rounded at the chosen precision; ``basin``: those nodes joined
by barrier-free segments, :mod:`analyses.lon.basin`), its trace, the LON, MLON and CMLON and the
metrics with a bootstrap over runs; and the metrics at every precision of the sensitivity list
(rounded). The spaces share one evaluation cache (keyed by problem, so they do not mix), and the
basins' segment points go through it too, counted in the result. The study writes nothing: the
result holds what :mod:`analyses.lon.render` writes, so a report can be written again, or
differently, without sampling again.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, fields
from typing import Any

from analyses.lon.basin import Basins, BasinSettings, basin_identity
from analyses.lon.bootstrap import bootstrap_metrics
from analyses.lon.identity import check_precision, precision_sensitivity, trace_of
from analyses.lon.metrics import Networks, networks
from analyses.lon.sample import LonSample, LonSettings, sample_lon
from analyses.lon.trace import Trace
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
        sample: The sample itself (for comparisons; not in :meth:`to_dict`).
        namings: Each identity's naming of the sample (a precision, or its :class:`Basins`).
        traces: Each identity's trace of the sample (what the renderer writes as CSV).
        networks: Each identity's LON, MLON and CMLON (what the renderer writes and draws).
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
    traces: dict[str, Trace] = field(repr=False, compare=False, default_factory=dict)
    networks: dict[str, Networks] = field(repr=False, compare=False, default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready (the numbers: without the sample, namings, traces and networks)."""
        hidden = ("sample", "namings", "traces", "networks")
        return {f.name: getattr(self, f.name) for f in fields(self) if f.name not in hidden}


@dataclass(frozen=True)
class LonStudy:
    """The spaces of one study, on one colour scale.

    Attributes:
        spaces: Each space's result, in the order asked.
        precision: Decimals of the node identity (the basins start from it).
        limits: Lowest and highest fitness any run reached in any space: the figures' one scale.
        maximize: Whether higher fitness is better (always, for the problems sampled here).
    """

    spaces: tuple[SpaceResult, ...]
    precision: int
    limits: tuple[float, float]
    maximize: bool = True


def space_result(sample: LonSample, space: str, *, precision: int, precisions: Sequence[int],
                 fitness_precision: int | None, maximize: bool, minutes: float, resamples: int, seed: int,
                 namings: dict[str, int | Basins] | None = None,
                 basins: dict[str, Any] | None = None) -> SpaceResult:
    """One space's traces, networks and metrics under each naming.

    ``namings`` maps each identity to its naming (default: rounded at ``precision`` alone); the
    first is the result's ``metrics``.
    """
    namings = namings or {"rounded": precision}
    by_identity: dict[str, dict[str, Any]] = {}
    traces: dict[str, Trace] = {}
    nets: dict[str, Networks] = {}
    for identity, naming in namings.items():
        traces[identity] = trace_of(sample, naming, fitness_precision=fitness_precision, maximize=maximize)
        nets[identity] = networks(traces[identity], maximize=maximize)
        by_identity[identity] = bootstrap_metrics(sample, naming, fitness_precision=fitness_precision,
                                                  maximize=maximize, resamples=resamples, seed=seed)
    sensitivity = [{"precision": p, **m.to_dict()} for p, m in
                   precision_sensitivity(sample, precisions, fitness_precision=fitness_precision, maximize=maximize)]
    first = next(iter(by_identity.values()))
    return SpaceResult(space, sample.problem, sample.evaluations, sample.candidates, minutes, first, sensitivity,
                       by_identity, basins, sample, dict(namings), traces, nets)


def lon_study(spaces: Mapping[str, Any], settings: LonSettings, *, precision: int,
              precisions: Sequence[int] = (), fitness_precision: int | None = None, resamples: int = 200,
              identities: Sequence[str] = ("rounded",), basin: BasinSettings | None = None,
              where: Where | None = None, cache: EvaluationCache | str = MEMORY,
              progress: Callable[[int], None] | None = None) -> LonStudy:
    """Samples each space on the same settings and returns what it found (see the module docstring).

    Args:
        spaces: ``{name: problem}``; every problem is maximised.
        settings: Runs, budget per run, moves, seed (the same for every space).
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
            reached an optimum.
    """
    check_precision(precision)
    for p in precisions:
        check_precision(p)
    identities = check_identities(identities)
    shared = cache if isinstance(cache, EvaluationCache) else EvaluationCache(cache)
    out = []
    try:
        samples: dict[str, tuple[LonSample, float]] = {}
        for name, problem in spaces.items():  # every space sampled before the basins are sought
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
            out.append(space_result(sample, name, precision=precision, precisions=sorted({precision, *precisions}),
                                    fitness_precision=fitness_precision, maximize=True, minutes=minutes,
                                    resamples=resamples, seed=settings.seed, namings=namings, basins=cost))
    finally:
        if shared is not cache:
            shared.close()
    return LonStudy(tuple(out), precision, limits)
