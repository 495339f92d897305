"""``landscape bench --part slip``: how fast loaded feet move, and the walkers the slip rule keeps.

Every run of the given stores (lineage stores or archives, either engine) has its final best
evaluated once more under its own stored physics with :func:`landscape.biped.slip.foot_slip`; the
loaded foot-steps' contact-point speeds, pooled by engine, give the distribution the rule's
thresholds are read from, and each store's runs are counted as real walkers under the old rule
(:meth:`~landscape.evaluation.GaitSummary.is_walk`) and under the old rule and the slip rule.
:func:`walker_counts` is what a report calls for its column.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from evolve.lineage import Lineage
from landscape.biped.slip import SLIP_SHARE, SLIP_SPEED, FootSlip, foot_slip
from landscape.errors import InputError

SPEEDS = (0.1, 0.3, 1.0, 3.0, 10.0)
"""ul/s: the speeds at which the bench reports the share of loaded foot-steps moving faster."""


@dataclass(frozen=True)
class RunSlip:
    """The final best of one run, evaluated again with its loaded foot-steps.

    Attributes:
        label: The run's group: an archive's name before ``-seed`` (``set1``), else ``run set N``.
        source: Store and run.
        engine: Its stored engine.
        walker: A real walker under the old rule.
        fitness: Its fitness, ul (as stored: the probe repeats it).
        slip: Its loaded foot-steps.
    """

    label: str
    source: str
    engine: str
    walker: bool
    fitness: float
    slip: FootSlip


def _label(path: Path, run_set: int | None) -> str:
    match = re.match(r"(.+?)-seed\d+$", path.stem)
    return match.group(1) if match else f"run set {run_set}"


def biped_final_bests(stores: Sequence[str | Path], part: str) -> list[tuple[Path, int, Any, Any, int]]:
    """Every run's final best of the stores with its problem and run set: ``(path, run, best, problem, run_set)``.

    Raises:
        InputError: Before any evaluation, when a run is not of the biped (these parts probe its feet and gaits).
    """
    out = []
    for store in stores:
        path = Path(store)
        with Lineage(path) as lin:
            for r in lin.runs().itertuples():
                run = int(r.run)
                if r.generations_completed < 0:
                    continue
                run_set = lin.run_set(run)
                if run_set is None:
                    raise InputError(f"{path} run {run} is of {lin.problem(run).get('name', 'a problem')!r}, not the "
                                     f"biped; --part {part} reads the biped's final bests: give stores of the biped")
                out.append((path, run, lin.best(run), lin.rebuild(run), run_set))
    return out


def run_slips(stores: Sequence[str | Path], progress: Callable[[int], None] | None = None) -> list[RunSlip]:
    """Every run's final best of the stores, probed (the stores are only read)."""
    out = []
    for path, run, best, problem, run_set in biped_final_bests(stores, "slip"):
        biped, genome = problem, np.asarray(best.genome, dtype=float)
        if hasattr(problem, "embed") and hasattr(problem, "problem"):  # a subspace of the biped
            biped, genome = problem.problem, problem.embed(best.genome)
        evaluation, slip = foot_slip(biped, genome)
        walker = evaluation.gait is not None and evaluation.gait.is_walk(
            evaluation.steps, biped.config.max_steps, evaluation.fitness)
        out.append(RunSlip(_label(path, run_set), f"{path} run {run}", biped.config.engine, walker,
                           evaluation.fitness, slip))
        if progress is not None:
            progress(1)
    return out


def walker_counts(slips: Sequence[RunSlip], *, slip_speed: float = SLIP_SPEED,
                  slip_share: float = SLIP_SHARE) -> dict[str, tuple[int, int, int]]:
    """Per label: (runs, real walkers under the old rule, real walkers that also pass the slip rule)."""
    out: dict[str, tuple[int, int, int]] = {}
    for s in slips:
        runs, old, new = out.get(s.label, (0, 0, 0))
        out[s.label] = (runs + 1, old + s.walker, new + (s.walker and s.slip.passes(slip_speed, slip_share)))
    return out


def format_slip_bench(slips: Sequence[RunSlip]) -> str:
    """The loaded speeds by engine and group (walkers apart), the walkers' slip shares, and the counts."""
    lines = [f"Loaded foot-steps (ground force at least a tenth of the weight) of final bests: share whose contact "
             f"point moves faster than {', '.join(f'{v:g}' for v in SPEEDS)} ul/s, and speed percentiles (ul/s)", ""]
    head = ["engine", "final bests", "loaded foot-steps", *(f"> {v:g}" for v in SPEEDS), "p50", "p90", "p99"]
    rows = [head, ["---"] * len(head)]
    for engine in sorted({s.engine for s in slips}):
        for walkers in (True, False):
            group = [s for s in slips if s.engine == engine and s.walker == walkers]
            speeds = np.concatenate([np.asarray(s.slip.speeds) for s in group] or [np.zeros(0)])
            if not speeds.size:
                continue
            p50, p90, p99 = np.percentile(speeds, [50, 90, 99])
            rows.append([engine, f"{len(group)} {'real walkers' if walkers else 'others'}", str(speeds.size),
                         *(f"{np.mean(speeds > v):.3f}" for v in SPEEDS), f"{p50:.3f}", f"{p90:.3f}", f"{p99:.3f}"])
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    shares = sorted(s.slip.share() for s in slips if s.walker)
    lines += ["", f"Slip shares (> {SLIP_SPEED:g} ul/s) of the real walkers, sorted: "
              + (", ".join(f"{x:.3f}" for x in shares) if shares else "none"), ""]
    head = ["group", "runs", "real walkers (old rule)", f"and slip share <= {SLIP_SHARE:g}"]
    rows = [head, ["---"] * len(head)]
    rows += [[label, str(n), str(old), str(new)] for label, (n, old, new) in sorted(walker_counts(slips).items())]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(lines)
