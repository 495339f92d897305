"""The bypass detectors' power curve as one study: its settings, its own plan, its run, a writer, a summary.

``landscape bypass-power`` is these five steps; a notebook takes the same ones:

    study = PowerStudy(PowerSettings(seeds=5, budgets=(5000,), detectors=("new",)))
    plan = study.plan(Where())
    result = study.run()
    write_power(result, "power/")
    print(power_table(result))
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

from analyses.budget.plan import Part, Plan, make_plan
from analyses.bypass.body_curve import CurveSettings
from analyses.bypass.bypass_study import detection_trial
from analyses.bypass.follow_settings import FollowSettings
from analyses.bypass.path import PathSettings, detection_evaluations
from analyses.bypass.power import (
    DEFAULT_KINDS,
    DETECTORS,
    PowerCurve,
    PowerPoint,
    Trial,
    check_request,
    family_problem,
    path_budget,
    power_curve,
)
from evolve.executors import Where
from landscape.bypass_family import BypassShape
from landscape.problem import Problem
from landscape.synthetic import bypass_family_peaks


@dataclass(frozen=True)
class PowerSettings:
    """What a power curve runs; ``landscape bypass-power``'s flags take their defaults from these fields.

    Attributes:
        family: Sizes and shape of the bypass family (its kind and seed are what the curve varies).
        seeds: Seeds of the family.
        first_seed: The first seed.
        budgets: Evaluations a detection (both spaces, every replicate).
        detectors: Names in :data:`~analyses.bypass.power.DETECTORS`.
        kinds: The members of each seed tried.
        starts: Search on the member smoothed over this many starts (``None``: one).
        measure_starts: Profile the paths on the member smoothed over this many starts (``None``: as searched).
    """

    family: dict[str, Any] = field(default_factory=dict)
    seeds: int = 20
    first_seed: int = 0
    budgets: tuple[int, ...] = (2000, 5000, 10000, 20000)
    detectors: tuple[str, ...] = ("old", "new")
    kinds: tuple[str, ...] = DEFAULT_KINDS
    starts: int | None = None
    measure_starts: int | None = None

    def __post_init__(self) -> None:
        """Refuses an unknown detector or kind and empty lists, before any problem is built.

        Raises:
            InputError: Naming the value and what is expected.
        """
        check_request(self.detectors, self.kinds, self.seed_list, self.budgets)

    @property
    def seed_list(self) -> list[int]:
        """The family's seeds, in order."""
        return list(range(self.first_seed, self.first_seed + self.seeds))

    @property
    def detections(self) -> int:
        """Detections the curve runs: every detector at every budget on every member of every seed."""
        return len(self.detectors) * len(self.budgets) * self.seeds * len(self.kinds)

    @property
    def nominal(self) -> int:
        """Evaluations the budgets ask for in all (seeds x kinds x detectors x budgets)."""
        return len(self.detectors) * len(self.kinds) * self.seeds * sum(self.budgets)


def search_defaults() -> dict[str, Any]:
    """The searches' and the family's default settings, as a resumed suite must find them (JSON's types).

    A case's flags do not say everything that decides its trials: a new rule of the follow search
    comes with a setting of its own (its sites, its seed share), so a curve written under other
    defaults is another measurement, and a suite must not pool it with this code's.
    """
    found = {"path": asdict(PathSettings()), "curve": asdict(CurveSettings()), "follow": asdict(FollowSettings()),
             "shape": asdict(BypassShape()), "detectors": {name: asdict(d) for name, d in DETECTORS.items()}}
    return dict(json.loads(json.dumps(found)))


