"""The bypass detector's power: how often it is right, against its budget, on the bypass family.

For each seed of :func:`landscape.synthetic.bypass_family_problem` the three members (a ridge
through the body, a ridge through the controller, no ridge) share their peaks A and B, and the
detector is asked about A and B on each. A trial is **right** when its verdict is the member's
(:data:`landscape.synthetic.RIGHT_VERDICT`); the **detection rate** is the share of right verdicts
on the bypass member, the **false-bypass rate** the share of ``bypass`` verdicts on the other two.
Each rate has its Clopper-Pearson interval (``scipy.stats.binomtest``).

The budget is what a detection costs in all: evaluations of both spaces, every replicate, the
straight segment and the re-measured profiles. A nominal budget per detection is turned into the
budget of each path search (:func:`path_budget`), and the evaluations each detection really
asked for are kept beside it, so the curve is drawn against what was spent.

Three detectors (:data:`DETECTORS`): ``old``, issue 13's (random steps in both spaces, the median
rule, 5 replicates, as ``landscape bypass`` ran before issue 20), ``new`` (the body's curve along
each frozen path, the best re-measured replicate, 3 replicates) and ``follow`` (issue 29's: the
body's curve with the controller corrected, its guard and its noise margin, 3 replicates).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
from scipy import stats

from analyses.bypass.detector import detect
from analyses.bypass.path import PathSettings
from analyses.bypass.validated import FALSE_MAX, TARGET_RATE, VALIDATED_REPLICATES
from evolve.evaluator import Evaluator
from landscape.errors import InputError
from landscape.registry import rebuild
from landscape.synthetic import KINDS, RIGHT_VERDICT, BypassVerdict, bypass_family_peaks


@dataclass(frozen=True)
class DetectorSpec:
    """A detector as the power curve runs it.

    Attributes:
        name: ``old``, ``new`` or ``follow``.
        search: ``random``, ``body`` or ``follow`` (:func:`analyses.bypass.detector.detect`).
        rule: ``median`` or ``best``.
        replicates: Searches per space.
    """

    name: str
    search: str
    rule: str
    replicates: int


DETECTORS = {"old": DetectorSpec("old", "random", "median", VALIDATED_REPLICATES["random"]),
             "new": DetectorSpec("new", "body", "best", VALIDATED_REPLICATES["body"]),
             "follow": DetectorSpec("follow", "follow", "best", VALIDATED_REPLICATES["follow"])}
"""The detectors the power curve compares."""

DEFAULT_KINDS = ("ridge", "control", "none")
"""The members a power curve tries unless told: issue 20's three (the split twin is asked for by name)."""



def path_budget(total: int, spec: DetectorSpec, settings: PathSettings | None = None) -> int:
    """The budget of each path search that keeps a detection near ``total`` evaluations in all.

    A detection spends the straight segment's profile, then per replicate two searches and the
    re-measured profile of each, counted here at the starting path's ``pivots + 1`` segments of
    ``2 * density + 1`` points (paths with inserted pivots, and a body curve's, take more, which
    the measured evaluations show).

    Raises:
        InputError: When ``total`` leaves a search less than the straight path it starts from.
    """
    s = settings or PathSettings()
    straight = s.pivots + 2 + (s.pivots + 1) * (2 * s.density + 1)
    remeasure = 2 * (s.pivots + 1) * (2 * s.density + 1)
    per_path = (total - straight - spec.replicates * remeasure) // (2 * spec.replicates)
    if spec.search == "follow":  # it also profiles each free path's controller with the body frozen, and
        per_path = int(per_path * 0.9)  # its paths of many pivots are profiled densely: 10 % kept for them
    least = 2 + s.pivots + (s.pivots + 1) * s.density
    if per_path < least:
        raise InputError(f"a budget of {total} evaluations a detection leaves the {spec.name} detector "
                         f"{per_path} a search; it needs at least {least}")
    return int(per_path)


