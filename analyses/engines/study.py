"""The engine report as a study: two studies' archives read, the work planned, then run into a frozen result.

:meth:`EnginesStudy.read` reads both study files and their archives (refusing what cannot answer
each other, :mod:`analyses.engines.pairing`); :meth:`~EnginesStudy.plan` counts each part's
evaluations on each engine from the archives and simulates nothing; :meth:`~EnginesStudy.run`
measures the parts asked for and returns an :class:`EnginesResult`, writing nothing but the cache.
H1 and the old rule's walker counts cost nothing; the slip rule costs 2 simulations a real walker;
the knockouts, the chaos and the bypass verdicts are opt-in, as in ``report-replication``.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from analyses.bypass.run_set_plan import BypassTestPlan
from analyses.bypass.run_set_test import RunSetVerdict, journaled
from analyses.bypass.validated import SIMULATED_SMOOTHING
from analyses.engines.chaos import ChaosSettings, StudyChaos, study_chaos
from analyses.engines.conclusions import (
    BYPASS_QUESTION,
    CHAOS_QUESTION,
    H1_QUESTION,
    KNOCKOUT_QUESTION,
    bypass_reading,
    chaos_reading,
    h1_reading,
    knockout_reading,
)
from analyses.engines.pairing import EnginePair, check_archived, pair_studies
from analyses.engines.parts import (
    bypass_evaluations,
    bypass_plans,
    bypass_verdict,
    has_body,
    knockouts,
    restrict,
    walker_counts,
)
from analyses.engines.verdict import Conclusion
from analyses.knockout.matched_null import NullSettings
from analyses.output.tables import plural
from analyses.replication.collect import StudyRuns, collect
from analyses.replication.knockouts import Knockouts
from analyses.replication.plan import replication_plan
from analyses.replication.selected_null import KnockoutNull
from evolve.cache import MEMORY, EvaluationCache
from evolve.executors import Where
from evolve.study_file import check_folders, read_study
from landscape.errors import InputError


@dataclass(frozen=True)
class EnginesSettings:
    """What the report measures beyond H1 and the walkers; ``report-engines``'s flags take these defaults.

    Attributes:
        knockouts: Knock out every improvement of the body sets, against the selection-matched null.
        null_draws: Random children kept an event (the replication's declared 20).
        chaos: Measure the chaos at 1 start and at ``chaos_starts``.
        chaos_starts: The smoothed landscape's K.
        neighbours: Steps of each kind around each final best.
        bypass_pairs: Pairs a body set on each engine for the bypass verdicts (None: not measured).
        bypass_starts: The starts the bypass paths are searched over: on a twin as chaotic as today's
            biped a search on one start found 1 bypass in 20 (docs/bypass.md), one over 5 found 17.
        bypass_measure_starts: The starts their profiles are measured over.
        alpha: The level of every test.
        seed: Seed of the tests' intervals and of the chaos's steps.
    """

    knockouts: bool = False
    null_draws: int = NullSettings.draws
    chaos: bool = False
    chaos_starts: int = ChaosSettings.starts
    neighbours: int = ChaosSettings.neighbours
    bypass_pairs: int | None = None
    bypass_starts: int = SIMULATED_SMOOTHING[0]
    bypass_measure_starts: int = SIMULATED_SMOOTHING[1]
    alpha: float = 0.05
    seed: int = 0

    def __post_init__(self) -> None:
        for name in ("null_draws", "chaos_starts", "neighbours", "bypass_starts", "bypass_measure_starts"):
            if getattr(self, name) < 1:
                raise InputError(f"--{name.replace('_', '-')} {getattr(self, name)}: expected at least 1")
        if self.bypass_pairs is not None and self.bypass_pairs < 1:
            raise InputError(f"--bypass-pairs {self.bypass_pairs}: expected at least 1 pair")

    @property
    def null(self) -> NullSettings:
        """The matched null's settings."""
        return NullSettings(draws=self.null_draws, seed=self.seed)

    @property
    def chaos_settings(self) -> ChaosSettings:
        """The chaos's settings."""
        return ChaosSettings(starts=self.chaos_starts, neighbours=self.neighbours, seed=self.seed)


@dataclass(frozen=True)
class PartPlan:
    """One part's cost on one engine, counted from the archives.

    Attributes:
        part: Its name.
        engine: The engine.
        evaluations: Evaluations (at most, where the work is not fixed).
        simulations: Their simulations (an evaluation over K starts counts K).
        seconds: At the study's own rate.
        note: How it is counted.
    """

    part: str
    engine: str
    evaluations: int
    simulations: int
    seconds: float
    note: str = ""


@dataclass(frozen=True)
class EngineSide:
    """What one engine's study measured.

    Attributes:
        engine: The engine.
        runs: Its archived runs of the shared run sets.
        labels: Its labels of the shared run sets, in run-set order.
        walkers: Per set: (runs, real walkers under the old rule, and under the slip rule as well).
        knocked: Every improvement of the body sets knocked out (None: not asked for).
        knockout_null: The knockouts against the matched null (None: not asked for).
        chaos: The chaos (None: not asked for).
        bypass: The bypass verdict of the body set (None: not asked for, or no pair).
        bypass_why: Why there is no bypass verdict.
    """

    engine: str
    runs: StudyRuns
    labels: tuple[str, ...]
    walkers: dict[str, tuple[int, int, int]]
    knocked: Knockouts | None = None
    knockout_null: KnockoutNull | None = None
    chaos: StudyChaos | None = None
    bypass: RunSetVerdict | None = None
    bypass_why: str = "not asked for (--bypass-pairs)"

    @property
    def stage(self) -> str:
        """The runs so far of the sets read, and which of the study's sets are not (they are restricted away)."""
        rest = [s.label for s in self.runs.study.sets if s.label not in self.labels]
        which = f"set {rest[0]} is" if len(rest) == 1 else f"sets {', '.join(rest)} are"
        return self.runs.stage_of(self.labels) + (f" (its {which} not read: the other study has no such run set)"
                                                  if rest else "")


@dataclass(frozen=True)
class EnginesResult:
    """The engine report's numbers.

    Attributes:
        settings: What was measured.
        pair: The two studies and their shared run sets.
        sides: One an engine, in the order given.
        conclusions: H1, knockouts, chaos, bypass, each on both engines.
        seconds: Wall time of the run.
    """

    settings: EnginesSettings
    pair: EnginePair
    sides: tuple[EngineSide, EngineSide]
    conclusions: tuple[Conclusion, ...]
    seconds: float = 0.0
    bypass_plans: tuple[dict[str, Any], ...] = field(default=())


def read_pair(study: str | Path, against: str | Path) -> EnginePair:
    """Both study files, read and paired (no archive read yet), refused in one line when they cannot pair."""
    files = read_study(study), read_study(against)
    for f in files:
        check_folders(f, write=False)  # an archive folder that is a file would read as no archives
    return pair_studies(*files)


@dataclass(frozen=True)
class EnginesStudy:
    """Two studies' archives, matched by run set, and the settings of what to measure on them.

    Attributes:
        pair: The studies and their shared run sets.
        runs: Each study's archived runs of the shared run sets.
        settings: What to measure.
    """

    pair: EnginePair
    runs: tuple[StudyRuns, StudyRuns]
    settings: EnginesSettings

    @classmethod
    def read(cls, pair: EnginePair, settings: EnginesSettings) -> EnginesStudy:
        """The pair's archived runs of the shared run sets, refused when a study has none yet."""
        labels = [[pair.label(i, rs) for rs in pair.run_sets] for i in (0, 1)]
        runs = (restrict(collect(pair.studies[0]), labels[0]), restrict(collect(pair.studies[1]), labels[1]))
        check_archived(pair, runs)
        return cls(pair, runs, settings)

    def labels(self, which: int) -> tuple[str, ...]:
        """Study ``which``'s labels of the shared run sets, in run-set order."""
        return tuple(self.pair.label(which, rs) for rs in self.pair.run_sets)

    def body_label(self, which: int) -> str | None:
        """Study ``which``'s label of the first shared set that evolves the body in both (run set 2, say)."""
        for rs in self.pair.run_sets:
            a, b = self.pair.label(0, rs), self.pair.label(1, rs)
            if has_body(self.runs[0], a) and has_body(self.runs[1], b):
                return (a, b)[which]
        return None

    def _bypass_plans(self, where: Where | None) -> tuple[BypassTestPlan, BypassTestPlan] | None:
        body = self.body_label(0), self.body_label(1)
        if self.settings.bypass_pairs is None or body[0] is None or body[1] is None:
            return None
        s = self.settings
        return bypass_plans(self.runs, (body[0], body[1]), s.bypass_pairs, where, starts=s.bypass_starts,
                            measure_starts=s.bypass_measure_starts, alpha=s.alpha)

    def plan(self, where: Where | None = None, *, bypass_journal: str | Path | None = None,
             null_journal: str | Path | None = None) -> tuple[PartPlan, ...]:
        """Each part's evaluations on each engine, counted from the archives (nothing is simulated).

        With ``bypass_journal``, the bypass pairs it holds are counted as read, not searched; with
        ``null_journal``, the runs whose matched null it holds are left out of the null's bound.
        """
        from analyses.bypass.journal import Journal
        from analyses.knockout.null_journal import NullJournal
        from analyses.replication.plan import journal_words

        s, out = self.settings, []
        byp = self._bypass_plans(where)
        journal = Journal(bypass_journal, flag="--bypass-journal") if bypass_journal is not None else None
        null_held = NullJournal(null_journal).runs if null_journal is not None and s.knockouts else frozenset()
        for which, runs in enumerate(self.runs):
            engine = self.pair.engines[which]
            rate = sum(r.seconds for r in runs.runs) / max(1, sum(r.evaluations for r in runs.runs))
            counted = replication_plan(restrict(runs, [x for x in self.labels(which) if has_body(runs, x)]),
                                       rescoring=False, knockouts=s.knockouts,
                                       null=s.null if s.knockouts else None, journaled=null_held)
            slip = 2 * sum(r.walker for r in runs.runs)
            out.append(PartPlan("slip rule", engine, slip // 2, slip, slip * rate, "2 simulations a real walker"))
            if s.knockouts and counted.null is not None:
                most = counted.knockout_evaluations + counted.null.most
                out.append(PartPlan("knockouts", engine, most, most, most * rate,
                                    f"{counted.improvements} improvements, {counted.null.events} body-editing; at "
                                    f"least {counted.knockout_evaluations + counted.null.fewest:,} (the matched "
                                    "null keeps drawing until its children beat the previous best)"
                                    + (f"; {journal_words(counted.null)}" if counted.null.read else "")))
            if s.chaos:
                evaluations, simulations = s.chaos_settings.evaluations(len(runs.runs))
                out.append(PartPlan("chaos", engine, evaluations, simulations, simulations * rate,
                                    f"{len(runs.runs)} final bests, {1 + 2 * s.neighbours} genomes each at 1 start "
                                    f"and at {s.chaos_starts}"))
            if s.bypass_pairs is not None and byp is None:
                out.append(PartPlan("bypass", engine, 0, 0, 0.0, "not tested: no body-editing improvement to pair "
                                    "in both studies"))
            elif byp is not None:
                pairs = len(byp[which].run_sets[0].pairs)
                held = journaled(byp[which], journal, figures=False) if journal is not None else 0
                n = bypass_evaluations(byp[which]) * (pairs - held) // pairs
                read = f", {held} of them read from {bypass_journal}" if held else ""
                budget = byp[which].run_sets[0].budget
                out.append(PartPlan("bypass", engine, n, n, n * rate,
                                    f"{plural(pairs, 'pair')} at {budget:,} evaluations a path{read}"))
        return tuple(out)

    def run(self, *, where: Where | None = None, cache: str | EvaluationCache = MEMORY,
            null_journal: str | Path | None = None, bypass_journal: str | Path | None = None) -> EnginesResult:
        """Measures what the settings ask for on both engines and reads each conclusion.

        Writes only the cache, and the journals when given: the matched null's (each run's null read
        from it or appended to it: :mod:`analyses.knockout.null_journal`) and the bypass pairs'
        (:mod:`analyses.bypass.journal`, ``test-bypass``'s); one file of each serves both engines.
        """
        t0 = time.perf_counter()
        own = not isinstance(cache, EvaluationCache)
        shared = EvaluationCache(cache) if own else cache
        try:
            sides, plans = self._measure(shared, where, null_journal, bypass_journal)
        finally:
            if own:
                shared.close()
        return EnginesResult(self.settings, self.pair, sides, self._conclusions(sides), time.perf_counter() - t0,
                             plans)

    def _measure(self, cache: EvaluationCache, where: Where | None, null_journal: str | Path | None = None,
                 bypass_journal: str | Path | None = None
                 ) -> tuple[tuple[EngineSide, EngineSide], tuple[dict[str, Any], ...]]:
        from analyses.bypass.journal import Journal
        from analyses.engines.parts import describe_pairs

        journal = Journal(bypass_journal, flag="--bypass-journal") if bypass_journal is not None else None
        s = self.settings
        byp = self._bypass_plans(where)
        sides = []
        for which, runs in enumerate(self.runs):
            labels = self.labels(which)
            side = EngineSide(self.pair.engines[which], runs, labels, walker_counts(runs, labels))
            knocked, null = (knockouts(runs, labels, s.null, cache, where, null_journal) if s.knockouts else
                             (None, None))
            chaos = study_chaos(runs.runs, s.chaos_settings, cache, where) if s.chaos else None
            bypass, why = None, side.bypass_why
            if s.bypass_pairs is not None:
                bypass = None if byp is None else bypass_verdict(byp[which], cache, where, journal, progress=True)
                why = "" if bypass is not None else "no body-editing improvement to pair on one engine"
            sides.append(EngineSide(side.engine, runs, labels, side.walkers, knocked, null, chaos, bypass, why))
        return (sides[0], sides[1]), tuple(describe_pairs(p) for p in byp or ())

    def _conclusions(self, sides: tuple[EngineSide, EngineSide]) -> tuple[Conclusion, ...]:
        s = self.settings
        h1 = []
        for which, side in enumerate(sides):
            sets = {rs: self.pair.label(which, rs) for rs in self.pair.run_sets}
            labels = (sets[2], sets[1]) if 1 in sets and 2 in sets else None
            h1.append(h1_reading(side.engine, side.runs, labels, alpha=s.alpha, seed=s.seed))
        body = self.body_label(0), self.body_label(1)
        ko = tuple(knockout_reading(x.engine, x.runs, body[i], x.knockout_null, alpha=s.alpha)
                   for i, x in enumerate(sides))
        chaos = tuple(chaos_reading(x.engine, x.runs, x.labels, x.chaos, alpha=s.alpha) for x in sides)
        byp = tuple(bypass_reading(x.engine, x.runs, body[i], x.bypass, x.bypass_why) for i, x in enumerate(sides))
        return (Conclusion("H1", H1_QUESTION, tuple(h1)), Conclusion("knockouts", KNOCKOUT_QUESTION, ko),
                Conclusion("chaos", CHAOS_QUESTION, chaos), Conclusion("bypass", BYPASS_QUESTION, byp))
