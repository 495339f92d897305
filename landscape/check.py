"""``check_problem``: the conformance suite every :class:`~landscape.problem.Problem` must pass.

In the spirit of Gymnasium's ``check_env`` and scikit-learn's ``check_estimator``: an analysis
may rely on everything checked here, and nothing else, about a problem.
"""

from __future__ import annotations

import dataclasses
import json
import math
from collections.abc import Callable

import numpy as np

from landscape.evaluation import HALTS, Evaluation, GaitSummary
from landscape.genome import GenomeLayout
from landscape.registry import rebuild


class ProblemCheckError(AssertionError):
    """A problem broke the protocol; the message says which check and how."""


def _require(condition: bool, message: str) -> None:
    if not condition:
        raise ProblemCheckError(message)


def _same(a: Evaluation, b: Evaluation) -> bool:
    """Bit-identical fitness, steps, halt and gait."""
    return (
        a.fitness.hex() == b.fitness.hex()
        and a.steps == b.steps
        and a.halt == b.halt
        and a.gait == b.gait
    )


def _check_layout(layout: object) -> None:
    _require(isinstance(layout, GenomeLayout), f"layout is {type(layout).__name__}, expected a GenomeLayout")
    assert isinstance(layout, GenomeLayout)
    n = len(layout)
    _require(n >= 1, "layout has no loci")
    both = np.concatenate([layout.control_loci, layout.morphology_loci])
    _require(
        np.array_equal(np.sort(both), np.arange(n)),
        "control_loci and morphology_loci must split the loci between them",
    )
    for locus in layout.loci:
        _require(math.isfinite(locus.low) and math.isfinite(locus.high) and locus.low < locus.high,
                 f"locus {locus.name!r} has range [{locus.low}, {locus.high}]")
        _require(locus.decode(-1.0) == locus.low and locus.decode(1.0) == locus.high,
                 f"locus {locus.name!r} does not map genes -1 and 1 onto its range ends")


def _check_evaluation(e: object, *, trajectory: bool) -> None:
    _require(isinstance(e, Evaluation), f"evaluate returned {type(e).__name__}, expected an Evaluation")
    assert isinstance(e, Evaluation)
    _require(dataclasses.is_dataclass(e) and type(e).__dataclass_params__.frozen, "Evaluation must be frozen")
    _require(isinstance(e.fitness, float) and math.isfinite(e.fitness), f"fitness {e.fitness!r} is not a finite float")
    _require(isinstance(e.steps, int) and e.steps >= 0, f"steps {e.steps!r} is not a count")
    _require(e.halt in HALTS, f"halt {e.halt!r} is not one of {HALTS}")
    if e.gait is not None:
        g = e.gait
        _require(isinstance(g, GaitSummary), "gait must be a GaitSummary")
        counts = (g.touchdowns_left, g.touchdowns_right, g.alternating_touchdowns, g.steps_upright)
        _require(all(isinstance(x, int) and x >= 0 for x in counts), f"gait counts {counts} must be counts")
        _require(g.alternating_touchdowns <= g.touchdowns_left + g.touchdowns_right,
                 "more alternating touchdowns than touchdowns")
        _require(g.steps_upright <= e.steps, "more upright steps than steps")
        _require(0.0 <= g.single_support_share <= 1.0, "single_support_share outside [0, 1]")
        _require(math.isfinite(g.lowest_com_height), "lowest_com_height is not finite")
    if not trajectory:
        _require(e.trajectory is None, "a trajectory came back that was not asked for")
    elif e.trajectory is not None:
        t = np.asarray(e.trajectory)
        _require(t.shape == (e.steps + 1, 3), f"trajectory has shape {t.shape}, expected ({e.steps + 1}, 3)")
        _require(bool(np.all(np.isfinite(t))), "trajectory has non-finite values")


