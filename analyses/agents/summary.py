"""The paper's four agents at a glance: what each body is, and what its genomes do.

For each run set of Table 2: the genome layout, the midpoint body's mass and vertical centre of
mass, the fall-only baseline, the all-zero genome, and a sample of random genomes summarised by
their fitness, halts and gaits. This is the first thing to look at on a new machine or after a
change to the physics: random genomes should mostly fall (fitness up to about the baseline),
and no random genome should walk.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from landscape.biped.baseline import fall_baseline
from landscape.biped.config import SimConfig
from landscape.biped.problem import RUN_SETS, make_problem
from landscape.evaluation import Evaluation
from landscape.seeds import children


@dataclass(frozen=True)
class AgentSummary:
    """One run set's agent and a sample of its landscape.

    Attributes:
        run_set: 1 to 4.
        morphology: ``"fixed"`` or ``"variable"``.
        blocks: Whether the body carries the mass blocks.
        genome_length: Loci in the genome.
        morphology_loci: Indices of the body loci.
        mass: Midpoint body's mass, um.
        com_height_ratio: Midpoint body's vertical centre of mass over its height.
        fall_baseline: Fitness of the straight-legged fall, ul.
        zero_genome: Fitness of the all-zero genome, ul.
        samples: Random genomes evaluated.
        best: Best random fitness, ul.
        median: Median random fitness, ul.
        halts: How many random genomes ended by each halt.
        walkers: Random genomes that walked (see ``GaitSummary.is_walk``).
        mean_steps: Mean steps of the random genomes.
    """

    run_set: int
    morphology: str
    blocks: bool
    genome_length: int
    morphology_loci: list[int]
    mass: float
    com_height_ratio: float
    fall_baseline: float
    zero_genome: float
    samples: int
    best: float
    median: float
    halts: dict[str, int]
    walkers: int
    mean_steps: float

    def to_dict(self) -> dict[str, Any]:
        """The fields as a JSON-ready dict."""
        return asdict(self)


def summarize_agents(
    *,
    samples: int = 20,
    seed: int = 0,
    config: SimConfig | None = None,
    run_sets: tuple[int, ...] = (1, 2, 3, 4),
    progress: Callable[[int], None] | None = None,
) -> list[AgentSummary]:
    """Evaluates the baseline, the zero genome and ``samples`` random genomes per run set.

    Args:
        samples: Random genomes per run set (at least 1).
        seed: Seed of the random genomes (each run set draws its own stream from it).
        config: Physics settings; the defaults if ``None``.
        run_sets: Which run sets.
        progress: Called with 1 after each evaluation.
    """
    if samples < 1:
        raise ValueError(f"samples is {samples}; expected at least 1")
    out = []
    seeds = children(seed, len(run_sets))
    for number, ss in zip(run_sets, seeds, strict=True):
        problem = make_problem(number, config)
        rng = np.random.default_rng(ss)
        body = problem.morphology(problem.layout.midpoint())
        base = fall_baseline(problem)
        zero = problem.evaluate(problem.layout.midpoint())
        evals: list[Evaluation] = []
        for _ in range(samples):
            evals.append(problem.evaluate(problem.layout.random(rng)))
            if progress is not None:
                progress(1)
        fitness = np.array([e.fitness for e in evals])
        max_steps = problem.config.max_steps
        spec = RUN_SETS[number]
        out.append(
            AgentSummary(
                run_set=number,
                morphology=spec.morphology,
                blocks=spec.blocks,
                genome_length=len(problem.layout),
                morphology_loci=[int(i) for i in problem.layout.morphology_loci],
                mass=body.total_mass,
                com_height_ratio=body.com_height_ratio,
                fall_baseline=base.fitness,
                zero_genome=zero.fitness,
                samples=samples,
                best=float(fitness.max()),
                median=float(np.median(fitness)),
                halts=dict(Counter(e.halt for e in evals)),
                walkers=sum(e.gait is not None and e.gait.is_walk(e.steps, max_steps, e.fitness) for e in evals),
                mean_steps=float(np.mean([e.steps for e in evals])),
            )
        )
    return out


def format_agents(rows: list[AgentSummary]) -> str:
    """A plain-text table of :func:`summarize_agents`."""
    lines = [
        "set  body      blocks  genes  mass   com/h  fall   zero   best   median  walkers  steps  halts",
    ]
    for r in rows:
        halts = ", ".join(f"{k} {v}" for k, v in sorted(r.halts.items()))
        lines.append(
            f"{r.run_set:<4} {r.morphology:<9} {'yes' if r.blocks else 'no':<7} {r.genome_length:<6} "
            f"{r.mass:<6.3f} {r.com_height_ratio:<6.3f} {r.fall_baseline:<6.2f} {r.zero_genome:<6.2f} "
            f"{r.best:<6.2f} {r.median:<7.2f} {r.walkers}/{r.samples:<6} {r.mean_steps:<6.0f} {halts}"
        )
    lines.append("fitness in ul (northern displacement of the centre of mass); fall = straight-legged fall")
    return "\n".join(lines)
