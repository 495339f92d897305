"""One conclusion asked of two engines: its statistic on each, a verdict on each, and whether they agree.

A conclusion of the landscape (set 2 above set 1, the body's share of improvements, ...) belongs to
the biped only if it holds whatever simulates it; so each row gives the statistic with its interval
on each engine, a verdict on each (``shown``, ``not shown``, ``not tested: <why>``; "not shown" as the
replication says it: a test that did not reject, not evidence of absence) and their agreement:
``both``, ``one (<engine>)`` or ``neither``, the engines on which it is shown.

Verdict words follow the replication's rule (``docs/statistics.md``, "Looks";
:func:`analyses.replication.reading.read_claims`): a test whose sets are short of their planned
counts is an interim look, reported by its estimate and interval, labelled interim, with no
verdict. A row reads two studies, so it gives verdicts only when every set it reads in each study
is at its planned counts: "holds on pybullet" beside an interim look at MuJoCo would be a verdict at
a look.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

HOLDS = "shown"
DOES_NOT_HOLD = "not shown"
INTERIM = "interim look: no verdict before the planned counts"


@dataclass(frozen=True)
class EngineReading:
    """A conclusion's test on one engine's study.

    Attributes:
        engine: The engine (``pybullet``, ``mujoco``).
        statistic: The effect's name (``A12``, ``r_rb``, ``share of bypass verdicts``).
        estimate: Its value (None: not tested).
        low: Its interval's low end (None: none).
        high: Its high end.
        p: The test's p.
        sets: The sets the conclusion reads, in the study's labels.
        n: Runs read, per set of ``sets``.
        planned: Runs the study plans in those sets.
        holds: Whether the test rejects in the conclusion's direction (None: not tested).
        why: Why it was not tested (empty when tested).
        note: What else a reader needs (the detectable effect, the events, the pairs).
    """

    engine: str
    statistic: str
    estimate: float | None = None
    low: float | None = None
    high: float | None = None
    p: float | None = None
    sets: tuple[str, ...] = ()
    n: tuple[int, ...] = ()
    planned: tuple[int, ...] = ()
    holds: bool | None = None
    why: str = ""
    note: str = ""

    @property
    def tested(self) -> bool:
        """Whether a test was made."""
        return self.holds is not None

    @property
    def interim(self) -> bool:
        """Short of the planned counts in a set it reads (the rule of ``reading.read_claims``)."""
        return not all(a >= b for a, b in zip(self.n, self.planned, strict=True))

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready."""
        return asdict(self) | {"interim": self.interim}


def not_tested(engine: str, statistic: str, why: str, *, sets: tuple[str, ...] = (), n: tuple[int, ...] = (),
               planned: tuple[int, ...] = ()) -> EngineReading:
    """A reading without a test, saying why."""
    return EngineReading(engine=engine, statistic=statistic, sets=sets, n=n, planned=planned, why=why)


def counts_text(r: EngineReading) -> str:
    """``runs 3 and 2 of 3 and 2 planned (sets 2 and 1)``."""
    if not r.n:
        return "no runs read"
    return (f"runs {' and '.join(map(str, r.n))} of {' and '.join(map(str, r.planned))} planned "
            f"(set{'s' if len(r.sets) > 1 else ''} {' and '.join(r.sets)})")


@dataclass(frozen=True)
class Conclusion:
    """One conclusion, on both engines.

    Attributes:
        name: Short name (``H1``, ``knockouts``, ``chaos``, ``bypass``).
        question: The conclusion in words, with its test.
        readings: One an engine, in the order of the studies given (the study, then ``--against``).
    """

    name: str
    question: str
    readings: tuple[EngineReading, ...]

    @property
    def final(self) -> bool:
        """Whether every reading is at its planned counts (verdict words allowed).

        An untested reading counts too: a study too short to test (1 run of 10, say) is still short,
        and a verdict on the other engine beside it would come and go as its runs arrive (given at
        1 run, withheld at 2 to 9, given at 10): a verdict at a look.
        """
        return not any(r.interim for r in self.readings)

    def verdict(self, reading: EngineReading) -> str:
        """``shown``, ``not shown``, ``not tested: <why>``, or the interim label."""
        if not reading.tested:
            return f"not tested: {reading.why}"
        if not self.final:
            return INTERIM
        return HOLDS if reading.holds else DOES_NOT_HOLD

    @property
    def agreement(self) -> str:
        """``both``, ``one (<engine>)``, ``neither``; or why there is no answer (interim, untested)."""
        untested = [r.engine for r in self.readings if not r.tested]
        if untested:
            return f"no answer: not tested on {' and '.join(untested)}"
        if not self.final:
            return INTERIM
        holding = [r.engine for r in self.readings if r.holds]
        if len(holding) == len(self.readings):
            return "both"
        return f"one ({holding[0]})" if holding else "neither"

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready, each reading with its verdict."""
        return {"name": self.name, "question": self.question, "agreement": self.agreement, "final": self.final,
                "readings": [r.to_dict() | {"verdict": self.verdict(r)} for r in self.readings]}


def interval_text(r: EngineReading) -> str:
    """``A12 = 0.71 [0.55, 0.85], p = 0.012`` (or why untested)."""
    if r.estimate is None:
        return "-"
    interval = ("" if r.high is None else f" (bound {r.high:.2f})" if r.low is None else
                f" [{r.low:.2f}, {r.high:.2f}]")
    p = "" if r.p is None else f", p = {r.p:.2g}"
    return f"{r.statistic} = {r.estimate:.2f}{interval}{p}"