@dataclass(frozen=True)
class Trial:
    """One detection.

    Attributes:
        detector: ``old`` or ``new``.
        budget: The nominal evaluations a detection.
        kind: The family member (``ridge``, ``control`` or ``none``).
        seed: The family's seed (and the detection's).
        verdict: What the detector said.
        right: Whether it is the member's verdict.
        evaluations: Evaluations the detection asked for.
        relative: Frozen minus free barrier over the lower endpoint's fitness.
        low: The lower end of its interval (``None`` with one replicate).
        high: The upper end.
    """

    detector: str
    budget: int
    kind: str
    seed: int
    verdict: str
    right: bool
    evaluations: int
    relative: float
    low: float | None
    high: float | None


@dataclass(frozen=True)
class PowerPoint:
    """One detector at one budget, over the seeds.

    Attributes:
        detector: ``old`` or ``new``.
        budget: The nominal evaluations a detection.
        seeds: Seeds tried on each member.
        detection: Share of right verdicts on the bypass member (``None`` when it was not tried).
        detection_interval: Its 95 % Clopper-Pearson interval (``None`` likewise).
        false_bypass: Share of ``bypass`` verdicts on the control-ridge and no-ridge members
            (``None`` when neither was tried).
        false_interval: Its interval.
        right: Share of right verdicts per member.
        mean_evaluations: Mean evaluations a detection, every member.
        max_evaluations: The most any detection took.
    """

    detector: str
    budget: int
    seeds: int
    detection: float | None
    detection_interval: tuple[float, float] | None
    false_bypass: float | None
    false_interval: tuple[float, float] | None
    right: dict[str, float]
    mean_evaluations: float
    max_evaluations: int


def rate_interval(k: int, n: int) -> tuple[float | None, tuple[float, float] | None]:
    """``k`` of ``n`` as a share and its 95 % Clopper-Pearson interval (``None``, ``None`` for no trial)."""
    if n == 0:
        return None, None
    ci = stats.binomtest(k, n).proportion_ci(confidence_level=0.95, method="exact")
    return k / n, (float(ci.low), float(ci.high))


def summarise(trials: Sequence[Trial]) -> list[PowerPoint]:
    """The power points of some trials: one per detector and budget."""
    points = []
    for detector, budget in sorted({(t.detector, t.budget) for t in trials}):
        mine = [t for t in trials if (t.detector, t.budget) == (detector, budget)]
        ridge = [t for t in mine if t.kind == "ridge"]
        others = [t for t in mine if t.kind != "ridge"]
        detection, d_ci = rate_interval(sum(t.right for t in ridge), len(ridge))
        false, f_ci = rate_interval(sum(t.verdict == BypassVerdict.BYPASS for t in others), len(others))
        right = {k: float(np.mean([t.right for t in mine if t.kind == k])) for k in KINDS
                 if any(t.kind == k for t in mine)}
        points.append(PowerPoint(detector, budget, len({t.seed for t in mine}), detection, d_ci, false, f_ci, right,
                                 float(np.mean([t.evaluations for t in mine])), max(t.evaluations for t in mine)))
    return points


