"""``landscape bench``: how much of an evaluation is physics, and how much is our Python.

The question a user asks is "how close to bare pybullet does the evaluation loop run?". The
answer is measured in one run, on the same body, settings and genomes:

1. **Loop.** Every genome is evaluated as evolution would evaluate it. The time spent building
   worlds is measured apart, so the loop's rate counts only the stepping loop.
2. **Raw.** The same genomes are evaluated again with the world's step function wrapped in a
   timer. Evaluation is deterministic, so this second pass takes exactly the same physics steps
   through exactly the same states, and the summed step times are the bare ``stepSimulation``
   cost of that same work.

The two evaluations of each genome run back to back (loop, raw, loop, raw, ...), so a burst of
load from elsewhere on the machine falls on both alike; a pass covers every genome once each
way, and the medians over passes are reported. ``ratio`` is raw
time over loop time (1.0 would mean the loop adds nothing to the physics), and
``overhead_us`` is what the loop adds per step. Evaluations per second include building worlds.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from landscape.biped._pybullet import pb
from landscape.biped.problem import BipedProblem


@dataclass(frozen=True)
class SimulationBench:
    """One measurement of the evaluation loop against bare physics steps.

    Attributes:
        problem: The problem's name.
        genomes: Genomes evaluated in each pass.
        steps: Physics steps taken in each pass.
        repeats: Pairs of passes measured; the rates are medians over them.
        loop_steps_per_s: Steps per second of the evaluation loop (world building excluded).
        raw_steps_per_s: Steps per second of the bare ``stepSimulation`` calls in the same work.
        ratio: Raw step time over loop time (median over pairs of passes): the share of the loop
            spent in physics.
        ratio_min: The lowest ratio of any pair of passes.
        ratio_max: The highest.
        overhead_us: Loop time per step beyond the physics step, microseconds.
        build_ms: Time to reset and build one world, milliseconds.
        evaluations_per_s: Whole evaluations per second, world building included.
    """

    problem: str
    genomes: int
    steps: int
    repeats: int
    loop_steps_per_s: float
    raw_steps_per_s: float
    ratio: float
    ratio_min: float
    ratio_max: float
    overhead_us: float
    build_ms: float
    evaluations_per_s: float

    def to_dict(self) -> dict[str, Any]:
        """The fields as a JSON-ready dict."""
        return asdict(self)


def bench_simulation(
    problem: BipedProblem,
    genomes: Sequence[np.ndarray],
    *,
    repeats: int = 5,
    progress: Callable[[int], None] | None = None,
) -> SimulationBench:
    """Measures the evaluation loop against bare physics on the same genomes.

    Args:
        problem: The biped problem to measure.
        genomes: The genomes to evaluate (each pass evaluates all of them).
        repeats: Pairs of passes (loop, then raw); the medians over pairs are reported, which
            keeps a noisy machine from deciding the answer.
        progress: Called with 1 after each evaluation, for a progress bar.

    Returns:
        The measurement.
    """
    sim = problem.simulator
    build = sim.build_world
    built = [0.0]
    clock = time.perf_counter

    def timed_build(*args: Any, **kwargs: Any) -> Any:
        t = clock()
        out = build(*args, **kwargs)
        built[0] += clock() - t
        return out

    stepped = [0.0]
    bare = pb.stepSimulation

    def timed_step(client: int) -> None:
        t = clock()
        bare(client)
        stepped[0] += clock() - t

    problem.evaluate(genomes[0])  # warm up the client and the caches
    loops, raws, builds, totals = [], [], [], []
    reference: list[tuple[str, int]] | None = None
    sim.build_world = timed_build  # type: ignore[method-assign]
    try:
        for _ in range(repeats):
            loop = raw = build_time = total = 0.0
            seen = []
            for g in genomes:
                sim.step_function = bare
                built[0] = 0.0
                t = clock()
                e = problem.evaluate(g)
                dt = clock() - t
                total += dt
                build_time += built[0]
                loop += dt - built[0]
                sim.step_function = timed_step
                stepped[0] = 0.0
                again = problem.evaluate(g)
                raw += stepped[0]
                if (again.fitness, again.steps) != (e.fitness, e.steps):
                    raise RuntimeError("a timed evaluation did not repeat the untimed one: not deterministic")
                seen.append((e.fitness.hex(), e.steps))
                if progress is not None:
                    progress(2)
            if reference is None:
                reference = seen
            elif seen != reference:
                raise RuntimeError("a pass did not repeat the first one: evaluation is not deterministic")
            loops.append(loop)
            raws.append(raw)
            builds.append(build_time)
            totals.append(total)
    finally:
        sim.step_function = bare
        sim.build_world = build  # type: ignore[method-assign]
    assert reference is not None
    steps = sum(n for _, n in reference)
    loop, raw = float(np.median(loops)), float(np.median(raws))
    ratios = [r / lo for r, lo in zip(raws, loops, strict=True)]
    return SimulationBench(
        problem=problem.name,
        genomes=len(genomes),
        steps=steps,
        repeats=repeats,
        loop_steps_per_s=steps / loop,
        raw_steps_per_s=steps / raw,
        ratio=float(np.median(ratios)),
        ratio_min=float(np.min(ratios)),
        ratio_max=float(np.max(ratios)),
        overhead_us=float(np.median([(lo - r) / steps * 1e6 for r, lo in zip(raws, loops, strict=True)])),
        build_ms=float(np.median(builds)) / len(genomes) * 1e3,
        evaluations_per_s=len(genomes) / float(np.median(totals)),
    )
