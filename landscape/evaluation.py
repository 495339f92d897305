"""What one evaluation of a genome returns."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

Halt = Literal["completed", "feet_off_ground", "fallen", "twisted", "blowup", "none"]

HALTS: tuple[str, ...] = ("completed", "feet_off_ground", "fallen", "twisted", "blowup", "none")
"""Why an evaluation stopped. ``completed``: it ran all its steps. ``feet_off_ground``: both feet
left the ground at once (the paper: "this discourages the evolution of running gaits").
``fallen``: the waist came down to the knees (see ``SimConfig.fall_rule``). ``twisted``: the
waist turned more than 90 degrees away from north. ``blowup``: the physics produced NaN or
runaway values. ``none``: a problem without a simulation (a synthetic function)."""


WALK_MIN_DISTANCE = 4.0
"""Northern displacement a real walker must make, ul: one foot length (the rocker's diameter).
Without it, bodies that step in place for every step pass. Measured: docs/physics.md, section
walk_min_distance."""


@dataclass(frozen=True)
class GaitSummary:
    """How the body moved: what fitness alone cannot tell (a walk from a lunge or a crawl).

    Attributes:
        touchdowns_left: Steps at which the left foot came into contact after being off.
        touchdowns_right: The same for the right foot.
        alternating_touchdowns: Touchdowns of one foot that follow a touchdown of the other.
        single_support_share: Share of steps with exactly one foot on the ground.
        steps_upright: Steps with the waist centre at least ``SimConfig.upright_height`` high.
        lowest_com_height: Lowest height of the centre of mass over the evaluation, ul.
    """

    touchdowns_left: int
    touchdowns_right: int
    alternating_touchdowns: int
    single_support_share: float
    steps_upright: int
    lowest_com_height: float

    def is_walk(
        self, steps: int, max_steps: int, distance: float, *, min_alternations: int = 4,
        min_distance: float = WALK_MIN_DISTANCE,
    ) -> bool:
        """A real walker: lasted every step, upright throughout, stepping alternately, going north.

        Args:
            steps: The evaluation's steps.
            max_steps: The steps it was allowed.
            distance: Its northern displacement, ul (a biped's fitness).
            min_alternations: Alternating touchdowns needed (4 is two full strides).
            min_distance: Northern displacement needed, ul; see :data:`WALK_MIN_DISTANCE`.
        """
        return (
            steps == max_steps
            and self.steps_upright == steps
            and self.alternating_touchdowns >= min_alternations
            and distance >= min_distance
        )


@dataclass(frozen=True)
class Evaluation:
    """The outcome of evaluating one genome.

    Attributes:
        fitness: Northern displacement of the centre of mass at the halt, ul (or the function's
            value, for a synthetic problem).
        steps: Physics steps taken.
        halt: Why it stopped; one of :data:`HALTS`.
        gait: The gait summary, or ``None`` for a problem without a body.
        trajectory: When asked for, the centre of mass at the start and after every step, an
            array of shape ``(steps + 1, 3)`` in ul (east, north, up); else ``None``.
    """

    fitness: float
    steps: int
    halt: Halt
    gait: GaitSummary | None = None
    trajectory: np.ndarray | None = None

    def to_dict(self) -> dict[str, Any]:
        """Fitness, steps, halt and gait as JSON-ready values (the trajectory is left out)."""
        out: dict[str, Any] = {"fitness": self.fitness, "steps": self.steps, "halt": self.halt}
        if self.gait is not None:
            out["gait"] = dict(self.gait.__dict__)
        return out
