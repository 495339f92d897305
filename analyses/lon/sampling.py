"""A LON sample as one study: its settings, its own plan (with the pilot's warnings), its run, its summary.

``landscape lon`` is these steps (``report-networks`` takes the same settings):

    with LonSampling(spaces, SamplingSettings(runs=20), cache="lon-cache.db").opened() as sampling:
        plan = sampling.plan(Where())      # counts, times, and pilots a climb a space
        study = sampling.run(Where())      # finds the pilots' evaluations in the cache
    summary = write_lon_report(study, "lon/", settings=sampling.given, warnings=plan.warnings)
    print(lon_table(summary))

A trace sampled by another tool is read by :func:`trace_networks`.
"""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from analyses.budget.counts import lon_evaluations
from analyses.budget.plan import Part, Plan, make_plan, workers_of
from analyses.lon.basin import BasinSettings
from analyses.lon.identity import check_precision
from analyses.lon.sample import LonSettings
from analyses.lon.study import LonStudy, check_identities, lon_study
from analyses.walks.steps import step_of
from evolve.cache import MEMORY, EvaluationCache
from evolve.executors import Where
from landscape.errors import InputError
from landscape.problem import Problem
from landscape.subspace import freeze_morphology

SPACES = ("full", "control", "body")
"""The spaces a sample takes: the full space, the body frozen at the midpoints, or at a stored genome's."""


def lon_spaces(problem: Problem, wanted: Sequence[str],
               body: Callable[[], tuple[int, np.ndarray]] | None = None) -> dict[str, Problem]:
    """The problems to sample, in ``wanted``'s order: ``full``, ``control`` and ``body-ID``.

    ``body`` gives the stored individual's id and genome; it is read only once the body space is
    reached, so the spaces' own refusals come first.

    Raises:
        InputError: On an unknown space, a control-only space of a problem without a body, or the
            body space without a stored individual.
    """
    unknown = [s for s in wanted if s not in SPACES]
    if unknown:
        raise InputError(f"--space {unknown[0]!r}: expected full, control or body")
    if problem.layout.morphology_loci.size == 0 and set(wanted) - {"full"}:
        raise InputError(f"{problem.name} has no morphological locus, so no control-only space; use --space full")
    out: dict[str, Problem] = {}
    for space in wanted:
        if space == "full":
            out["full"] = problem
        elif space == "control":
            out["control"] = freeze_morphology(problem)
        else:
            if body is None:
                raise InputError("--space body freezes the body at a stored individual's: add --store DB --body ID")
            ident, genome = body()
            out[f"body-{ident}"] = freeze_morphology(problem, genome)
    return out


@dataclass(frozen=True)
class SamplingSettings:
    """A LON sample and its node identity; the flags of ``lon`` and ``report-networks`` take their defaults here.

    Attributes:
        runs: Runs per space.
        budget: Evaluations per run.
        climb: The local search's move, as text (``replace:1``).
        kick: The perturbation, as text (``replace:K``, ``gaussian:SIGMA``, ``uniform:SHARE``).
        patience: Failed tries that end a climb.
        precision: Decimals of node identity.
        precisions: Also give the metrics at these precisions (the sensitivity).
        fitness_precision: Round fitness to this many decimals (``None``: not rounded).
        identity: ``rounded``, ``basin`` or both, in the order reported.
        basin_tolerance: With basin: the barrier allowed, a share of the lower optimum's |fitness|
            (``None``: :class:`BasinSettings`'s).
        basin_neighbours: With basin: nearest optima each optimum is tested against.
        basin_points: With basin: points evaluated inside each segment.
        resamples: Bootstrap resamples of the runs.
        seed: Seed of the sample.
        batch: Candidates of a climb evaluated at once (``None``: the workers; the sample is the same).
    """

    runs: int = LonSettings.runs  # the sample's own defaults stay LonSettings'
    budget: int = LonSettings.budget
    climb: str = "replace:1"
    kick: str = "replace:6"
    patience: int = LonSettings.patience
    precision: int = 2
    precisions: tuple[int, ...] = ()
    fitness_precision: int | None = None
    identity: tuple[str, ...] = ("rounded",)
    basin_tolerance: float | None = None
    basin_neighbours: int | None = None
    basin_points: int | None = None
    resamples: int = 200
    seed: int = LonSettings.seed
    batch: int | None = None

    def __post_init__(self) -> None:
        if self.budget < 2:
            raise InputError(f"--budget {self.budget}: expected at least 2 evaluations a run (a start and a step)")
        for p in (self.precision, *self.precisions,
                  *(() if self.fitness_precision is None else (self.fitness_precision,))):
            check_precision(p)
        object.__setattr__(self, "identity", check_identities(self.identity))
        given = {f"--basin-{k}": v for k, v in (("tolerance", self.basin_tolerance),
                                                 ("neighbours", self.basin_neighbours),
                                                 ("points", self.basin_points)) if v is not None}
        if "basin" not in self.identity and given:
            raise InputError(f"{next(iter(given))} applies to the basin identity: add --identity basin "
                             "(or rounded,basin)")
        step_of(self.climb)
        step_of(self.kick)

    def lon(self, workers: int) -> LonSettings:
        """The sample's settings, on this many workers."""
        return LonSettings(runs=self.runs, budget=self.budget, climb=step_of(self.climb), kick=step_of(self.kick),
                           patience=self.patience, seed=self.seed, batch=self.batch or max(1, workers))

    def basin(self) -> BasinSettings | None:
        """The basin identity's settings (``None`` without it): those given, :class:`BasinSettings`'s for the rest."""
        if "basin" not in self.identity:
            return None
        d = BasinSettings()
        return BasinSettings(
            tolerance=d.tolerance if self.basin_tolerance is None else self.basin_tolerance,
            neighbours=d.neighbours if self.basin_neighbours is None else self.basin_neighbours,
            points=d.points if self.basin_points is None else self.basin_points)


