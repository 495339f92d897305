"""Every case of a widened family in one study: a power curve a case, planned together, resumable by case.

One power curve holds one shape of the family. Issue 29's validation needs a dozen (bends, a
narrow ridge, tubes in 8 body loci, the chaotic twins, each with its twins), and until now each
was its own command, then a ``--collect``. The suite runs them in one: each case is a
:class:`~analyses.bypass.power_study.PowerStudy`; the suite plans them together, runs each in turn
and hands each finished curve to the caller, which writes it, so a suite killed between cases
resumes from the curves written (a case takes 10-30 minutes at the defaults; the suite hours).
The cases pool into one table as ``--collect`` pools them.

    suite = PowerSuite(SuiteSettings(seeds=5))
    plan = suite.plan()
    result = suite.run(held=lambda case: None, done=lambda case, curve: None)
    write_cases(result.cases(), "collected/")
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from functools import cached_property
from typing import Any

from analyses.budget.plan import Plan, make_plan
from analyses.bypass.power import DETECTORS, Trial
from analyses.bypass.power_cases import Cases, case_rows, pool_curves
from analyses.bypass.power_study import PowerResult, PowerSettings, PowerStudy, search_defaults
from evolve.executors import Where
from landscape.errors import InputError


@dataclass(frozen=True)
class SuiteCase:
    """One case of a suite: a shape of the family and the members of each seed it is tried on.

    Attributes:
        name: Its folder under the suite's ``--out``.
        family: Sizes and shape (``--family``).
        kinds: Its members (``--kinds``): the bypass and the twins it must not take for one.
        starts: Search on the member smoothed over this many starts (``None``: one).
        measure_starts: Profile the paths over this many starts (``None``: as searched).
    """

    name: str
    family: dict[str, Any]
    kinds: tuple[str, ...]
    starts: int | None = None
    measure_starts: int | None = None


_RIDGE_CONTROL, _CHAOS = ("ridge", "control"), {"starts": 5, "measure_starts": 15}

WIDENED: tuple[SuiteCase, ...] = (
    SuiteCase("defaults", {}, ("ridge", "control", "none", "split")),
    *(SuiteCase(f"bend{round(b * 100):03d}", {"bend": b}, _RIDGE_CONTROL) for b in (0.2, 0.3, 0.45, 0.6, 1.0)),
    SuiteCase("width005", {"ridge_width": 0.05}, ("ridge", "none")),
    SuiteCase("body8", {"n_morphology": 8}, ("ridge", "none")),
    SuiteCase("tube8", {"n_morphology": 8, "detour_loci": 8}, ("ridge", "split")),
    SuiteCase("white02", {"white": 0.2}, ("ridge", "split"), **_CHAOS),
    SuiteCase("chaotic05", {"white": 0.5}, ("ridge", "split", "control", "none"), **_CHAOS),
    SuiteCase("chaotic05-body8", {"white": 0.5, "n_morphology": 8}, ("ridge", "split"), **_CHAOS),
)
"""Issue 29's widened family (``docs/bypass.md``): the defaults; the crest bent 2, 3, 4.5, 6 and 10
ridge widths; a ridge of width 0.05; 8 body loci with the detour along one locus and along a random
direction of all 8; white noise of 0.2 with its split twin; and the twin as chaotic as the biped
(``white=0.5``) with 3 and 8 body loci, searched over 5 starts and profiled over 15 (the smoothing
``test-bypass`` runs the biped at)."""

SUITES: dict[str, tuple[SuiteCase, ...]] = {"widened": WIDENED}


@dataclass(frozen=True)
class SuiteSettings:
    """What a suite runs; ``landscape bypass-power --suite``'s flags take their defaults from these fields.

    Attributes:
        suite: A name in :data:`SUITES`.
        seeds: Seeds of each case.
        first_seed: The first seed.
        budgets: Evaluations a detection (both spaces, every replicate), for every case.
        detectors: Names in :data:`~analyses.bypass.power.DETECTORS`, for every case.
    """

    suite: str = "widened"
    seeds: int = 20
    first_seed: int = 0
    budgets: tuple[int, ...] = (5000, 10000, 20000)
    detectors: tuple[str, ...] = ("follow",)

    def __post_init__(self) -> None:
        """Refuses an unknown suite (its cases' settings are checked as each study is made).

        Raises:
            InputError: Naming the suites there are.
        """
        if self.suite not in SUITES:
            raise InputError(f"--suite {self.suite!r}: expected one of {', '.join(SUITES)}")

    @property
    def cases(self) -> tuple[SuiteCase, ...]:
        """The suite's cases, in order."""
        return SUITES[self.suite]

    def power_settings(self, case: SuiteCase) -> PowerSettings:
        """The settings of one case's power curve."""
        return PowerSettings(family=dict(case.family), seeds=self.seeds, first_seed=self.first_seed,
                             budgets=self.budgets, detectors=self.detectors, kinds=case.kinds, starts=case.starts,
                             measure_starts=case.measure_starts)


def settings_differ(curve: Any, settings: PowerSettings) -> str | None:
    """What in a written curve (``power.json`` contents) differs from the settings it is to stand for, else None.

    A file that is no curve (not an object, or trials without their fields) differs in everything.
    """
    trials = curve.get("trials") if isinstance(curve, dict) else None
    if not isinstance(trials, list) or not all(isinstance(t, dict) and "detector" in t for t in trials):
        return "it is no power curve (an object with trials, as bypass-power --out writes)"
    extra = {k: v for k, v in (("starts", settings.starts), ("measure_starts", settings.measure_starts))
             if v is not None}
    wanted = {"family": dict(settings.family) | extra, "seeds": settings.seed_list, "budgets": list(settings.budgets),
              "kinds": list(settings.kinds), "detectors": sorted(settings.detectors), "defaults": search_defaults()}
    have = {k: curve.get(k) for k in ("family", "seeds", "budgets", "kinds", "defaults")}
    have["detectors"] = sorted({t["detector"] for t in trials})
    differ = [k for k in wanted if have[k] != wanted[k]]
    if differ == ["defaults"]:
        return "the searches' or the family's default settings (another version of the code)"
    return ", ".join(f"{k} {have[k]} (wanted {wanted[k]})" for k in differ if k != "defaults") or None


@dataclass(frozen=True)
class SuiteResult:
    """A suite's curves, case by case.

    Attributes:
        settings: What was run.
        curves: Each case and its curve (``power.json`` contents: read back or run now).
        searched: The cases run by this process (the others were held).
        minutes: Wall time of the cases run.
    """

    settings: SuiteSettings
    curves: tuple[tuple[SuiteCase, dict[str, Any]], ...]
    searched: tuple[str, ...]
    minutes: float

    def cases(self, folders: tuple[str, ...] = ()) -> Cases:
        """The curves pooled by family, a row a case, kind, detector and budget (as ``--collect`` makes them)."""
        pooled = pool_curves([c for _, c in self.curves])
        return Cases(folders or tuple(case.name for case, _ in self.curves), tuple(pooled), tuple(case_rows(pooled)))


@dataclass(frozen=True)
class PowerSuite:
    """Every case of a suite: each a :class:`PowerStudy`, made (and so checked) before any trial.

    Attributes:
        settings: What the suite runs.
    """

    settings: SuiteSettings = SuiteSettings()

    @cached_property
    def studies(self) -> tuple[tuple[SuiteCase, PowerStudy], ...]:
        """Each case with its study (a case's bad settings refused here, before any trial)."""
        return tuple((case, PowerStudy(self.settings.power_settings(case))) for case in self.settings.cases)

    def plan(self, where: Where | None = None, *, skip: tuple[str, ...] = ()) -> Plan:
        """The evaluations of the cases not in ``skip``, each timed on its first member's peaks."""
        parts = [p for case, study in self.studies if case.name not in skip for p in study.parts()]
        random = all(DETECTORS[d].search == "random" for d in self.settings.detectors)
        return make_plan("bypass-power", parts, where or Where(), bound="at most" if random else "about",
                         timed_on="the first member's peaks of each case")

    def run(self, *, held: Callable[[SuiteCase], dict[str, Any] | None],
            done: Callable[[SuiteCase, PowerResult], None],
            progress: Callable[[Trial], None] | None = None) -> SuiteResult:
        """Each case in turn: its curve from ``held`` when it gives one, else run and handed to ``done``.

        ``held`` returns a case's curve written earlier (``power.json`` contents) or None; ``done``
        gets each :class:`~analyses.bypass.power_study.PowerResult` as it finishes (to write it).
        """
        started, curves, searched = time.perf_counter(), [], []
        for case, study in self.studies:
            curve = held(case)
            if curve is None:
                result = study.run(progress=progress)
                done(case, result)
                curve, searched = result.to_dict(), [*searched, case.name]
            curves.append((case, curve))
        return SuiteResult(self.settings, tuple(curves), tuple(searched), (time.perf_counter() - started) / 60)
