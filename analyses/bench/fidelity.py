"""``landscape bench --part fidelity``: what each solver setting costs, and what it gives up.

A physics setting is judged against a converged reference of its engine (Bullet's PGS solver at
1000 iterations, PGS at 2000 and at 500 measured beside it to show how far the reference itself
has converged; under the mujoco engine, :mod:`analyses.bench.mujoco_candidates`) on three things,
all measured in one run:

1. **Servo tracking** on the fixed drives of :mod:`analyses.bench.servo`: the largest deviation
   from the reference's joint angles over the first 200 steps, the overshoot of a step to the
   stops, the steady error of a stall, and how far any joint went past its range.
2. **Agreement on genomes**: a fixed mix of random genomes of each run set and of evolved genomes
   read from stores is evaluated under every setting. Per group (random, evolved): the Spearman
   rank correlation of fitness with the reference's, the share of the same halts, the median
   |difference| of fitness in ul, and the share of the same walker verdict
   (:meth:`~landscape.evaluation.GaitSummary.is_walk`). The gaits are chaotic, so the reference
   itself, started leaned by 1e-4 rad, is measured too: no setting can agree with the reference
   better than the reference agrees with itself from a start no one could tell apart.
3. **Cost**: evaluations per second of the whole mix, world building included. Every genome is
   evaluated under every setting before the next genome (in a rotating order), so load from
   elsewhere on the machine falls on all settings alike; ``ratio`` is a setting's speed over the
   speed of the base physics (today's default, :class:`~landscape.biped.config.SimConfig` ``()``,
   unless the command's ``--physics`` changes it), the median over passes.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, fields
from typing import Any

import numpy as np
from scipy import stats

from analyses.bench.candidates import CANDIDATES, CHAOS_LEAN, REFERENCE, Candidate
from analyses.bench.mujoco_candidates import MUJOCO_CANDIDATES, MUJOCO_REFERENCE
from analyses.bench.servo import DRIVES, Tracking, run_drive, tracking
from landscape.biped.config import SimConfig
from landscape.biped.problem import make_problem
from landscape.biped.simulate import StartPose

NOT_A_BENCH = "not a fidelity bench summary"
"""How a dict that :meth:`FidelityBench.from_dict` cannot read is refused (a ValueError, the CLI's one line)."""


def _fields_of(cls: type, d: Any, where: str) -> dict[str, Any]:
    """``d`` with exactly ``cls``'s fields: a summary of something else is refused, not half read."""
    if not isinstance(d, dict):
        raise ValueError(f"{NOT_A_BENCH}: {where} is not an object")
    names = {f.name for f in fields(cls)}
    missing, extra = sorted(names - set(d)), sorted(set(d) - names)
    if missing or extra:
        said = ([f"lacks {', '.join(missing)}"] if missing else []) + (
            [f"has unknown {', '.join(extra)}"] if extra else [])
        raise ValueError(f"{NOT_A_BENCH}: {where} " + "; ".join(said))
    for name, value in d.items():  # the numbers the tables format: a string there would be a traceback later
        hint = next(f.type for f in fields(cls) if f.name == name)
        if hint in ("float", "float | None", "int") and not (
                (value is None and "None" in hint) or (isinstance(value, int | float) and not isinstance(value, bool))):
            raise ValueError(f"{NOT_A_BENCH}: {where}.{name} is {value!r}, not a number")
    return d


def _list_of(d: dict[str, Any], key: str, where: str = "") -> list[Any]:
    if not isinstance(d[key], list):
        raise ValueError(f"{NOT_A_BENCH}: {where + '.' if where else ''}{key} is not a list")
    return d[key]




@dataclass(frozen=True)
class Genome:
    """One genome of the mix.

    Attributes:
        group: ``random`` or ``evolved``.
        run_set: The run set whose problem evaluates it.
        genome: The genes.
        source: Where it came from (a seed, or a store, run and individual).
    """

    group: str
    run_set: int
    genome: np.ndarray
    source: str


@dataclass(frozen=True)
class Agreement:
    """How one setting's evaluations of one group of the mix agree with the reference's.

    Attributes:
        group: ``random`` or ``evolved``.
        genomes: How many.
        spearman: Rank correlation of the fitnesses (``None`` for 2 genomes or fewer, or if either
            side is constant).
        same_halt: Share of genomes halted for the same reason.
        median_abs_diff: Median |fitness - reference fitness|, ul.
        same_walker: Share with the same real-walker verdict.
    """

    group: str
    genomes: int
    spearman: float | None
    same_halt: float
    median_abs_diff: float
    same_walker: float

    @classmethod
    def from_dict(cls, d: Any, where: str = "agreement") -> Agreement:
        """Reads back what :func:`dataclasses.asdict` wrote (raises ValueError on anything else)."""
        return cls(**_fields_of(cls, d, where))


@dataclass(frozen=True)
class CandidateResult:
    """Everything measured of one setting.

    Attributes:
        name: The candidate's label.
        config: Its full physics.
        base: Whether it is the bench's base physics (today's default, unless ``--physics``
            changes it), which the ratios compare with.
        tracking: One entry per drive (empty for the chaos row, whose physics is the reference's).
        agreement: One entry per group of the mix.
        evaluations_per_s: Whole evaluations per second of the mix (median over passes).
        steps_per_s: Physics steps per second of the mix, world building included.
        ratio: Speed over the base physics, the median over passes of the ratio within each pass.
    """

    name: str
    config: dict[str, Any]
    base: bool
    tracking: tuple[Tracking, ...]
    agreement: tuple[Agreement, ...]
    evaluations_per_s: float
    steps_per_s: float
    ratio: float

    @classmethod
    def from_dict(cls, d: Any, where: str = "result") -> CandidateResult:
        """Reads back what :func:`dataclasses.asdict` wrote, its drives and groups as tuples (ValueError on else)."""
        d = _fields_of(cls, d, where)
        if not isinstance(d["config"], dict) or not isinstance(d["base"], bool) or not isinstance(d["name"], str):
            raise ValueError(f"{NOT_A_BENCH}: {where} has no name, config object or base flag")
        track = tuple(Tracking(**_fields_of(Tracking, t, f"{where}.tracking[{i}]"))
                      for i, t in enumerate(_list_of(d, "tracking", where)))
        agree = tuple(Agreement.from_dict(a, f"{where}.agreement[{i}]")
                      for i, a in enumerate(_list_of(d, "agreement", where)))
        return cls(**(d | {"tracking": track, "agreement": agree}))


@dataclass(frozen=True)
class FidelityBench:
    """The fidelity bench: the reference, then every candidate, and the mix they were judged on.

    Attributes:
        results: The reference first.
        mix: ``(group, run_set, source)`` of each genome of the mix.
        passes: Timed passes over the mix.
    """

    results: tuple[CandidateResult, ...]
    mix: tuple[tuple[str, int, str], ...]
    passes: int

    def to_dict(self) -> dict[str, Any]:
        """The fields as a JSON-ready dict."""
        return asdict(self)

    @classmethod
    def from_dict(cls, d: Any) -> FidelityBench:
        """Reads back exactly what :meth:`to_dict` wrote (through JSON too), so that a saved bench re-renders.

        Raises:
            ValueError: If ``d`` is not a bench's dict (a key missing or unknown, a number that is not).
        """
        d = _fields_of(cls, d, "the summary")
        results = tuple(CandidateResult.from_dict(r, f"results[{i}]") for i, r in enumerate(_list_of(d, "results")))
        mix = []
        for i, m in enumerate(_list_of(d, "mix")):
            if not (isinstance(m, list | tuple) and len(m) == 3 and isinstance(m[0], str) and isinstance(m[1], int)
                    and isinstance(m[2], str)):
                raise ValueError(f"{NOT_A_BENCH}: mix[{i}] is not [group, run set, source]")
            mix.append((m[0], m[1], m[2]))
        if not results or not any(r.base for r in results):
            raise ValueError(f"{NOT_A_BENCH}: no results, or none of them the base physics")
        return cls(results=results, mix=tuple(mix), passes=d["passes"])


def _agreement(group: str, ref: list[Any], got: list[Any], max_steps: int) -> Agreement:
    a = np.array([e.fitness for e in ref])
    b = np.array([e.fitness for e in got])
    rho = None
    if len(a) > 2 and np.ptp(a) > 0 and np.ptp(b) > 0:
        rho = float(stats.spearmanr(a, b).statistic)

    def walks(e: Any) -> bool:
        return e.gait is not None and e.gait.is_walk(e.steps, max_steps, e.fitness)

    return Agreement(
        group=group,
        genomes=len(a),
        spearman=rho,
        same_halt=float(np.mean([x.halt == y.halt for x, y in zip(ref, got, strict=True)])),
        median_abs_diff=float(np.median(np.abs(a - b))),
        same_walker=float(np.mean([walks(x) == walks(y) for x, y in zip(ref, got, strict=True)])),
    )


def reference_of(base: SimConfig) -> Candidate:
    """The converged reference of the base physics's engine."""
    if base.engine == "mujoco":
        return MUJOCO_REFERENCE
    return REFERENCE


def candidates_of(base: SimConfig) -> tuple[Candidate, ...]:
    """The settings judged by default under the base physics's engine."""
    if base.engine == "mujoco":
        return MUJOCO_CANDIDATES
    return CANDIDATES


def timed_rows(base: SimConfig, candidates: Sequence[Candidate]) -> tuple[Candidate, ...]:
    """The reference, the candidates, and the base physics if no candidate is it (the ratios need it)."""
    everyone: tuple[Candidate, ...] = (reference_of(base), *candidates)
    if all(c.config(base) != base or c.lean for c in everyone):
        everyone = (*everyone, Candidate("base"))
    return everyone


def bench_fidelity(
    base: SimConfig,
    mix: Sequence[Genome],
    *,
    candidates: Sequence[Candidate] | None = None,
    passes: int = 2,
    progress: Callable[[int], None] | None = None,
) -> FidelityBench:
    """Measures every candidate against the reference: servo tracking, agreement on the mix, cost.

    Args:
        base: The physics the candidates change, and that the ratios compare with.
        mix: The genomes to evaluate.
        candidates: The settings to judge (:func:`candidates_of` the base by default); the engine's
            reference (:func:`reference_of`) is always measured first.
        passes: Timed passes over the mix; every pass must repeat the first to the bit.
        progress: Called with the number of evaluations (or drives) just done; the total is
            ``len(timed_rows(base, candidates)) * (len(mix) * passes + len(DRIVES))``.

    Returns:
        The measurement.
    """
    everyone = timed_rows(base, candidates_of(base) if candidates is None else candidates)
    configs = [c.config(base) for c in everyone]
    rows = list(zip(configs, [c.lean for c in everyone], strict=True))
    d = rows.index((base, 0.0))
    traces = []
    for cfg, lean in rows:
        traces.append([run_drive(cfg, dr) for dr in DRIVES] if lean == 0 else [])
        if progress is not None:
            progress(len(DRIVES))
    run_sets = sorted({g.run_set for g in mix})
    problems = [{s: make_problem(s, cfg) for s in run_sets} for cfg, _ in rows]
    seconds = np.zeros((passes, len(rows)))
    steps = np.zeros(len(rows))
    evaluations: list[list[Any]] = [[] for _ in rows]
    clock = time.perf_counter
    for p in range(passes):
        for k, g in enumerate(mix):
            for i in np.roll(np.arange(len(rows)), k):
                lean = rows[i][1]
                t = clock()
                e = problems[i][g.run_set].evaluate(g.genome, start=StartPose(lean=lean) if lean else None)
                seconds[p, i] += clock() - t
                if p == 0:
                    evaluations[i].append(e)
                    steps[i] += e.steps
                elif (e.fitness, e.steps) != (evaluations[i][k].fitness, evaluations[i][k].steps):
                    raise RuntimeError("a pass did not repeat the first one: evaluation is not deterministic")
                if progress is not None:
                    progress(1)
    for table in problems:
        for problem in table.values():
            problem.simulator.close()
    ratios = np.median(seconds[:, [d]] / seconds, axis=0)
    total = np.median(seconds, axis=0)
    groups = sorted({g.group for g in mix}, key=["random", "evolved"].index)
    results = []
    for i, (c, cfg) in enumerate(zip(everyone, configs, strict=True)):
        agreement = tuple(
            _agreement(group, [evaluations[0][k] for k, g in enumerate(mix) if g.group == group],
                       [evaluations[i][k] for k, g in enumerate(mix) if g.group == group], base.max_steps)
            for group in groups)
        track = tuple(tracking(dr, a, r, cfg.time_step) for dr, a, r in zip(DRIVES, traces[i], traces[0],
                                                                          strict=False))  # none for the chaos row
        results.append(CandidateResult(
            name=c.name, config=cfg.to_dict(), base=(i == d), tracking=track,
            agreement=agreement, evaluations_per_s=len(mix) / float(total[i]),
            steps_per_s=float(steps[i] / total[i]), ratio=float(ratios[i])))
    return FidelityBench(results=tuple(results), mix=tuple((g.group, g.run_set, g.source) for g in mix),
                         passes=passes)


def _num(x: float | None, fmt: str) -> str:
    return "n/a" if x is None else format(x, fmt)


def format_fidelity_bench(bench: FidelityBench) -> str:
    """Two tables: servo tracking against the reference, then agreement on the mix and cost."""
    groups = [a.group for a in bench.results[0].agreement]
    counts = {a.group: a.genomes for a in bench.results[0].agreement}
    lines = [f"Servo tracking, degrees over the first 200 steps (deviation from the reference's angles; "
             f"{', '.join(d.name + (' held' if d.held else ' free') for d in DRIVES)}):", ""]
    head = ["setting", *(f"{d.name} dev" for d in DRIVES), "step overshoot", "stall error", "past a limit"]
    rows = [head, ["---"] * len(head)]
    for r in bench.results:
        if not r.tracking:
            rows.append([r.name, *("-" * 1 for _ in DRIVES), "-", "-", "-"])
            continue
        t = {x.drive: x for x in r.tracking}
        rows.append([r.name + (" *" if r.base else ""), *(f"{t[d.name].deviation:.2f}" for d in DRIVES),
                     _num(t["step"].overshoot, ".2f"), f"{t['stall'].steady_error:.2f}",
                     f"{max(x.limit_excess for x in r.tracking):.2f}"])
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    lines += ["", "Agreement with the reference on the mix (" + ", ".join(f"{counts[g]} {g}" for g in groups)
              + f" genomes) and cost ({bench.passes} timed passes, world building included):", ""]
    head = ["setting"]
    for g in groups:
        head += [f"{g} rho", f"{g} same halt", f"{g} median abs diff (ul)", f"{g} same walker"]
    head += ["evaluations/s", "steps/s", "speed vs base"]
    rows = [head, ["---"] * len(head)]
    for r in bench.results:
        row = [r.name + (" *" if r.base else "")]
        for a in r.agreement:
            row += [_num(a.spearman, ".3f"), f"{a.same_halt:.2f}", f"{a.median_abs_diff:.3f}", f"{a.same_walker:.2f}"]
        row += [f"{r.evaluations_per_s:.1f}", f"{r.steps_per_s:.0f}", f"{r.ratio:.2f}"]
        rows.append(row)
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    lines += ["", "* the base physics, which the speeds compare with. The reference leaned by "
              f"{CHAOS_LEAN:g} rad is the reference's physics from a start no one could tell apart: the "
              "agreement the chaos of the gaits allows."]
    return "\n".join(lines)
