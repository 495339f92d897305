"""One bypass verdict a run set: the detector over its pairs, the share that hold a bypass, and set against set.

For each run set of the stores (:mod:`analyses.bypass.run_set_pairs`: parent and child of
body-editing best-so-far improvements, final bests of different runs), every pair gets the
detector's verdict (:func:`analyses.bypass.detector.detect`, on the landscape searched, ``starts``,
and measured, ``measure_starts``, as ``landscape bypass`` runs it), and the run set one verdict:

- the **share** of pairs that hold a bypass, bounded above at a stated joint confidence, and the
  test that some pairs hold one, with the share it could detect (:mod:`analyses.bypass.share`);
- the **paired effect**: frozen minus free barrier relative to the lower endpoint, its median over
  pairs with a bootstrap interval, and the one-sided Wilcoxon test of the barriers with r_rb
  (:func:`analyses.bypass.pairs.pairs_test`);
- **set against set** (the first two run sets in order: set 2 against set 4, where the paper
  expects bypasses in set 2 and fewer in set 4): Fisher's exact test on the verdicts and a
  Mann-Whitney test on the relative differences, both one-sided.

The detection rate a share is bounded with is the power curve's for the run set's body size and
budget (:func:`analyses.bypass.validated.detection_rate`), or one given. The budget defaults, run set
by run set, to the one the power curve validated for that body (:func:`~analyses.bypass.validated.validated_budget`).
:func:`~analyses.bypass.run_set_plan.plan_bypass_test` chooses the pairs and counts and times the
work (cut to ``minutes`` when given); :func:`run_bypass_test` evaluates, and writes nothing.
"""

from __future__ import annotations

import contextlib
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field

import numpy as np
from scipy import stats

from analyses.bypass.align import align_hidden
from analyses.bypass.body_curve import CurveSettings
from analyses.bypass.detector import Detection, detect
from analyses.bypass.follow import FollowSettings
from analyses.bypass.journal import FIGURES, Journal, pair_key
from analyses.bypass.pairs import PairsTest, pairs_test
from analyses.bypass.path import PathSettings
from analyses.bypass.run_set_pairs import PairChoice
from analyses.bypass.run_set_plan import BypassTestPlan, BypassTestSettings, RunSetPlan, plan_bypass_test
from analyses.bypass.share import ShareBound, share_bound
from analyses.stats.bootstrap import median_interval
from analyses.stats.two_groups import GroupComparison, compare_groups
from evolve.cache import MEMORY, EvaluationCache
from evolve.evaluator import Evaluator
from evolve.executors import Where

__all__ = ["BypassTestPlan", "BypassTestResult", "BypassTestSettings", "PairResult", "RunSetPlan", "RunSetVerdict",
           "SetComparison", "compare_run_sets", "plan_bypass_test", "run_bypass_test"]

@dataclass(frozen=True)
class PairResult:
    """One pair's answer.

    Attributes:
        choice: The pair.
        detection: The detector's answer.
        aligned: Whether B's hidden neurons were relabelled to A's (the biped's controller).
    """

    choice: PairChoice
    detection: Detection = field(repr=False)
    aligned: bool


@dataclass(frozen=True)
class RunSetVerdict:
    """One run set's verdict.

    Attributes:
        plan: Its plan (problem, budget, detection rate, pairs).
        pairs: Each pair's answer, in order.
        test: The share of bypass verdicts and the paired Wilcoxon test of the barriers.
        bound: What the count allows about the share that hold a bypass (:class:`ShareBound`).
        median_relative: Median over pairs of frozen minus free barrier over the lower endpoint.
        interval: Its bootstrap interval over pairs (None under 3 pairs).
        evaluations: Evaluations asked for.
        minutes: Wall time.
    """

    plan: RunSetPlan
    pairs: tuple[PairResult, ...]
    test: PairsTest
    bound: ShareBound
    median_relative: float
    interval: tuple[float, float] | None
    evaluations: int
    minutes: float

    @property
    def name(self) -> str:
        """``run set 2``."""
        return self.plan.run_set.name

    def relative(self) -> list[float]:
        """Each pair's frozen minus free barrier over its lower endpoint."""
        return [r.detection.decision.relative if r.detection.decision is not None else 0.0 for r in self.pairs]


@dataclass(frozen=True)
class SetComparison:
    """The first run set against the second (the paper: more bypasses in set 2 than in set 4).

    Attributes:
        first: The first run set's name.
        second: The second's.
        fisher_p: One-sided Fisher exact p that the first's share of bypass verdicts is larger.
        relative: One-sided Mann-Whitney of the relative differences, first above second (None under 2 a set).
        same_rate: Whether both shares were bounded with the same detection rate (else the raw
            shares of verdicts do not compare like with like).
    """

    first: str
    second: str
    fisher_p: float
    relative: GroupComparison | None
    same_rate: bool


@dataclass(frozen=True)
class BypassTestResult:
    """The verdicts of every run set, and the first two against each other.

    Attributes:
        stores: The stores read.
        settings: The settings.
        verdicts: One a run set with pairs, in order.
        comparison: The first two run sets against each other (None with fewer than two).
    """

    stores: tuple[str, ...]
    settings: BypassTestSettings
    verdicts: tuple[RunSetVerdict, ...]
    comparison: SetComparison | None

    @property
    def evaluations(self) -> int:
        """Evaluations asked for, every run set."""
        return sum(v.evaluations for v in self.verdicts)

    @property
    def minutes(self) -> float:
        """Wall time, every run set."""
        return sum(v.minutes for v in self.verdicts)


