"""``landscape bench``: how much of an evaluation is physics, and how much is our Python.

The question a user asks is "how close to bare physics does the evaluation loop run?". The
answer is measured in one run, on the same body, settings and genomes (under the mujoco engine
the bare physics is the MuJoCo world's step, ``mj_step``, and world building its compiling of the
model; :func:`bench_engines` measures several engines alternated in one run, for their ratio):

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

Every figure is wall-clock time; the ``cpu_`` figures are the same measurements in the process's
CPU time, which a busy machine (this one shares its cores with a study at a higher priority)
stretches far less than it stretches wall-clock time. A CPU clock is read by a system call, a
fraction of a microsecond that the timed physics steps carry.
"""

from __future__ import annotations

import contextlib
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
        cpu_loop_us: CPU time of the loop per step, microseconds (world building excluded).
        cpu_physics_us: CPU time of the bare physics step, microseconds.
        cpu_ratio: ``cpu_physics_us / cpu_loop_us`` (median over pairs of passes).
        cpu_overhead_us: CPU time per step of the loop beyond the physics step, microseconds.
        cpu_build_ms: CPU time to build one world, milliseconds.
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
    cpu_loop_us: float
    cpu_physics_us: float
    cpu_ratio: float
    cpu_overhead_us: float
    cpu_build_ms: float

    def to_dict(self) -> dict[str, Any]:
        """The fields as a JSON-ready dict."""
        return asdict(self)


@dataclass(frozen=True)
class EngineComparison:
    """Two or more engines measured on the same genomes, alternated genome by genome in one run.

    Attributes:
        benches: One measurement per engine, in the order given.
        loop_ratio: Per engine, its loop time per step over the first engine's (median over passes
            of the ratio within each pass, so a burst of load from elsewhere falls on both).
        physics_ratio: The same for the bare physics step.
        evaluation_ratio: The same for whole evaluations per 1000 steps, world building included.
    """

    benches: tuple[SimulationBench, ...]
    loop_ratio: tuple[float, ...]
    physics_ratio: tuple[float, ...]
    evaluation_ratio: tuple[float, ...]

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
    return bench_engines([problem], genomes, repeats=repeats, progress=progress).benches[0]


class _Timers:
    """Wraps one problem's world building and physics step with timers (pybullet's or MuJoCo's calls)."""

    def __init__(self, problem: BipedProblem) -> None:
        self.problem, self.sim = problem, problem.simulator
        self.mujoco = problem.config.engine == "mujoco"
        self.built = self.stepped = self.cpu_built = self.cpu_stepped = 0.0
        self.timing = False
        clock, cpu = time.perf_counter, time.process_time
        name = "mujoco_world" if self.mujoco else "build_world"
        self._name, build = name, getattr(self.sim, name)

        def timed_build(*args: Any, **kwargs: Any) -> Any:
            t, c = clock(), cpu()
            out = build(*args, **kwargs)
            self.cpu_built += cpu() - c
            self.built += clock() - t
            return out

        self._timed_build = timed_build
        bare = pb.stepSimulation

        def timed_step(client: int) -> None:
            t, c = clock(), cpu()
            bare(client)
            self.cpu_stepped += cpu() - c
            self.stepped += clock() - t

        def wrap(step: Callable[[], None]) -> Callable[[], None]:
            def timed() -> None:
                t, c = clock(), cpu()
                step()
                self.cpu_stepped += cpu() - c
                self.stepped += clock() - t
            return timed

        self._timed_step, self._wrap = timed_step, wrap

    def __enter__(self) -> _Timers:
        setattr(self.sim, self._name, self._timed_build)
        return self

    def __exit__(self, *exc: object) -> None:
        delattr(self.sim, self._name)  # the instance attribute goes; the method shows again
        self.sim.step_function = pb.stepSimulation
        self.sim.mujoco_step_wrapper = None

    def raw(self, on: bool) -> None:
        """Times the physics steps of the next evaluations (or stops timing them)."""
        if self.mujoco:
            self.sim.mujoco_step_wrapper = self._wrap if on else None
        else:
            self.sim.step_function = self._timed_step if on else pb.stepSimulation


