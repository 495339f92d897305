"""Baselines that fitness alone cannot be told apart from: how far a body gets by falling.

Random genomes score nearly all their distance by falling forward, and evolved dives go as far as
the paper's walkers (15-23 ul). A study must therefore report the fall-only baseline beside its
fitnesses, and the gait summary beside both. Measured: docs/physics.md, section fall_baseline.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from landscape.biped.problem import BipedProblem
from landscape.biped.simulate import StartPose
from landscape.evaluation import Evaluation


class HoldPose:
    """A policy that holds fixed servo targets, whatever the sensors say.

    Args:
        targets: Six desired joint angles in radians (controller joint order).
    """

    def __init__(self, targets: Sequence[float]) -> None:
        if len(targets) != 6:
            raise ValueError(f"HoldPose needs 6 joint targets; got {len(targets)}")
        self.targets = [float(t) for t in targets]

    def reset(self) -> None:
        """Nothing to reset."""

    def act(self, touch_left: float, touch_right: float, angles: Sequence[float]) -> list[float]:
        """The fixed targets."""
        return self.targets


def fall_baseline(problem: BipedProblem, *, lean_deg: float = 1.0, trajectory: bool = False) -> Evaluation:
    """The straight-legged fall: the midpoint body, legs held straight, tipped north.

    The body starts leaning ``lean_deg`` north about its feet's ground contact, with every servo
    holding the straight standing pose (all joint angles 0), and falls. Its fitness is what a
    genome gets for doing nothing but fall forward stiffly.

    Args:
        problem: The run set's problem (its config and body type are used; the body is the
            midpoint body).
        lean_deg: The initial lean, degrees north.
        trajectory: Also return the centre of mass path.
    """
    body = problem.morphology(problem.layout.midpoint())
    return problem.simulator.run(
        body, HoldPose([0.0] * 6), trajectory=trajectory, start=StartPose(lean=math.radians(lean_deg))
    )
