"""One evaluation's stepping loop, the same for every engine: act, step, sense, summarise, halt.

One step, in order: the controller reads the sensors of the current state and sets the six
servo targets; the world steps; the new state is sensed once, and that one reading serves the
halt checks, the gait summary and the next controller update. An engine gives the loop five
things (:class:`WorldCalls`); everything else here is shared, so both engines sense, halt and
score alike, and the per-step Python is this one function's (docs/physics.md, engine_speed).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any, NamedTuple, Protocol

import numpy as np

from landscape.biped.config import SimConfig
from landscape.biped.units import UL_IN_M
from landscape.evaluation import Evaluation, GaitSummary, Halt


class Policy(Protocol):
    """Anything that drives the six servos: the paper's network, or a fixed pose."""

    def reset(self) -> None:
        """Called once before the first step."""

    def act(self, touch_left: float, touch_right: float, angles: Sequence[float]) -> list[float]:
        """Returns six desired joint angles (radians) from the sensors."""


class WorldCalls(NamedTuple):
    """What an engine's world gives the loop.

    Attributes:
        servos: Sets the six servo targets (radians); always called after a ``read`` of the
            same state.
        step: One time step.
        read: ``(x, y, z, (qx, qy, qz, qw), angles)``: the waist's centre (m), its orientation,
            the six joint angles.
        centre_of_mass: The whole body's, m.
        start_com: The centre of mass before the first step, m.
    """

    servos: Callable[[list[float]], None]
    step: Callable[[], None]
    read: Callable[[], tuple[float, float, float, Any, Any]]
    centre_of_mass: Callable[[], tuple[float, float, float]]
    start_com: tuple[float, float, float]


def stepped(world: WorldCalls, policy: Policy, heights: Callable[..., tuple[float, ...]], cfg: SimConfig,
            n_steps: int, *, trajectory: bool = False) -> Evaluation:
    """Steps a built world under a policy until a halt or ``n_steps``.

    Args:
        world: The engine's calls.
        policy: What drives the servos.
        heights: The body's :class:`~landscape.biped.kinematics.HeightModel` ``heights``.
        cfg: The halts' and sensors' settings.
        n_steps: The last step.
        trajectory: Also return the centre of mass after every step.

    Returns:
        The evaluation; fitness is the centre of mass's northern displacement in ul.
    """
    servos, step, read, com_of, start_com = world
    fk = heights
    limit = cfg.blowup_limit * UL_IN_M
    margin = cfg.upright_margin * UL_IN_M
    upright_z = cfg.upright_height * UL_IN_M
    touch_z = cfg.touch_tolerance * UL_IN_M
    literal = cfg.fall_rule == "literal"
    cos_twist = math.cos(math.radians(cfg.twist_limit_deg))
    twist_bound = max(cos_twist, 0.0)  # |horizontal forward| <= 1, so a cheap pre-test
    path = [start_com] if trajectory else None
    policy.reset()
    act = policy.act
    wx, wy, wz, q, angles = read()
    _, _, foot_l, foot_r, lowest = fk(wz, q, angles)
    down_l, down_r = foot_l < touch_z, foot_r < touch_z
    touch_l = 1.0 if down_l else -1.0
    touch_r = 1.0 if down_r else -1.0
    touchdowns_l = touchdowns_r = alternating = single = upright = 0
    last_touchdown = 0  # -1 left, +1 right, 0 none yet
    halt: Halt = "completed"
    steps = 0
    for steps in range(1, n_steps + 1):  # noqa: B007 (steps is read after the loop)
        servos(act(touch_l, touch_r, angles))
        step()
        wx, wy, wz, q, angles = read()
        knee_l, knee_r, foot_l, foot_r, com_z = fk(wz, q, angles)
        if path is not None:
            path.append(com_of())
        if com_z < lowest:
            lowest = com_z
        now_l = foot_l < touch_z
        now_r = foot_r < touch_z
        if now_l is not down_l or now_r is not down_r:
            if now_l and not down_l:
                touchdowns_l += 1
                alternating += last_touchdown == 1
                last_touchdown = -1
            if now_r and not down_r:
                touchdowns_r += 1
                alternating += last_touchdown == -1
                last_touchdown = 1
            down_l, down_r = now_l, now_r
            touch_l = 1.0 if now_l else -1.0
            touch_r = 1.0 if now_r else -1.0
        if now_l is not now_r:
            single += 1
        if wz >= upright_z:
            upright += 1
        # Halts: one fast test that every healthy step passes (NaN fails it too), then,
        # only when it fails, the halt by name, most severe first.
        qx, qy, qz, qw = q
        fy = 1.0 - 2.0 * (qx * qx + qz * qz)
        fallen = (wz < min(knee_l, knee_r)) if literal else (wz - 0.5 * (knee_l + knee_r) < margin)
        if (
            (now_l or now_r)
            and fy >= twist_bound
            and not fallen
            and -limit < wx < limit
            and -limit < wy < limit
            and -limit < wz < limit
            and com_z == com_z
        ):
            continue
        if not (-limit < wx < limit and -limit < wy < limit and -limit < wz < limit and com_z == com_z):
            halt = "blowup"
            break
        if fallen:
            halt = "fallen"
            break
        if fy < cos_twist * math.hypot(2.0 * (qx * qy - qw * qz), fy):
            halt = "twisted"
            break
        if not (now_l or now_r):
            halt = "feet_off_ground"
            break
    end = com_of()
    gait = GaitSummary(
        touchdowns_left=touchdowns_l,
        touchdowns_right=touchdowns_r,
        alternating_touchdowns=alternating,
        single_support_share=single / steps if steps else 0.0,
        steps_upright=upright,
        lowest_com_height=lowest / UL_IN_M,
    )
    fitness = (end[1] - start_com[1]) / UL_IN_M
    if not math.isfinite(fitness):
        fitness, halt = 0.0, "blowup"
    traj = None if path is None else np.asarray(path) / UL_IN_M
    return Evaluation(fitness=fitness, steps=steps, halt=halt, gait=gait, trajectory=traj)
