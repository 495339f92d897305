"""Evaluating a genome from several imperceptibly different starts (``SimConfig.starts``).

The biped's gaits are chaotic: an imperceptibly leaned start can turn the best gait of a full run
into an early fall (measured: docs/physics.md, section lean_sensitivity). With one deterministic
start, as in the paper, selection among tens of thousands of evaluations favours lucky
trajectories (the winner's curse); with several starts, a genome scores what it reaches from most
of them.

The score is the *lower median* of the starts' distances, and the evaluation returned is that
start's own, so fitness, steps, halt, gait and trajectory always describe one real simulated
trajectory. With one start it is the paper's evaluation, bit for bit; with two it is the worse
of the two; with three, the middle one.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from landscape.biped.config import SimConfig
from landscape.biped.simulate import StartPose
from landscape.evaluation import Evaluation


def start_poses(config: SimConfig) -> list[StartPose | None]:
    """The starts of one evaluation: standing still (``None``), then leans ``+k``, ``-k`` times ``start_lean``.

    Args:
        config: Its ``starts`` and ``start_lean`` are used.

    Returns:
        ``config.starts`` starts; the first is the standard standing start.
    """
    poses: list[StartPose | None] = [None]
    k = 1
    while len(poses) < config.starts:
        for sign in (1.0, -1.0):
            if len(poses) < config.starts:
                poses.append(StartPose(lean=sign * k * config.start_lean))
        k += 1
    return poses


def lower_median(evaluations: Sequence[Evaluation]) -> Evaluation:
    """The evaluation of lower-median fitness (ties go to the earlier start).

    Raises:
        ValueError: On no evaluations.
    """
    if not evaluations:
        raise ValueError("lower_median needs at least one evaluation")
    order = sorted(range(len(evaluations)), key=lambda i: (evaluations[i].fitness, i))
    return evaluations[order[(len(evaluations) - 1) // 2]]


def evaluate_from_starts(
    config: SimConfig, run: Callable[[StartPose | None], Evaluation]
) -> Evaluation:
    """Runs ``run`` from each start of ``config`` and returns the lower-median evaluation.

    Args:
        config: Decides the starts.
        run: Evaluates the genome from one start (``None``: standing still).
    """
    return lower_median([run(pose) for pose in start_poses(config)])