@dataclass(frozen=True)
class PowerCurve:
    """Detection and false-bypass rates against the budget, for each detector.

    Attributes:
        family: The family's arguments (sizes and shape; the kind and seed vary).
        trials: Every detection.
        points: Their summary per detector and budget.
    """

    family: dict[str, Any]
    trials: tuple[Trial, ...]
    points: tuple[PowerPoint, ...]

    def validated_budget(self, detector: str) -> int | None:
        """The smallest budget at which ``detector`` reached the targets, and every larger one did too.

        A rate that was not measured (no bypass member, or no other) does not count against it.
        """
        mine = sorted((p for p in self.points if p.detector == detector), key=lambda p: p.budget)
        good = [(p.detection is None or p.detection >= TARGET_RATE) and (p.false_bypass is None or
                                                                          p.false_bypass <= FALSE_MAX) for p in mine]
        for i, p in enumerate(mine):
            if all(good[i:]):
                return p.budget
        return None

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready."""
        return {"family": self.family, "targets": {"detection": TARGET_RATE, "false_bypass": FALSE_MAX},
                "validated": {d: self.validated_budget(d) for d in sorted({p.detector for p in self.points})},
                "points": [asdict(p) for p in self.points], "trials": [asdict(t) for t in self.trials]}


def family_problem(family: dict[str, Any], kind: str, seed: int) -> Any:
    """The member of the family of these arguments, kind and seed (rebuilt as a store would)."""
    if "kind" in family or "seed" in family:
        raise InputError("the family's kind and seed are what the power curve varies; give only sizes and shape")
    return rebuild({"factory": "bypass_family", "args": {**family, "kind": kind, "seed": seed}})


def check_request(detectors: Sequence[str], kinds: Sequence[str], seeds: Sequence[int], budgets: Sequence[int]) -> None:
    """Refuses an unknown detector or kind, and a curve of no seed, budget, detector or kind.

    Raises:
        InputError: Naming the first unknown name, or what is missing.
    """
    unknown = [d for d in detectors if d not in DETECTORS] + [k for k in kinds if k not in KINDS]
    if unknown:
        raise InputError(f"unknown detector or kind {unknown[0]!r}; detectors: {', '.join(DETECTORS)}; kinds: "
                         f"{', '.join(KINDS)}")
    if not seeds or not budgets or not detectors or not kinds:
        raise InputError("the power curve needs at least one seed, budget, detector and kind")


def power_curve(family: dict[str, Any], *, seeds: Sequence[int], budgets: Sequence[int],
                detectors: Sequence[str] = ("old", "new"), kinds: Sequence[str] = DEFAULT_KINDS,
                progress: Callable[[Trial], None] | None = None, starts: int | None = None,
                measure_starts: int | None = None) -> PowerCurve:
    """Every detector at every budget on every member of every seed: the trials and their summary.

    Args:
        family: Arguments of :func:`landscape.synthetic.bypass_family_problem` but the kind and the seed.
        seeds: The family's seeds.
        budgets: Evaluations a detection (nominal; each trial keeps what it spent).
        detectors: Names in :data:`DETECTORS`.
        kinds: The members to try.
        progress: Called after each trial.
        starts: Search on the member smoothed over this many starts (its white noise the lower
            median of that many deviates; ``None``: one start).
        measure_starts: Profile the paths found on the member smoothed over this many starts.

    Raises:
        InputError: On an unknown detector or kind, no seed or budget, or a budget too small.
    """
    check_request(detectors, kinds, seeds, budgets)
    plans = {(d, b): path_budget(b, DETECTORS[d]) for d in detectors for b in budgets}  # refuse before any trial
    problems = {(k, s): family_problem(family, k, s) for k in kinds for s in seeds}
    trials = []
    for (name, budget), per_path in plans.items():
        spec = DETECTORS[name]
        for seed in seeds:
            for kind in kinds:
                problem = problems[kind, seed]
                a, b = bypass_family_peaks(problem)
                searched = problem if starts is None else problem.with_starts(starts)
                measured = None if measure_starts is None else problem.with_starts(measure_starts)
                with Evaluator(searched) as ev, Evaluator(measured or searched) as mv:
                    d = detect(ev, a, b, replicates=spec.replicates, settings=PathSettings(budget=per_path),
                               seed=seed, search=spec.search, rule=spec.rule,
                               measure=mv if measured is not None else None)
                assert d.decision is not None
                low, high = d.decision.interval if d.decision.interval is not None else (None, None)
                trial = Trial(name, int(budget), kind, int(seed), d.verdict, d.verdict == RIGHT_VERDICT[kind],
                              d.evaluations, d.decision.relative, low, high)
                trials.append(trial)
                if progress is not None:
                    progress(trial)
    extra = {k: v for k, v in (("starts", starts), ("measure_starts", measure_starts)) if v is not None}
    return PowerCurve(dict(family) | extra, tuple(trials), tuple(summarise(trials)))