def _key(plan: RunSetPlan, s: BypassTestSettings, a: np.ndarray, b: np.ndarray) -> str:
    """The journal's key: every setting :func:`detect` is called with below, the searches' defaults included."""
    return pair_key(plan.searched, plan.measured, a, b, {"budget": plan.budget, "replicates": s.replicates,
                                                         "search": s.search, "quantile": s.quantile, "seed": s.seed,
                                                         "alpha": s.alpha, "path": asdict(_path(plan)),
                                                         "curve": asdict(CurveSettings()),
                                                         "follow": FollowSettings().keyed(
                                                             plan.searched.layout.morphology_loci.size)})


def _path(plan: RunSetPlan) -> PathSettings:
    return PathSettings(budget=plan.budget)


def journaled(plan: BypassTestPlan, journal: Journal, *, figures: bool = True) -> int:
    """How many of the plan's pairs the journal holds already (they are read, not searched)."""
    return sum(journal.holds(_key(p, plan.settings, c.a.genome,
                                  align_hidden(p.searched.layout, c.a.genome, c.b.genome).genome),
                             figure=figures and k < FIGURES)
               for p in plan.run_sets for k, c in enumerate(p.pairs))


def _verdict(plan: RunSetPlan, s: BypassTestSettings, cache: EvaluationCache, where: Where | None,
             progress: Callable[[str, int], None] | None, journal: Journal | None, figures: bool) -> RunSetVerdict:
    started = time.perf_counter()
    results = []
    added: set[str] = set()  # the keys this call journaled: a later pair of the same key is read, yet counts as done
    with contextlib.ExitStack() as stack:
        ev = stack.enter_context(Evaluator(plan.searched, cache, where=where))
        mv = stack.enter_context(Evaluator(plan.measured, cache, where=where)) if plan.measured is not None else None
        for k, choice in enumerate(plan.pairs):
            al = align_hidden(plan.searched.layout, choice.a.genome, choice.b.genome)
            key = _key(plan, s, choice.a.genome, al.genome)
            figure = figures and k < FIGURES
            kept = journal.get(key, figure=figure) if journal is not None else None
            what = f"{plan.run_set.name}: pair {k + 1} of {len(plan.pairs)} ({choice.label()})"
            if kept is not None:
                results.append(PairResult(choice, kept[0], kept[1]))
                if progress is not None and key in added:
                    progress(what, 1)
                continue
            if progress is not None:
                progress(what, 0)
            d = detect(ev, choice.a.genome, al.genome, replicates=s.replicates, settings=_path(plan),
                       quantile=s.quantile, seed=s.seed, search=s.search, alpha=s.alpha, measure=mv)
            results.append(PairResult(choice, d, bool(al.applies)))
            if journal is not None:
                journal.add(key, plan.run_set.name, choice.label(), d, bool(al.applies), figure=figure)
                added.add(key)
            if progress is not None:
                progress(what, 1)
    detections = [r.detection for r in results]
    test = pairs_test(detections)
    bound = share_bound(test.bypasses, test.pairs, rate=plan.rate, confidence=s.confidence, false_rate=s.false_rate,
                        alpha=s.alpha)
    relative = [d.decision.relative if d.decision is not None else 0.0 for d in detections]
    low, high = median_interval(relative, seed=s.seed, confidence=1 - s.alpha)
    return RunSetVerdict(plan, tuple(results), test, bound, float(np.median(relative)),
                         None if low is None or high is None else (low, high), sum(d.evaluations for d in detections),
                         (time.perf_counter() - started) / 60)


def compare_run_sets(first: RunSetVerdict, second: RunSetVerdict, *, alpha: float = 0.05,
                     seed: int = 0) -> SetComparison:
    """The first run set's verdicts and relative differences against the second's, one-sided (first larger)."""
    a, b = first.test, second.test
    table = [[a.bypasses, a.pairs - a.bypasses], [b.bypasses, b.pairs - b.bypasses]]
    fisher = float(stats.fisher_exact(table, alternative="greater").pvalue)
    x, y = first.relative(), second.relative()
    relative = (compare_groups(x, y, names=(first.name, second.name), alternative="greater", alpha=alpha, seed=seed,
                               label=f"{first.name} above {second.name}: frozen minus free barrier, relative")
                if len(x) >= 2 and len(y) >= 2 else None)
    return SetComparison(first.name, second.name, fisher, relative, first.plan.rate == second.plan.rate)


def run_bypass_test(plan: BypassTestPlan, *, stores: Sequence[str] = (), where: Where | None = None,
                    cache: str | EvaluationCache = MEMORY, progress: Callable[[str, int], None] | None = None,
                    journal: Journal | None = None, figures: bool = True) -> BypassTestResult:
    """Runs every planned pair and gives each run set its verdict (writes nothing but the cache and the journal).

    With a journal, a pair it holds is read from it, not searched, and each pair searched is added
    to it as it finishes (:mod:`analyses.bypass.journal`). ``progress`` is called with a searched
    pair's label and 0 as its search starts, and with 1 once it is done; a pair read is not reported,
    so that a rate counts only the pairs this process searched, unless this call journaled its key
    (a pair repeated in the plan): that one is reported done, so that a bar ends at its total. With
    ``figures`` off (a caller that draws no pair, as ``report-engines``), a journal's line serves
    without its figure's paths.
    """
    own = not isinstance(cache, EvaluationCache)
    shared = EvaluationCache(cache) if own else cache
    try:
        verdicts = tuple(_verdict(p, plan.settings, shared, where, progress, journal, figures)
                         for p in plan.run_sets if p.pairs)
    finally:
        if own:
            shared.close()
    comparison = (compare_run_sets(verdicts[0], verdicts[1], alpha=plan.settings.alpha, seed=plan.settings.seed)
                  if len(verdicts) >= 2 else None)
    return BypassTestResult(tuple(map(str, stores)), plan.settings, verdicts, comparison)