def _check_refuses(evaluate: Callable[[object], object], n: int) -> None:
    good = np.zeros(n)
    bad: dict[str, object] = {
        "too short": np.zeros(n - 1),
        "too long": np.zeros(n + 1),
        "NaN": np.where(np.arange(n) == n // 2, np.nan, 0.0),
        "infinity": np.where(np.arange(n) == 0, np.inf, 0.0),
        "above 1": np.where(np.arange(n) == n - 1, 1.5, 0.0),
        "below -1": np.where(np.arange(n) == 0, -1.0000001, 0.0),
        "2-d": good.reshape(1, n),
        "not numbers": ["x"] * n,
    }
    for what, genome in bad.items():
        try:
            evaluate(genome)
        except ValueError as exc:
            _require(bool(str(exc)), f"the ValueError for a genome {what} has no message")
        else:
            raise ProblemCheckError(f"a genome {what} was accepted; it must raise ValueError")


def _check_rebuild(problem: object, genomes: list[np.ndarray], results: list[Evaluation]) -> None:
    """The description survives JSON and rebuilds a problem that evaluates to the same bits."""
    description = problem.describe()  # type: ignore[attr-defined]
    try:
        text = json.dumps(description, allow_nan=False)
    except (TypeError, ValueError) as exc:
        raise ProblemCheckError(f"describe() is not JSON-ready: {exc}") from None
    _require(json.loads(text) == description, "describe() does not survive a JSON round trip unchanged")
    try:
        twin = rebuild(json.loads(text))
    except ValueError as exc:
        raise ProblemCheckError(f"the problem cannot be rebuilt from its description: {exc}") from None
    _require(twin.describe() == description, "the rebuilt problem describes itself differently")
    for i, (g, e) in enumerate(zip(genomes, results, strict=True)):
        other = twin.evaluate(g)
        _require(_same(other, e), f"genome {i}: the rebuilt problem gave {other.fitness!r}, the original "
                 f"{e.fitness!r}; rebuild(describe()) must evaluate to the same bits")


def check_problem(problem: object, *, samples: int = 3, seed: int = 0) -> list[str]:
    """Checks that a problem keeps the :class:`~landscape.problem.Problem` protocol.

    Args:
        problem: The problem to check.
        samples: Random genomes to evaluate besides the midpoint and the corners.
        seed: Seed for those genomes.

    Returns:
        The names of the checks that passed.

    Raises:
        ProblemCheckError: On the first check that fails, saying what was wrong.
    """
    passed: list[str] = []
    for attr in ("name", "layout", "config", "evaluate", "describe"):
        _require(hasattr(problem, attr), f"problem has no {attr!r}")
    name = problem.name  # type: ignore[attr-defined]
    _require(isinstance(name, str) and bool(name), f"name {name!r} must be a non-empty string")
    config = problem.config  # type: ignore[attr-defined]
    _require(dataclasses.is_dataclass(config) and type(config).__dataclass_params__.frozen,
             "config must be a frozen dataclass")
    if hasattr(config, "to_dict"):
        json.dumps(config.to_dict())
    passed.append("attributes")

    layout = problem.layout  # type: ignore[attr-defined]
    _check_layout(layout)
    passed.append("layout")

    evaluate = problem.evaluate  # type: ignore[attr-defined]
    n = len(layout)
    rng = np.random.default_rng(seed)
    genomes = [np.zeros(n), -np.ones(n), np.ones(n)] + [rng.uniform(-1, 1, n) for _ in range(samples)]
    results = []
    for g in genomes:
        e = evaluate(g)
        _check_evaluation(e, trajectory=False)
        results.append(e)
    passed.append("evaluation fields")

    again = [evaluate(g) for g in reversed(genomes)][::-1]
    for i, (a, b) in enumerate(zip(results, again, strict=True)):
        _require(_same(a, b), f"genome {i} evaluated twice gave {a.fitness!r} then {b.fitness!r}: not exact")
    passed.append("exact repeat, in another order")

    _check_rebuild(problem, genomes, results)
    passed.append("rebuilt from its description")

    g = genomes[-1]
    with_path = evaluate(g, trajectory=True)
    _check_evaluation(with_path, trajectory=True)
    _require(_same(with_path, results[-1]), "asking for the trajectory changed the evaluation")
    passed.append("trajectory")

    _check_refuses(evaluate, n)
    passed.append("bad genomes refused")
    return passed
