"""The replication as a result: every number the report states, computed from a study's archives.

:func:`replicate` reads the archives, scores the final bests again (the winner's curse, and the
variable-body controllers on the default body) and tests the claims; it writes nothing.
:mod:`analyses.replication.report` renders it.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from analyses.knockout.matched_null import NullSettings
from analyses.knockout.null_journal import NullJournal
from analyses.replication.claims import Claims, assess_claims
from analyses.replication.collect import StudyRuns, collect
from analyses.replication.fig5_events import fig5_trajectories
from analyses.replication.gaits import FilmedGait, film_gaits
from analyses.replication.knockouts import Knockouts, knockout_runs
from analyses.replication.reading import ClaimReading, read_claims
from analyses.replication.rescore import Rescores, biped_description, rescore
from analyses.replication.scale import slip_walkers
from analyses.replication.secondary import SecondaryClaims, assess_secondary
from analyses.replication.selected_null import KnockoutNull, knockout_null
from analyses.stats import HolmFamily, RunningTime, expected_running_time, holm
from evolve.cache import MEMORY
from evolve.evaluator import Evaluators
from evolve.executors import Where
from evolve.study_file import StudyFile

SET_NAMES = {1: "fixed body", 2: "variable body", 3: "fixed body, mass blocks", 4: "variable body, mass blocks"}


@dataclass(frozen=True)
class SetSummary:
    """One set's row of the Table 2 analogue.

    Attributes:
        label: The set.
        what: What it evolves.
        runs: Runs archived.
        planned: Runs the study plans.
        median: Median final best, ul.
        q1: Lower quartile.
        q3: Upper quartile.
        best: Best final best.
        walkers: Runs whose final best is a real walker.
        runs_with_walkers: Runs that evaluated a real walker at any generation.
        halts: How the final bests' evaluations stopped, ``(halt, runs)`` pairs, commonest first.
        touchdowns: Median alternating touchdowns of the final bests.
        first_walker: Fixed-target ERT to the first real walker (``None`` with fewer than 2 runs).
        com_height: Median centre-of-mass height over body height of the final bests.
        evaluations: Evaluations over its runs.
        seconds: Evaluation time over its runs.
    """

    label: str
    what: str
    runs: int
    planned: int
    median: float
    q1: float
    q3: float
    best: float
    walkers: int
    runs_with_walkers: int
    halts: tuple[tuple[str, int], ...]
    touchdowns: float
    first_walker: RunningTime | None
    com_height: float
    evaluations: int
    seconds: float


@dataclass(frozen=True)
class Replication:
    """The replication at whatever stage the study has reached.

    Attributes:
        study: The study file.
        runs: Its archived runs.
        sets: The Table 2 analogue, one row a set with runs.
        rescores: The final bests scored again (``None`` if not asked for, or not the biped).
        claims: The tests of H1, H3 and H4 with Holm's correction.
        knockouts: Every improvement knocked out, against random edits (``None`` if not asked for).
        knockout_family: Holm's correction over the sets' knockout tests.
        gaits: Each set's fittest final best, filmed (empty if not asked for).
        reading: Each claim's verdict at this stage, with what this stage and the planned counts could detect.
        knockout_null: The knockouts against random children selected as the real ones were, tested at
            run level (``None`` if not asked for).
        secondary: The paper's other claims as pre-specified tests (stagnation, mass blocks, the centre
            of mass against random bodies, H2).
        fig5: ``(set, paths)`` of each variable set's most Fig.-5-like improvement, with its trajectories
            (empty without the knockouts, or off the biped).
        slips: Each set's real walkers that also pass the slip rule (None off the biped).
    """

    study: StudyFile
    runs: StudyRuns
    sets: tuple[SetSummary, ...]
    rescores: Rescores | None
    claims: Claims
    knockouts: Knockouts | None = None
    knockout_family: HolmFamily | None = None
    gaits: tuple[FilmedGait, ...] = ()
    reading: tuple[ClaimReading, ...] = ()
    knockout_null: KnockoutNull | None = None
    secondary: SecondaryClaims | None = None
    fig5: tuple[tuple[str, Any], ...] = ()
    slips: dict[str, int] | None = None


def _what(runs: StudyRuns, label: str) -> str:
    plan = runs.study.set(label)
    if plan.run_set is not None:
        return f"set {plan.run_set}: {SET_NAMES[plan.run_set]}"
    if plan.transplant is not None:
        return f"set {plan.transplant}'s final-best bodies, fixed"
    return str((plan.problem or {}).get("factory"))


def summarize(runs: StudyRuns) -> tuple[SetSummary, ...]:
    """The Table 2 analogue: a row for every set with at least one archived run."""
    rows = []
    for plan in runs.study.sets:
        mine = runs.of(plan.label)
        if not mine:
            continue
        f = np.array([r.fitness for r in mine])
        q1, median, q3 = np.quantile(f, [0.25, 0.5, 0.75])
        ert = None
        if len(mine) >= 2:
            ert = expected_running_time([r.first_walker for r in mine], [r.evaluations for r in mine],
                                        name=f"set {plan.label}", target="the first real walker")
        rows.append(SetSummary(
            label=plan.label, what=_what(runs, plan.label), runs=len(mine), planned=len(plan.seeds),
            median=float(median), q1=float(q1), q3=float(q3), best=float(f.max()),
            walkers=sum(r.walker for r in mine), runs_with_walkers=sum(r.first_walker is not None for r in mine),
            halts=tuple(Counter(r.halt for r in mine).most_common()),
            touchdowns=float(np.median([r.alternating_touchdowns for r in mine])),
            first_walker=ert, com_height=float(np.median([r.com_height_ratio for r in mine])),
            evaluations=sum(r.evaluations for r in mine), seconds=sum(r.seconds for r in mine)))
    return tuple(rows)


def replicate(study: StudyFile, *, where: Where | None = None, cache: str | Path = MEMORY, starts: int = 5,
              rescoring: bool = True, knockouts: bool = False, gaits: bool = False,
              null: NullSettings | None = None, null_journal: str | Path | None = None,
              progress: bool = False) -> Replication:
    """Everything the replication report states, from the study's archives (nothing is written).

    With ``gaits``, each set's fittest final best is filmed too (:mod:`analyses.replication.gaits`);
    with ``null`` (and ``knockouts``), every body-editing improvement is set against random children
    selected as it was (:mod:`analyses.replication.selected_null`), each run's read from and added
    to ``null_journal`` when given (:mod:`analyses.knockout.null_journal`). With ``progress``, the
    knockouts and the null show their runs done, rate and ETA on stderr.
    """
    runs = collect(study)
    biped = bool(runs.runs) and all(biped_description(r.problem) is not None for r in runs.runs)
    scores = rescore(runs, starts=starts, where=where, cache=cache) if rescoring and biped else None
    knocked = family = matched = None
    fig5: tuple[tuple[str, Any], ...] = ()
    if knockouts:
        with Evaluators(cache, where=where) as evaluator_for:
            knocked = knockout_runs(runs, evaluator_for, progress=progress)
            fig5 = fig5_trajectories(knocked, cache)  # 3 simulations a variable set, with their paths
            if null is not None:
                journal = NullJournal(null_journal) if null_journal is not None else None
                matched = knockout_null(runs, knocked, evaluator_for, null, journal, progress=progress)
        tests = [t for s in knocked.sets for t in (s.test, s.paper_test) if t is not None]
        family = holm(tests, family=KNOCKOUT_FAMILY) if tests else None
    claims = assess_claims(runs, scores)
    return Replication(study=study, runs=runs, sets=summarize(runs), rescores=scores, claims=claims,
                       knockouts=knocked, knockout_family=family, gaits=film_gaits(runs.runs) if gaits else (),
                       reading=read_claims(claims, runs), knockout_null=matched, secondary=assess_secondary(runs),
                       fig5=fig5, slips=slip_walkers(runs) if biped else None)


KNOCKOUT_FAMILY = "the knockouts (each set's body edits above random body edits, by both measures)"