def bench_engines(
    problems: Sequence[BipedProblem],
    genomes: Sequence[np.ndarray],
    *,
    repeats: int = 5,
    progress: Callable[[int], None] | None = None,
) -> EngineComparison:
    """:func:`bench_simulation` for several problems (an engine each) at once, alternated genome by genome.

    Each genome is evaluated by every problem in turn (the order rotating from genome to genome),
    loop pass then raw pass, so load from elsewhere on the machine falls on every engine alike.

    Args:
        problems: The problems, e.g. one run set under each engine; the ratios compare with the first.
        genomes: The genomes (of the problems' common layout).
        repeats: Pairs of passes; medians over them are reported.
        progress: Called with 2 after each genome's two evaluations by one problem.
    """
    clock, cpu = time.perf_counter, time.process_time
    n = len(problems)
    loops, raws, builds, totals = (np.zeros((repeats, n)) for _ in range(4))
    cpu_loops, cpu_raws, cpu_builds = (np.zeros((repeats, n)) for _ in range(3))
    references: list[list[tuple[str, int]] | None] = [None] * n
    with contextlib.ExitStack() as stack:
        timers = [stack.enter_context(_Timers(p)) for p in problems]
        for p in problems:
            p.evaluate(genomes[0])  # warm up the clients and the caches
        for r in range(repeats):
            seen: list[list[tuple[str, int]]] = [[] for _ in problems]
            for k, g in enumerate(genomes):
                for i in np.roll(np.arange(n), k):
                    tm = timers[i]
                    tm.raw(False)
                    tm.built = tm.cpu_built = 0.0
                    t, c = clock(), cpu()
                    e = tm.problem.evaluate(g)
                    dc = cpu() - c
                    dt = clock() - t
                    totals[r, i] += dt
                    builds[r, i] += tm.built
                    loops[r, i] += dt - tm.built
                    cpu_builds[r, i] += tm.cpu_built
                    cpu_loops[r, i] += dc - tm.cpu_built
                    tm.raw(True)
                    tm.stepped = tm.cpu_stepped = 0.0
                    again = tm.problem.evaluate(g)
                    tm.raw(False)
                    raws[r, i] += tm.stepped
                    cpu_raws[r, i] += tm.cpu_stepped
                    if (again.fitness, again.steps) != (e.fitness, e.steps):
                        raise RuntimeError("a timed evaluation did not repeat the untimed one: not deterministic")
                    seen[i].append((e.fitness.hex(), e.steps))
                    if progress is not None:
                        progress(2)
            for i in range(n):
                if references[i] is None:
                    references[i] = seen[i]
                elif seen[i] != references[i]:
                    raise RuntimeError("a pass did not repeat the first one: evaluation is not deterministic")
    steps = np.array([sum(m for _, m in ref) for ref in references if ref is not None], dtype=float)
    benches = []
    for i, p in enumerate(problems):
        loop, raw = float(np.median(loops[:, i])), float(np.median(raws[:, i]))
        ratios = raws[:, i] / loops[:, i]
        benches.append(SimulationBench(
            problem=p.name if n == 1 else f"{p.name} ({p.config.engine})",
            genomes=len(genomes),
            steps=int(steps[i]),
            repeats=repeats,
            loop_steps_per_s=steps[i] / loop,
            raw_steps_per_s=steps[i] / raw,
            ratio=float(np.median(ratios)),
            ratio_min=float(np.min(ratios)),
            ratio_max=float(np.max(ratios)),
            overhead_us=float(np.median((loops[:, i] - raws[:, i]) / steps[i] * 1e6)),
            build_ms=float(np.median(builds[:, i])) / len(genomes) * 1e3,
            evaluations_per_s=len(genomes) / float(np.median(totals[:, i])),
            cpu_loop_us=float(np.median(cpu_loops[:, i])) / steps[i] * 1e6,
            cpu_physics_us=float(np.median(cpu_raws[:, i])) / steps[i] * 1e6,
            cpu_ratio=float(np.median(cpu_raws[:, i] / cpu_loops[:, i])),
            cpu_overhead_us=float(np.median((cpu_loops[:, i] - cpu_raws[:, i]) / steps[i] * 1e6)),
            cpu_build_ms=float(np.median(cpu_builds[:, i])) / len(genomes) * 1e3,
        ))

    def against_first(times: np.ndarray) -> tuple[float, ...]:
        per_step = times / steps
        return tuple(float(np.median(per_step[:, i] / per_step[:, 0])) for i in range(n))

    return EngineComparison(benches=tuple(benches), loop_ratio=against_first(loops),
                            physics_ratio=against_first(raws), evaluation_ratio=against_first(totals))
