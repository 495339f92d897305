"""The plan of ``landscape test-bypass``: its settings, the pairs of each run set, the work counted and timed.

:func:`plan_bypass_test` reads the stores (:mod:`analyses.bypass.run_set_pairs`), refuses what cannot
be tested (a run set of two problems, a fixed body, a K the problem cannot take), gives each run
set its budget (by default the one the power curve validated for its body,
:func:`~analyses.bypass.validated.advised_budget`) and detection rate, counts each pair's
evaluations (:func:`analyses.bypass.path.detection_evaluations`), times them on the pairs' genomes and
the detector's own work on a free stand-in, and cuts the pairs to ``minutes`` when given. It
evaluates nothing that a result keeps; :mod:`analyses.bypass.run_set_test` runs the plan.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field, replace

from analyses.budget.plan import Part, Plan, time_overhead, time_problem, workers_of
from analyses.bypass.bypass_study import detection_trial
from analyses.bypass.detector import SEARCHES, check_quantile
from analyses.bypass.path import PathSettings, detection_evaluations
from analyses.bypass.run_set_pairs import PairChoice, RunSet, read_run_sets
from analyses.bypass.validated import (
    FALSE_MAX,
    VALIDATED_REPLICATES,
    advised_for,
    budget_warning,
    detection_rate,
    landscape_for,
    smoothing_for,
)
from analyses.output.progress import duration_text
from analyses.walks.smoothing import smoothed
from evolve.executors import Where
from landscape.bounds import MAX_STARTS
from landscape.errors import InputError
from landscape.problem import Problem

FALLBACK_BUDGET = PathSettings.budget
"""The budget a path where the power curve validated none for the search and body (``landscape bypass``'s default)."""


@dataclass(frozen=True)
class BypassTestSettings:
    """The flags of ``landscape test-bypass``: what is tested, on which landscape, at which confidence.

    Attributes:
        improvements: Most body-editing improvements a run set (taken run by run in turns).
        finals: Most pairs of final bests of different runs a run set.
        budget: Evaluations a path search (None: the advised budget for each run set's body and smoothing,
            :func:`~analyses.bypass.validated.advised_budget`).
        budgets: Evaluations a path search by run set (its key: a biped run set's number), over ``budget``
            (a run set's body decides what it needs: 3 loci and 8 were validated at different budgets).
        replicates: Path searches a space and pair (None: the power curve's for the search,
            :data:`analyses.bypass.validated.VALIDATED_REPLICATES`, at which its validated budgets hold).
        search: The detector's free search (``body``, ``follow``, ``random``).
        starts: Search on the problem scored over this many starts (None: 5 for a simulated problem, whose
            single start hides bypasses, else 1, the store's own; :data:`SIMULATED_SMOOTHING`).
        measure_starts: Profile the paths over this many starts (None: 15 for a simulated problem, else
            on the searched problem).
        quantile: The profile's low point (0: its minimum).
        confidence: The joint confidence of the share's bound.
        alpha: The level of every test, and one minus the confidence of every interval.
        false_rate: The false-bypass rate the test that some pairs hold a bypass is against.
        detection: ``(right, tried)`` to bound the share with instead of the power curve's.
        minutes: The time available: fewer pairs a run set (as many in each) so that the plan fits.
        seed: The first search's seed.
    """

    improvements: int = 10
    finals: int = 5
    budget: int | None = None
    budgets: tuple[tuple[int | str, int], ...] = ()
    replicates: int | None = None
    search: str = "follow"
    starts: int | None = None
    measure_starts: int | None = None
    quantile: float = 0.0
    confidence: float = 0.95
    alpha: float = 0.05
    false_rate: float = FALSE_MAX
    detection: tuple[int, int] | None = None
    minutes: float | None = None
    seed: int = 0

    def __post_init__(self) -> None:
        """Refuses every value out of range, before any store is read.

        Raises:
            InputError: Naming the setting, the value and what it takes.
        """
        for name, k in (("--starts", self.starts), ("--measure-starts", self.measure_starts)):
            if k is not None and not 1 <= k <= MAX_STARTS:
                raise InputError(f"{name} {k}: expected 1 to {MAX_STARTS:,} starts (K times the cost)")
        if self.improvements < 0 or self.finals < 0 or self.improvements + self.finals == 0:
            raise InputError(f"--improvements {self.improvements} and --final-pairs {self.finals}: expected 0 or more "
                             "of each, and at least one pair a run set")
        if self.budget is not None and self.budget < 1:
            raise InputError(f"--budget {self.budget}: expected at least 1 evaluation a path")
        for key, n in self.budgets:
            if n < 1:
                raise InputError(f"--budget {key}={n}: expected at least 1 evaluation a path")
        if self.search not in SEARCHES:
            raise InputError(f"--search {self.search!r}: expected one of {', '.join(SEARCHES)}")
        if self.replicates is None:
            object.__setattr__(self, "replicates", VALIDATED_REPLICATES[self.search])
        if self.replicates < 1:
            raise InputError(f"--replicates {self.replicates}: expected at least 1")
        check_quantile(self.quantile)
        for name, p in (("--confidence", self.confidence), ("--alpha", self.alpha),
                        ("--false-rate", self.false_rate)):
            if not 0 < p < 1:
                raise InputError(f"{name} {p}: expected a number strictly between 0 and 1")
        if self.detection is not None and not 0 <= self.detection[0] <= self.detection[1] >= 1:
            raise InputError(f"--detection {self.detection[0]}/{self.detection[1]}: expected RIGHT/TRIED, at least 1 "
                             "tried and at most all right")
        if self.minutes is not None and not self.minutes > 0:
            raise InputError(f"--minutes {self.minutes}: expected a positive time")

    def smoothing(self, problem: Problem) -> tuple[int, int | None]:
        """(starts searched on, starts profiled on or None) for a run set of this problem: flags, else by problem."""
        return smoothing_for(problem, self.starts, self.measure_starts)


@dataclass(frozen=True)
class RunSetPlan:
    """One run set's share of the work.

    Attributes:
        run_set: The run set and its candidate pairs.
        searched: The problem the paths are searched on.
        measured: The problem they are profiled on (None: the searched one).
        starts: The starts it is searched on.
        measure_starts: The starts it is profiled on (None: as searched).
        budget: Evaluations a path search.
        rate: The detection rate its share is bounded with (None: none measured).
        pairs: The pairs to test.
        per_pair: ``(search, profile)`` evaluations a pair (:func:`analyses.bypass.path.detection_evaluations`).
        seconds: Seconds a pair: its evaluations (timed here on its genomes) shared by the workers, and the
            detector's own work (timed by a trial on a free stand-in); None: untimed.
    """

    run_set: RunSet
    searched: Problem = field(repr=False)
    measured: Problem | None = field(repr=False)
    starts: int
    measure_starts: int | None
    budget: int
    rate: tuple[int, int] | None
    pairs: tuple[PairChoice, ...]
    per_pair: tuple[int, int]
    seconds: float | None

    @property
    def body_loci(self) -> int:
        """The morphological loci of its problem (what the detector's power depends on)."""
        return int(self.searched.layout.morphology_loci.size)

    @property
    def simulations(self) -> int:
        """Single-start simulations of its pairs (an evaluation over K starts counted as K)."""
        search, profile = self.per_pair
        k_search = _starts(self.searched)
        k_measure = _starts(self.measured) if self.measured is not None else k_search
        return len(self.pairs) * (search * k_search + profile * k_measure)


def _starts(problem: Problem) -> int:
    physics = getattr(problem, "physics", None)
    return int(physics().get("starts", 1)) if callable(physics) else 1


@dataclass(frozen=True)
class BypassTestPlan:
    """What the test will do and spend, before it starts (``--dry-run`` prints it and stops).

    Attributes:
        settings: The settings.
        run_sets: Each run set's plan, in order.
        advice: The budget advisor's plan (evaluations, time, warnings).
        cut: How many pairs a run set ``minutes`` allowed (None: no limit given).
    """

    settings: BypassTestSettings
    run_sets: tuple[RunSetPlan, ...]
    advice: Plan
    cut: int | None = None


def plan_bypass_test(stores: Sequence[str], settings: BypassTestSettings, *, run_sets: Sequence[int] = (),
                     where: Where | None = None, timed: bool = True) -> BypassTestPlan:
    """The run sets, their pairs, budgets and detection rates, and the work counted and timed.

    Raises:
        InputError: A run set whose runs are of two problems, one without a body, a K the
            problem cannot take (not smoothable), no pair at all, or no pair within ``minutes``.
    """
    s, where = settings, where or Where()
    plans = []
    counted = 0
    sets = read_run_sets(stores, run_sets)
    unknown = [key for key, _ in s.budgets if key not in {rs.key for rs in sets}]
    if unknown:
        raise InputError(f"--budget {unknown[0]}=...: the stores hold no run set {unknown[0]} (they hold "
                         f"{', '.join(str(rs.key) for rs in sets)}); give a budget of a run set they hold")
    for rs in sets:
        if rs.problem.layout.morphology_loci.size == 0:
            raise InputError(f"{rs.name} ({rs.problem.name}) has no morphological locus: a fixed body has no bypass "
                             "to test; give the stores of a run set with a body (the biped's 2 or 4)")
        k, m = s.smoothing(rs.problem)
        searched = smoothed(rs.problem, k if k > 1 else None)
        measured = smoothed(rs.problem, m) if m is not None else None
        loci = int(rs.problem.layout.morphology_loci.size)
        where_measured = landscape_for(rs.problem)
        budget = dict(s.budgets).get(rs.key) or s.budget or advised_for(rs.problem, s.search, k, m) or FALLBACK_BUDGET
        PathSettings(budget=budget).check_budget()
        rate = s.detection or detection_rate(loci, budget, s.replicates, landscape=where_measured, search=s.search,
                                             starts=k, measure_starts=m)
        pairs = rs.candidates(s.improvements, s.finals)
        per_pair = detection_evaluations(budget, s.replicates, measured=measured is not None)
        seconds = None
        if timed and pairs:
            genomes = [g for p in pairs[:2] for g in (p.a.genome, p.b.genome)]
            t_search, n_search = time_problem(searched, genomes)
            t_measure, n_measure = time_problem(measured, genomes) if measured is not None else (t_search, 0)
            counted += n_search + n_measure
            if t_search is not None and t_measure is not None:
                seconds = (per_pair[0] * t_search + per_pair[1] * t_measure) / workers_of(where)
        plans.append(RunSetPlan(rs, searched, measured, k, m, budget, rate, pairs, per_pair, seconds))
    if not any(p.pairs for p in plans):
        raise InputError("no pair to test: no run set holds a body-editing best-so-far improvement or two runs")
    overhead = _overhead(plans, s) if timed else 0.0  # in this process, whatever the workers
    plans = [replace(p, seconds=p.seconds + sum(p.per_pair) * overhead) if p.seconds is not None else p for p in plans]
    cut = None
    if s.minutes is not None and all(p.seconds is not None for p in plans if p.pairs):
        each = sum(p.seconds or 0.0 for p in plans if p.pairs)  # one pair of every run set
        cut = int(s.minutes * 60 // each)
        if cut < 1:
            raise InputError(f"--minutes {s.minutes:g}: one pair of each run set takes about {duration_text(each)} "
                             "here; give more time, fewer --starts or --measure-starts, or a smaller --budget")
        plans = [replace(p, pairs=p.pairs[:cut]) for p in plans]
    return BypassTestPlan(s, tuple(plans), _advice(plans, s, where, counted, overhead), cut)


def _overhead(plans: Sequence[RunSetPlan], s: BypassTestSettings) -> float:
    """Seconds of the detector's own work an evaluation: one small detection of the first pair on a free problem."""
    first = next(p for p in plans if p.pairs)
    pair = first.pairs[0]
    trial = detection_trial(pair.a.genome, pair.b.genome, s.search, first.budget, s.seed)
    return time_overhead(Part(first.searched, 1, None, trial))


def _advice(plans: Sequence[RunSetPlan], s: BypassTestSettings, where: Where, counted: int,
            overhead: float = 0.0) -> Plan:
    from analyses.budget.power import pairs_warning

    evaluations = sum(len(p.pairs) * sum(p.per_pair) for p in plans)
    timed = [p for p in plans if p.seconds is not None and p.pairs]
    seconds = (sum(len(p.pairs) * ((p.seconds or 0.0) - sum(p.per_pair) * overhead) for p in timed) *
               workers_of(where) / sum(len(p.pairs) * sum(p.per_pair) for p in timed)) if timed else None
    warnings: list[str | None] = []
    for p in plans:
        line = budget_warning(p.budget, s.replicates, s.search, p.body_loci, landscape=landscape_for(p.run_set.problem),
                              starts=p.starts, measure_starts=p.measure_starts)
        warnings.append(None if line is None else f"{p.run_set.name}: {line.removeprefix('warning: ')}")
        warnings.append(pairs_warning(len(p.pairs), f" of {p.run_set.name}"))
        if p.rate is None:
            warnings.append(f"{p.run_set.name}: no detection rate measured for {p.body_loci} body loci at "
                            f"{p.budget} x {s.replicates} ({s.search} search) at this smoothing: its share has no "
                            "bound")
    return Plan(command="test-bypass", evaluations=evaluations, bound="about", seconds=seconds, timed=counted,
                timed_on="the pairs' stored genomes", workers=workers_of(where),
                warnings=tuple(w for w in warnings if w), overhead=overhead)