@dataclass(frozen=True)
class PowerResult:
    """A power curve, what it was run with, and its cost.

    Attributes:
        settings: What was run.
        curve: The trials and their rates per detector and budget.
        minutes: Wall time of the trials.
    """

    settings: PowerSettings
    curve: PowerCurve
    minutes: float

    @property
    def evaluations(self) -> int:
        """Evaluations every detection asked for."""
        return sum(t.evaluations for t in self.curve.trials)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready (``power.json``): the curve, its trials, the cost, the seeds, budgets and kinds, the defaults."""
        s = self.settings
        return self.curve.to_dict() | {"minutes": self.minutes, "evaluations": self.evaluations,
                                       "seeds": s.seed_list, "budgets": list(s.budgets), "kinds": list(s.kinds),
                                       "defaults": search_defaults()}


@dataclass(frozen=True)
class PowerStudy:
    """Every detector at every budget on every member of every seed of the family.

    Attributes:
        settings: What the curve runs.

    Raises:
        InputError: A family the factory refuses, or a budget too small for a detector (before any trial).
    """

    settings: PowerSettings = PowerSettings()

    def __post_init__(self) -> None:
        s, first = self.settings, self.first  # a bad family and bad starts are refused before any trial
        for k in (s.starts, s.measure_starts):
            if k is not None:
                first.with_starts(k)
        for d in s.detectors:
            for b in s.budgets:
                path_budget(b, DETECTORS[d])

    @cached_property
    def first(self) -> Problem:
        """The first member (its kind and seed the first), as the plan times it."""
        s = self.settings
        return family_problem(s.family, s.kinds[0], s.first_seed)

    def plan(self, where: Where | None = None) -> Plan:
        """The detections' evaluations, timed on the first member's peaks, their own work by a trial detection."""
        random = all(DETECTORS[d].search == "random" for d in self.settings.detectors)
        return make_plan("bypass-power", self.parts(), where or Where(), bound="at most" if random else "about",
                         timed_on="the first member's peaks")

    def parts(self) -> list[Part]:
        """The plan's parts: the searches' evaluations (and the profiles' apart, when they are smoothed otherwise)."""
        s, first = self.settings, self.first
        searched = first if s.starts is None else first.with_starts(s.starts)
        measured = None if s.measure_starts is None else first.with_starts(s.measure_starts)
        search = profile = 0
        for d in s.detectors:
            spec = DETECTORS[d]
            for b in s.budgets:
                one = detection_evaluations(path_budget(b, spec), spec.replicates, measured=measured is not None)
                search += one[0] * s.seeds * len(s.kinds)
                profile += one[1] * s.seeds * len(s.kinds)
        a, b = bypass_family_peaks(first)
        spec = DETECTORS[s.detectors[0]]
        trial = detection_trial(a, b, spec.search, min(path_budget(x, spec) for x in s.budgets), s.first_seed)
        return ([Part(searched, search, [a, b], trial), Part(measured, profile, [a, b], trial)]
                if measured is not None else [Part(searched, search + profile, [a, b], trial)])

    def run(self, progress: Callable[[Trial], None] | None = None) -> PowerResult:
        """Every trial, in this process (``progress`` is called after each)."""
        s = self.settings
        started = time.perf_counter()
        curve = power_curve(s.family, seeds=s.seed_list, budgets=s.budgets, detectors=s.detectors, kinds=s.kinds,
                            progress=progress, starts=s.starts, measure_starts=s.measure_starts)
        return PowerResult(s, curve, (time.perf_counter() - started) / 60)


def write_power(result: PowerResult, folder: str | Path) -> None:
    """``power.json`` (the trials too), ``power.csv`` (a row a detector and budget), ``trials.csv``, ``power.png``."""
    from analyses.output.report_folder import ReportFolder

    out, curve, kinds = ReportFolder(folder), result.curve, result.settings.kinds
    out.write_json("power.json", result.to_dict())
    cols = ["detector", "budget", "seeds", "detection", "detection_low", "detection_high", "false_bypass",
            "false_low", "false_high", *[f"right_{k}" for k in kinds], "mean_evaluations", "max_evaluations"]
    out.write_csv("power.csv", cols, [[p.detector, p.budget, p.seeds, p.detection,
                                       *(p.detection_interval or (None, None)), p.false_bypass,
                                       *(p.false_interval or (None, None)), *[p.right.get(k) for k in kinds],
                                       p.mean_evaluations, p.max_evaluations] for p in curve.points])
    out.write_csv("trials.csv", ["detector", "budget", "kind", "seed", "verdict", "right", "evaluations", "relative",
                                 "low", "high"],
                  [[t.detector, t.budget, t.kind, t.seed, t.verdict, t.right, t.evaluations, t.relative, t.low, t.high]
                   for t in curve.trials])
    write_power_figure(curve.points, out.file("power.png"))


def write_power_figure(points: Sequence[PowerPoint], path: str | Path) -> Path:
    """``power.png``: the curve's points drawn (also redrawn from a held ``power.json``, so figures follow the code)."""
    import matplotlib.pyplot as plt

    from analyses.bypass.figure import plot_power
    from analyses.output.figures import save_figure

    fig, ax = plt.subplots(figsize=(7, 5.2), layout="constrained")
    plot_power(points, ax)
    return save_figure(fig, path)


def _rate(rate: float | None, interval: tuple[float, float] | None) -> str:
    if rate is None or interval is None:
        return "not tried".ljust(18)
    return f"{rate:5.2f} [{interval[0]:.2f}, {interval[1]:.2f}]"


def power_table(result: PowerResult) -> str:
    """A head line, a row a detector and budget, and each detector's validated budget."""
    s, curve = result.settings, result.curve
    lines = [f"bypass family {s.family or '(defaults)'}: {s.seeds} seeds x {', '.join(s.kinds)}; "
             f"{result.evaluations:,} evaluations, {result.minutes:.1f} min",
             "detector  budget  detection [95 % CI]    false bypass [95 % CI]  mean evals  max evals"]
    for p in curve.points:
        lines.append(f"{p.detector:8s} {p.budget:7d}  {_rate(p.detection, p.detection_interval)}      "
                     f"{_rate(p.false_bypass, p.false_interval)}   {p.mean_evaluations:9.0f}  {p.max_evaluations:9d}")
    for d in s.detectors:
        v = curve.validated_budget(d)
        lines.append(f"{d}: " + (f"validated from {v:,} evaluations a detection" if v is not None else
                                 "reaches the targets at no budget tried"))
    return "\n".join(lines)