@dataclass(frozen=True)
class LonSampling:
    """The LON sample of each space on the same settings.

    Attributes:
        spaces: ``{name: problem}``, every problem maximised.
        settings: The sample's settings.
        starts: K of a smoothed problem (``None``: one start), for the record.
        cache: The evaluation cache: a file (a rerun simulates nothing again), one already open, or
            ``None``, in memory. Open it once with :meth:`opened` so the plan's pilots and the run share it.
    """

    spaces: Mapping[str, Problem]
    settings: SamplingSettings = SamplingSettings()
    starts: int | None = None
    cache: EvaluationCache | str | None = None

    @contextlib.contextmanager
    def opened(self) -> Iterator[LonSampling]:
        """This sampling with its cache open until the block ends: the pilots' evaluations are the run's, not lost."""
        if isinstance(self.cache, EvaluationCache):
            yield self
            return
        with contextlib.closing(EvaluationCache(self.cache or MEMORY)) as shared:
            yield replace(self, cache=shared)

    @property
    def given(self) -> dict[str, Any]:
        """The settings as ``summary.json`` records them."""
        s, basin = self.settings, self.settings.basin()
        return {"runs": s.runs, "budget": s.budget, "climb": s.climb, "kick": s.kick, "patience": s.patience,
                "seed": s.seed, "precision": s.precision, "fitness_precision": s.fitness_precision,
                "starts": self.starts, "identities": list(s.identity),
                "basin": None if basin is None else {"tolerance": basin.tolerance, "neighbours": basin.neighbours,
                                                     "points": basin.points}}

    def plan(self, where: Where, *, cache: EvaluationCache | None = None) -> Plan:
        """Every run's budget in every space and the basins' segments, timed; each space's pilot climb warns.

        The warnings are the pilots' (``full: ...``), as ``summary.json`` records them.

        The pilots climb run 0's first climb through ``cache`` (default: the sampling's), so the sample
        finds their evaluations there and nothing is spent twice.

        Raises:
            InputError: A move a space cannot take (a replacement of more loci than it has), before any work.
        """
        from analyses.lon.pilot import pilot_climb

        lon, basin = self.settings.lon(workers_of(where)), self.settings.basin()
        lon.check_moves(self.spaces.values())
        n = len(self.spaces) * lon_evaluations(lon.runs, lon.budget, lon.patience, basin)
        short = replace(lon, runs=1, budget=min(lon.budget, 200))

        def trial(free: Problem) -> int:
            with contextlib.suppress(InputError):  # a trial that reaches no optimum still took its time
                lon_study({"trial": free}, short, precision=self.settings.precision)
            return short.budget

        warnings = []
        for name, problem in self.spaces.items():
            line = pilot_climb(problem, lon, where=where, cache=cache or self.cache or MEMORY).warning()
            if line is not None:
                warnings.append(f"{name}: {line}")
        return make_plan("lon", [Part(next(iter(self.spaces.values())), n, None, trial)], where, bound="at most",
                         warnings=warnings)

    def run(self, where: Where, *, cache: EvaluationCache | str | None = None,
            progress: Callable[[int], None] | None = None) -> LonStudy:
        """The study: every space sampled, named under each identity, measured with its bootstrap.

        ``cache`` (default: the sampling's) is closed after unless it was open already.
        """
        s = self.settings
        cache = self.cache if cache is None else cache
        shared = cache if isinstance(cache, EvaluationCache) else EvaluationCache(cache or MEMORY)
        try:
            return lon_study(self.spaces, s.lon(workers_of(where)), precision=s.precision, precisions=s.precisions,
                             fitness_precision=s.fitness_precision, resamples=s.resamples, identities=s.identity,
                             basin=s.basin(), where=where, cache=shared, progress=progress)
        finally:
            if shared is not cache:
                shared.close()


