"""Scale and departures: where this study's numbers sit against the paper's, and how the walker count hangs on its rule.

Three descriptions for the report (issue 28 section 5), no tests among them:

* **The scale** (:func:`set_scales`): the paper's only fitness numbers are Fig. 5's, 15.03 (the
  fittest of one set-2 run at generation 170) and 23.17 (its child at 171). Here each set's best
  of generation 0 (random genomes), its best at generation 170 and its final bests are given
  beside them, with the final bests' skewness and a Kolmogorov-Smirnov test against a uniform
  spread over their own range (the paper: "a roughly uniform distribution"; the range is taken
  from the sample, so that p is an approximation, on the high side).
* **The walker rule's sensitivity** (:func:`walker_sensitivity`): the count of real walkers under
  the rule (:meth:`landscape.evaluation.GaitSummary.is_walk`) and under each of its thresholds
  loosened or tightened alone, and the final bests that miss it by one criterion, with by how much;
  beside them, the walkers that also pass the slip rule (:func:`slip_walkers`: their loaded feet do
  not slide, :mod:`landscape.biped.slip`; each walker evaluated once more, probed, 2 simulations).
* **The departures** (:func:`departures`): where this model departs from the paper's, each with its
  reason, read from the study's physics.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
from scipy import stats

from analyses.replication.collect import ArchivedRun, StudyRuns, biped_of
from analyses.replication.rescore import biped_description
from landscape.evaluation import WALK_MIN_DISTANCE
from landscape.registry import rebuild

PAPER_FIG5 = (15.03, 23.17)
"""The paper's only fitness numbers: Fig. 5's parent (set 2, the fittest at generation 170) and its child at 171."""
PAPER_GENERATION = 170


@dataclass(frozen=True)
class SetScale:
    """One set's fitness scale beside the paper's.

    Attributes:
        label: The set.
        runs: Its runs.
        start: The best of generation 0 over its runs: (lowest, median, highest), ul.
        at_170: The best at generation 170 over its runs: (lowest, median, highest), ul.
        final: The final bests: (lowest, median, highest), ul.
        skewness: The final bests' sample skewness (0 for a symmetric spread; a uniform one's is 0 too).
        ks_uniform_p: Kolmogorov-Smirnov p of the final bests against a uniform spread over their own range.
    """

    label: str
    runs: int
    start: tuple[float, float, float]
    at_170: tuple[float, float, float]
    final: tuple[float, float, float]
    skewness: float
    ks_uniform_p: float


def _spread(x: np.ndarray) -> tuple[float, float, float]:
    return float(np.min(x)), float(np.median(x)), float(np.max(x))


def _scale(label: str, mine: Sequence[ArchivedRun]) -> SetScale:
    final = np.array([r.fitness for r in mine], dtype=float)
    at = min(PAPER_GENERATION, len(mine[0].best_curve) - 1)
    low, high = final.min(), final.max()
    ks = (float(stats.kstest(final, "uniform", args=(low, high - low)).pvalue) if high > low else 1.0)
    return SetScale(label=label, runs=len(mine), start=_spread(np.array([r.best_curve[0] for r in mine])),
                    at_170=_spread(np.array([r.best_curve[at] for r in mine])), final=_spread(final),
                    skewness=float(stats.skew(final)) if high > low else 0.0, ks_uniform_p=ks)


def set_scales(runs: StudyRuns) -> tuple[SetScale, ...]:
    """Each set's scale (sets of 3 runs or more: fewer have no spread to describe), then all sets pooled (``all``)."""
    out = [_scale(s.label, runs.of(s.label)) for s in runs.study.sets if len(runs.of(s.label)) >= 3]
    if len(runs.runs) >= 3:
        out.append(_scale("all", runs.runs))
    return tuple(out)


@dataclass(frozen=True)
class Variant:
    """The walker rule with one threshold changed.

    Attributes:
        name: What was changed.
        test: Whether a final best passes (steps, max_steps, steps_upright, touchdowns, distance).
    """

    name: str
    test: Callable[[int, int, int, int, float], bool]


def _rule(*, upright_short: int = 0, touchdowns: int = 4, distance: float = WALK_MIN_DISTANCE,
          share: float = 1.0) -> Callable[[int, int, int, int, float], bool]:
    def test(steps: int, max_steps: int, upright: int, alternations: int, north: float) -> bool:
        lasting = steps >= int(np.ceil(share * max_steps))
        return (lasting and upright >= min(steps, int(np.ceil(share * max_steps))) - upright_short
                and alternations >= touchdowns and north >= distance)
    return test


VARIANTS = (Variant("the rule (all steps, upright at every one, 4 alternating touchdowns, "
                    f"{WALK_MIN_DISTANCE:g} ul north)", _rule()),
            Variant("up to 20 steps not upright (1 %)", _rule(upright_short=20)),
            Variant("up to 100 steps not upright (5 %)", _rule(upright_short=100)),
            Variant("lasting and upright 95 % of the steps", _rule(share=0.95)),
            Variant("lasting and upright 90 % of the steps", _rule(share=0.90)),
            Variant("3 alternating touchdowns", _rule(touchdowns=3)),
            Variant("8 alternating touchdowns (four strides)", _rule(touchdowns=8)),
            Variant(f"{2 * WALK_MIN_DISTANCE:g} ul north (two feet's lengths)", _rule(distance=2 * WALK_MIN_DISTANCE)))
