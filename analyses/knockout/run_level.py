"""The matched null tested at run level: events of one run are not independent, so runs are the units.

For a measure (the Moebius body part, the paper's measure, or the control part) and a kind of event
(body edits only, body and control, or both kinds pooled), each event's real value is set against
the mean of its kept random children's; each run's events are averaged, real and null apart; and
the runs' pairs go to a two-sided Wilcoxon signed-rank test (:func:`analyses.stats.compare_pairs`),
whose rank-biserial r_rb is the effect. The test is repeated with each single draw in place of the
mean (draw k of every event, cycling through the children of an event that kept fewer than k + 1),
and the spread of r_rb and p over those draws is reported: a result that hangs on one null draw
shows it. Each event's percentile among its own kept children
(0.5: no different from them) is given as a description.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from analyses.knockout.matched_null import NullEvent
from analyses.stats import GroupComparison, PairedComparison, compare_groups, compare_pairs

KINDS = {"all": ("body", "both"), "body": ("body",), "both": ("both",)}
"""The event kinds a test pools: every body-editing event, body edits only, body and control edits."""


@dataclass(frozen=True)
class RunLevelTest:
    """Real against selected random children for one measure and kind of event, at run level.

    Attributes:
        label: What was tested (the key of this test in a Holm family).
        measure: ``body``, ``paper`` or ``control``.
        kind: ``all``, ``body`` or ``both``.
        runs: Runs with an event of this kind that kept a random child.
        events: Such events.
        median_real: Median over events of the real measure, ul.
        median_null: Median over events of the mean of its kept children's, ul.
        mean_percentile: Mean over events of the real value's percentile among its kept children
            (ties count half): 0.5 when the real edits are like the selected random ones.
        test: Run means of the real measure against run means of the null's (two-sided Wilcoxon),
            ``None`` with fewer than 2 runs.
        draw_r_rb: r_rb of the same test with draw k alone of every event (cycling through an event's
            kept children), for k up to the most children an event kept.
        draw_p: Their p.
    """

    label: str
    measure: str
    kind: str
    runs: int
    events: int
    median_real: float | None
    median_null: float | None
    mean_percentile: float | None
    test: PairedComparison | None
    draw_r_rb: tuple[float, ...]
    draw_p: tuple[float, ...]

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready."""
        return asdict(self)


def _pick(events: Sequence[NullEvent], kind: str) -> list[NullEvent]:
    return [e for e in events if e.kind in KINDS[kind] and e.kept > 0]


def run_means(events: Sequence[NullEvent], measure: str, kind: str, draw: int | None = None
              ) -> tuple[list[str], np.ndarray, np.ndarray]:
    """(runs, each run's mean real measure, each run's mean null measure) over its events of ``kind``.

    With ``draw``, the null of each event is one kept child alone: its ``draw``-th, cycling through what it
    kept (an event that kept 3 gives its 1st, 2nd, 3rd, 1st, ...), so that every draw holds every event.
    """
    chosen = _pick(events, kind)
    runs = sorted({e.run for e in chosen})
    real, null = [], []
    for r in runs:
        mine = [e for e in chosen if e.run == r]
        real.append(np.mean([e.real[measure] for e in mine]))
        null.append(np.mean([np.mean(e.null[measure]) if draw is None else e.null[measure][draw % e.kept]
                             for e in mine]))
    return runs, np.array(real, dtype=float), np.array(null, dtype=float)


def _percentile(e: NullEvent, measure: str) -> float:
    null = np.asarray(e.null[measure])
    real = e.real[measure]
    return float((np.sum(null < real) + 0.5 * np.sum(null == real)) / len(null))


def run_level_test(events: Sequence[NullEvent], measure: str, kind: str, *, name: str, seed: int = 0
                   ) -> RunLevelTest:
    """Real against selected random children at run level (see the module docstring)."""
    chosen = _pick(events, kind)
    label = f"{name}: real {measure} {'part' if measure != 'paper' else 'measure'} vs selected random ({kind} events)"
    runs, real, null = run_means(events, measure, kind)
    test = None
    spread_r, spread_p = [], []
    if len(runs) >= 2:
        test = compare_pairs(real, null, names=("real", "selected random"), alternative="two-sided", seed=seed,
                             label=label)
        for k in range(max(e.kept for e in chosen)):  # as many single draws as the most any event kept
            _, r_k, n_k = run_means(events, measure, kind, draw=k)
            t = compare_pairs(r_k, n_k, alternative="two-sided", seed=seed)
            spread_r.append(t.r_rb.estimate)
            spread_p.append(t.p)
    return RunLevelTest(
        label=label, measure=measure, kind=kind, runs=len(runs), events=len(chosen),
        median_real=float(np.median([e.real[measure] for e in chosen])) if chosen else None,
        median_null=float(np.median([np.mean(e.null[measure]) for e in chosen])) if chosen else None,
        mean_percentile=float(np.mean([_percentile(e, measure) for e in chosen])) if chosen else None,
        test=test, draw_r_rb=tuple(spread_r), draw_p=tuple(spread_p))


def compare_sets(first: Sequence[NullEvent], second: Sequence[NullEvent], names: tuple[str, str], *,
                 measure: str = "body", seed: int = 0) -> GroupComparison | None:
    """Two sets' runs compared by their real-minus-null run means (two-sided Mann-Whitney); None with < 2 runs a set."""
    diffs = []
    for events in (first, second):
        _, real, null = run_means(events, measure, "all")
        diffs.append(real - null)
    if min(len(d) for d in diffs) < 2:
        return None
    return compare_groups(diffs[0], diffs[1], names=names, alternative="two-sided", seed=seed,
                          label=f"{names[0]} vs {names[1]}: real minus selected random {measure} part, run means")