def trace_networks(path: str | Path, *, maximize: bool, out: str | Path | None = None) -> dict[str, Any]:
    """A trace of any tool: its networks and metrics (written into ``out``, if given), and its warnings.

    Raises:
        InputError: On a trace that cannot be read or makes no network.
    """
    from analyses.lon.metrics import edge_kinds, lon_metrics, networks
    from analyses.lon.render import write_networks
    from analyses.lon.trace import read_trace
    from analyses.output.report_folder import ReportFolder

    trace = read_trace(path)
    try:
        nets = networks(trace, maximize=maximize)
    except ValueError as e:
        raise InputError(f"{path}: {e}") from None
    metrics = lon_metrics(trace, maximize=maximize)
    kinds = edge_kinds(nets.lon, maximize=maximize)
    summary = {"trace": str(path), "maximize": maximize, "transitions": len(trace), "edges": kinds,
               "metrics": metrics.to_dict(), "warnings": []}
    if kinds["worsening"] and not kinds["improving"]:
        flag = "pass --minimize" if maximize else "drop --minimize"
        summary["warnings"].append(f"every one of the trace's {kinds['worsening']} non-neutral edges worsens fitness "
                                   f"when {'maximising' if maximize else 'minimising'}: is lower fitness better? "
                                   f"{flag}")
    if out is not None:
        folder = ReportFolder(out)
        write_networks(nets, folder, "", maximize=maximize,
                       title=f"{path}: CMLON of {metrics.optima} optima, {metrics.funnels} funnels")
        folder.write_json("summary.json", summary)
    return summary


SHOWN = ["optima", "edges", "funnels", "global_sinks", "local_funnels", "global_funnel_proportion",
         "sink_strength", "global_strength", "neutral_share", "lon_funnels", "lon_global_sinks", "lon_neutral",
         "lon_global_strength", "lon_sink_strength", "success", "final_success", "deviation", "sink_fitness", "best"]


def lon_table(summary: dict[str, Any]) -> str:
    """The metrics of a summary side by side, a column a space (and identity), or a trace's in one line."""
    if "trace" in summary:
        m = summary["metrics"]
        return f"{summary['trace']}: " + ", ".join(f"{k} {v:.4g}" if isinstance(v, float) else f"{k} {v}"
                                                 for k, v in m.items())
    columns = [(r, identity) for r in summary["spaces"] for identity in r["identities"]]
    several = len(summary["settings"]["identities"]) > 1
    heads = [f"{r['space']} ({identity})" if several else r["space"] for r, identity in columns]
    lines = [f"{'metric':26s}" + "".join(f"{h[:28]:>30s}" for h in heads)]
    for n in SHOWN:
        cells = []
        for r, identity in columns:
            m = r["identities"][identity][n]
            ci = "" if m["low"] is None else f" [{m['low']:.3g}, {m['high']:.3g}]"
            cells.append(f"{m['value']:.3g}{ci}" if isinstance(m["value"], float) else f"{m['value']}{ci}")
        lines.append(f"{n:26s}" + "".join(f"{c:>30s}" for c in cells))
    lines.append(f"{'evaluations':26s}" + "".join(
        f"{r['evaluations'] + (r['basins']['evaluations'] if identity == 'basin' else 0):>30d}"
        for r, identity in columns))
    for r in summary["spaces"]:
        b = r["basins"]
        if b is not None:
            lines.append(f"{r['space']}: {b['nodes']} rounded nodes in {b['basins']} basins; {b['pairs']} segments "
                         f"tested, {b['joined']} joined; {b['evaluations']} segment points ({b['simulated']} "
                         f"simulated), {b['minutes']:.1f} min")
    return "\n".join(lines)