"""The rule, then each of its thresholds changed alone."""


@dataclass(frozen=True)
class NearMiss:
    """A final best the rule misses by one criterion, nearly.

    Attributes:
        label: Its set.
        seed: Its run's seed.
        fitness: Its fitness, ul.
        miss: The criterion it misses and by how much.
    """

    label: str
    seed: int
    fitness: float
    miss: str


@dataclass(frozen=True)
class WalkerSensitivity:
    """How a set's count of real walkers hangs on the rule.

    Attributes:
        label: The set.
        runs: Its runs.
        stored: Real walkers as the archives record them (the rule applied when evaluated).
        counts: ``(variant, walkers)`` for each of :data:`VARIANTS`, the rule first.
        near_misses: Its final bests that fail exactly one criterion of the rule, and that one nearly
            (within :data:`NEAR` of its threshold).
    """

    label: str
    runs: int
    stored: int
    counts: tuple[tuple[str, int], ...]
    near_misses: tuple[NearMiss, ...]


NEAR = 0.05
"""A miss is near within 5 % of its threshold: 100 steps of 2000, one touchdown, or 5 % of the distance."""


def _misses(r: ArchivedRun, max_steps: int) -> list[tuple[str, bool]]:
    """The criteria of the rule ``r`` fails: (what and by how much, whether the miss is near)."""
    out = []
    near_steps = int(NEAR * max_steps)
    if r.steps < max_steps:
        out.append((f"{max_steps - r.steps} steps short of {max_steps} ({r.halt})", max_steps - r.steps <= near_steps))
    elif r.steps_upright < r.steps:
        out.append((f"{r.steps - r.steps_upright} steps not upright", r.steps - r.steps_upright <= near_steps))
    if r.alternating_touchdowns < 4:
        out.append((f"{r.alternating_touchdowns} alternating touchdowns of 4", r.alternating_touchdowns == 3))
    if r.fitness < WALK_MIN_DISTANCE:
        out.append((f"{r.fitness:.2f} ul north of {WALK_MIN_DISTANCE:g}", r.fitness >= (1 - NEAR) * WALK_MIN_DISTANCE))
    return out


SLIP_VARIANT = "the rule and the slip rule (loaded feet sliding faster than 1 ul/s on at most 20 % of their steps)"


def slip_walkers(runs: StudyRuns) -> dict[str, int]:
    """Each set's real walkers (final bests) that also pass the slip rule, each evaluated again with its contacts."""
    from landscape.biped.slip import foot_slip

    out = {s.label: 0 for s in runs.study.sets if runs.of(s.label)}
    for r in runs.runs:
        if r.walker:
            biped, _ = biped_of(rebuild(r.problem))  # a transplant's subspace probed whole, its body filled in
            _, slip = foot_slip(biped, r.full_genome)
            out[r.label] += slip.passes()
    return out


def walker_sensitivity(runs: StudyRuns, max_steps: int, slips: dict[str, int] | None = None
                       ) -> tuple[WalkerSensitivity, ...]:
    """Each set's walkers under the rule and its variants (and the slip rule's, given), and its near misses.

    A final best's fitness is taken for its distance north, as the biped's is.
    """
    out = []
    for s in runs.study.sets:
        mine = runs.of(s.label)
        if not mine:
            continue
        counts = tuple((v.name, sum(v.test(r.steps, max_steps, r.steps_upright, r.alternating_touchdowns, r.fitness)
                                    for r in mine)) for v in VARIANTS)
        if slips is not None:
            counts += ((SLIP_VARIANT, slips.get(s.label, 0)),)
        near = tuple(NearMiss(r.label, r.seed, r.fitness, m[0][0]) for r in mine
                     if len(m := _misses(r, max_steps)) == 1 and m[0][1])
        out.append(WalkerSensitivity(s.label, len(mine), sum(r.walker for r in mine), counts, near))
    return tuple(out)


