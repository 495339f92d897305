"""The fixed-target expected running time of a run set, as IOHanalyzer defines it.

``ERT = sum_i min(T_i, B_i) / #{i : T_i <= B_i}``: the evaluations every run spent before it hit the
target (``T_i``) or ran out of its budget (``B_i``), over the number of runs that hit. It is the
expected cost of reaching the target by restarting runs until one does, so a set that hits rarely
pays for its failures; it is infinite when no run hits. Its interval is the percentile bootstrap
over runs (2000 resamples, seeded), a resample with no hit counting as infinite; BCa is not used
because it cannot handle an infinite statistic.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from analyses.stats import validate
from analyses.stats.effect_size import RESAMPLES
from landscape.errors import InputError


@dataclass(frozen=True)
class RunningTime:
    """A run set's fixed-target expected running time.

    Attributes:
        name: The run set.
        target: What hitting means (``best >= 20 ul``, ``first real walker``).
        runs: Runs in the set.
        hits: Runs that hit the target within their budget.
        evaluations: ``sum_i min(T_i, B_i)``, every run's spend.
        ert: ``evaluations / hits`` (infinite when no run hit).
        low: Low end of its percentile-bootstrap interval.
        high: High end (infinite when too many resamples hit nothing).
        confidence: Level of the interval.
    """

    name: str
    target: str
    runs: int
    hits: int
    evaluations: float
    ert: float
    low: float
    high: float
    confidence: float

    @property
    def success_rate(self) -> float:
        """The share of runs that hit."""
        return self.hits / self.runs

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready."""
        return asdict(self)


def hitting_time(evaluations: Sequence[float] | np.ndarray, best: Sequence[float] | np.ndarray,
                 target: float) -> float | None:
    """The evaluations at which a run's best first reached ``target`` (None when it never did).

    Args:
        evaluations: The run's evaluation counts, ascending (one per generation, say).
        best: Its best-so-far value at each of them.
        target: The level to reach (at or above).
    """
    e, b = np.asarray(evaluations, dtype=float), np.asarray(best, dtype=float)
    if e.shape != b.shape or e.ndim != 1:
        raise InputError(f"evaluations and best values must be two flat sequences of one length, not {e.shape} "
                         f"and {b.shape}")
    reached = np.flatnonzero(b >= target)
    return float(e[reached[0]]) if len(reached) else None


def expected_running_time(hitting_times: Sequence[float | None], budgets: float | Sequence[float], *,
                          name: str = "", target: str = "", confidence: float = 0.95,
                          seed: int = 0) -> RunningTime:
    """IOHanalyzer's fixed-target ERT of a run set, with a bootstrap interval.

    Args:
        hitting_times: Each run's evaluations to the target; None (or infinity) for a run that missed.
        budgets: Each run's budget in evaluations (what a run that missed spent), or one for all.
        name: The run set.
        target: What hitting means, stated in the result.
        confidence: Level of the interval.
        seed: Seed of the bootstrap.

    Raises:
        InputError: Fewer than 2 runs, budgets of another length, a budget that is not positive, a
            negative or NaN hitting time, or one beyond its run's budget.
    """
    times = np.array([np.inf if t is None else float(t) for t in hitting_times], dtype=float)
    if len(times) < 2:
        raise InputError(f"an expected running time needs at least 2 runs, not {len(times)}")
    if np.any(np.isnan(times)) or np.any(times < 0):
        raise InputError("hitting times must be evaluation counts >= 0, or None for a run that missed the target")
    b = np.broadcast_to(np.asarray(budgets, dtype=float), times.shape) if np.ndim(budgets) == 0 else \
        np.asarray(budgets, dtype=float)
    if b.shape != times.shape:
        raise InputError(f"give one budget for every run ({len(times)}), or one for all, not {len(b)}")
    if not np.all(np.isfinite(b) & (b > 0)):
        raise InputError("budgets must be positive, finite evaluation counts")
    late = np.flatnonzero(np.isfinite(times) & (times > b))
    if len(late):
        raise InputError(f"run {late[0]} hit the target at {times[late[0]]:g} evaluations, beyond its budget "
                         f"{b[late[0]]:g}; give the budget the run actually had")
    level = validate.probability(confidence, "confidence")
    spent, hit = np.minimum(times, b), np.isfinite(times)
    draws = np.random.default_rng(seed).integers(0, len(times), size=(RESAMPLES, len(times)))
    hits = hit[draws].sum(axis=1)
    ert = np.divide(spent[draws].sum(axis=1), hits, out=np.full(RESAMPLES, np.inf), where=hits > 0)
    tail = (1 - level) / 2
    low, high = np.quantile(ert, [tail, 1 - tail], method="inverted_cdf")
    total, n_hit = float(spent.sum()), int(hit.sum())
    return RunningTime(name=name, target=target, runs=len(times), hits=n_hit, evaluations=total,
                       ert=total / n_hit if n_hit else float("inf"), low=float(low), high=float(high),
                       confidence=level)