def departures(physics: Any) -> tuple[tuple[str, str, str], ...]:
    """``(what, here, why)`` of each departure from the paper's model, read from a study's physics (a SimConfig)."""
    engine = getattr(physics, "engine", "pybullet")
    return (
        ("engine", f"{engine} (the paper: MathEngine PLC's real-time simulator)",
         "the paper's simulator was MathEngine's commercial package, not available to this project; pybullet is "
         "open, and every archive replays on it to the bit on one numerics floor"),
        ("time step and solver", f"1/{1 / physics.time_step:.0f} s a step, "
         f"{physics.solver_iterations} solver iterations with {physics.solver_inner_iterations} inner sweeps "
         "over the servos (the paper gives neither; 1/240 s is pybullet's native step)",
         "which gaits evolve depends on them, and genomes do not transfer between settings; 1/240 s gave upright "
         "stepping rather than crawling, and these iterations follow the converged solver more closely than 100 "
         "plain ones (docs/physics.md, time_step and solver)"),
        ("weight scale", f"a synapse weight is {physics.weight_scale:g} x its gene (the paper: genes in [-1, 1], "
         "no scale stated)", "weights equal to the genes gave networks too weak to do more than fall "
         "(docs/physics.md, weight_scale)"),
        ("servo model", f"a torque-limited position servo, {physics.servo_force:g} N m, time constant "
         f"{physics.servo_time_constant:g} s (the paper: 'torsional actuators' driven to a desired angle)",
         "the paper gives no torque or gain; 60 N m is the body's weight at a leg's length, so a servo can brake a "
         "swinging leg but not hold a fall (docs/physics.md, servo_force)"),
        ("fall rule", f"'{physics.fall_rule}': halted when the waist is less than {physics.upright_margin:g} ul above "
         "the knees (the paper: 'the waist passes below the knees')",
         "read literally, a body lying on its side crawls north for all 2000 steps (SPEC, readings forced by the "
         "physics)"),
    )


def _biped(runs: StudyRuns) -> bool:
    return bool(runs.runs) and all(biped_description(r.problem) is not None for r in runs.runs)


def scale_summary(runs: StudyRuns, physics: Any, slips: dict[str, int] | None = None) -> dict[str, Any] | None:
    """The section's numbers for ``summary.json`` (None off the biped, as the section)."""
    if not _biped(runs):
        return None
    return {"scales": [asdict(s) for s in set_scales(runs)],
            "walker_rule": [asdict(w) for w in walker_sensitivity(runs, physics.max_steps, slips)],
            "departures": [{"what": a, "here": b, "why": c} for a, b, c in departures(physics)]}


def scale_lines(runs: StudyRuns, physics: Any, slips: dict[str, int] | None = None) -> list[str]:
    """The report's section on scale, the walker rule's sensitivity and the departures (a description, no tests).

    Only for a study of the biped (the paper's numbers, its walker rule and its physics are the biped's).
    """
    if not _biped(runs):
        return []
    scales = set_scales(runs)
    if not scales:
        return []
    lines = ["## Scale, the walker rule, and departures from the paper", "",
             f"The paper's only fitness numbers are Fig. 5's: {PAPER_FIG5[0]:.2f} ul, the fittest of one set-2 run at "
             f"generation {PAPER_GENERATION}, and {PAPER_FIG5[1]:.2f}, its child at {PAPER_GENERATION + 1}. Here "
             "(lowest, median, highest over each set's runs; described, not tested):", "",
             f"| set | runs | best of generation 0 | best at generation {PAPER_GENERATION} | final bests | "
             "final bests' skewness | KS p against a uniform spread over their range |",
             "|---|---|---|---|---|---|---|"]

    def cell(x: tuple[float, float, float]) -> str:
        return f"{x[0]:.1f}, {x[1]:.1f}, {x[2]:.1f}"

    for s in scales:
        lines.append(f"| {s.label} | {s.runs} | {cell(s.start)} | {cell(s.at_170)} | {cell(s.final)} | "
                     f"{s.skewness:.2f} | {s.ks_uniform_p:.2g} |")
    pooled = scales[-1]
    lines += ["", f"So the paper's Fig. 5 numbers sit at this study's generation-0 level (the bests of its random "
              f"genomes: {pooled.start[0]:.1f}-{pooled.start[2]:.1f} ul over all runs; a fall alone reaches 11-14 ul, "
              f"SPEC.md), while the final bests' median is {pooled.final[1]:.1f} ul. The two scales differ (engine, "
              "servos, weight scale: below), so only contrasts within the study are set beside the paper's. The "
              "paper calls its final bests roughly uniform; over all sets pooled their skewness is "
              f"{pooled.skewness:.2f} (0 for a uniform spread; above 0, a long right tail: a few runs far above the "
              f"rest), and KS p = {pooled.ks_uniform_p:.2g} against a uniform spread over their range (the range taken "
              "from the data, so p is on the high side).", ""]
    sens = walker_sensitivity(runs, physics.max_steps, slips)
    if sens:
        names = [n for n, _ in sens[0].counts]
        lines += ["The walker rule's sensitivity: the real walkers among each set's final bests under the rule and "
                  "with one threshold changed at a time:", "",
                  "| set | runs | " + " | ".join(names) + " |", "|---|---|" + "---|" * len(names)]
        for w in sens:
            lines.append(f"| {w.label} | {w.runs} | " + " | ".join(str(n) for _, n in w.counts) + " |")
        near = [m for w in sens for m in w.near_misses]
        misses = "; ".join(f"set {m.label} seed {m.seed} ({m.fitness:.1f} ul): {m.miss}" for m in near) or "none"
        lines += ["", f"Final bests that miss the rule by one criterion, within {NEAR:.0%} of its threshold: {misses}.",
                  ""]
    lines += ["Departures from the paper's model, each with its reason:", "",
              *(f"- **{what}**: {here}; {why}." for what, here, why in departures(physics)), ""]
    return lines
