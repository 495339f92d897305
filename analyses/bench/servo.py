"""Servo tests: the six servos of a body held by its waist, driven along fixed targets.

A walker's fitness is chaotic, so two physics settings can disagree on a genome for no fault of
either; what a solver setting must get right, and what can be checked exactly, is how the servos
move. Each drive holds the waist fixed in space (a fixed base, not a constraint, so the solver sees
only the servos, the joint limits and the contacts) and records the six joint angles after each
step:

- ``step``: feet clear of the ground, every joint commanded at once to a joint limit (legs apart,
  so they cannot meet): rise, overshoot past the stop, and the error left at the end.
- ``sine``: feet clear, every joint following a 1.5 Hz sinusoid over 80 % of its range, the legs
  in antiphase: tracking of a moving target, the load a gait puts on the solver.
- ``stall``: waist 1 ul below standing and knees bent, feet just above the ground; the legs are
  commanded straight, which the ground forbids, so each servo stalls at full force against it.
- ``push``: feet clear, every joint commanded half its range beyond a stop: the servo at full
  force against the joint limit, which must hold.
- ``kick`` (free): the body stands free on the ground and the left leg swings forward (hip pitch
  to its stop, knee half folded) while the right leg stands; the body tips and falls, so the
  servos, the contacts and the free waist all load the solver at once.
- ``walk`` (free): the body stands free and every joint follows the ``sine`` drive: the load of
  a gait, with the legs on the ground.

The held drives isolate the servos and hardly tell settings apart (with the waist fixed, 20 PGS
iterations already follow the reference within a tenth of a degree); the free ones are where
a solver that stops short shows. Every drive runs for the first 200 steps of an evaluation (0.83 s at 1/240 s).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from landscape.biped.body import JOINT_RANGES
from landscape.biped.config import SimConfig
from landscape.biped.morphology import Morphology
from landscape.biped.simulate import Simulator, StartPose

DRIVE_STEPS = 200
"""Steps of every drive: the first 200 steps of an evaluation."""

_LOW = np.array([r[0] for r in JOINT_RANGES])
_HIGH = np.array([r[1] for r in JOINT_RANGES])
_MID = 0.5 * (_LOW + _HIGH)
_HALF = 0.5 * (_HIGH - _LOW)
# Each leg toward its own side: the left leg (roll +, pitch +) west and north, the right east and south.
_STEP_TARGETS = np.array([_HIGH[0], _HIGH[1], _LOW[2], _LOW[3], _LOW[4], _LOW[5]])
_PUSH_TARGETS = _STEP_TARGETS + np.sign(_STEP_TARGETS - _MID) * _HALF
_CROUCH = math.radians(25.0)  # 16 cos(25 deg) = 14.5 ul: the feet 0.5 ul above the ground, the waist 1 ul low


@dataclass(frozen=True)
class Drive:
    """One fixed drive of the six servos.

    Attributes:
        name: ``step``, ``sine``, ``stall``, ``push``, ``kick`` or ``walk``.
        held: Whether the waist is held fixed in space (else the body stands free on the ground).
        lift: Height of the held waist above standing, ul.
        angles: The joints' angles at the start, radians.
        targets: The six targets (radians) of a step number.
    """

    name: str
    held: bool
    lift: float
    angles: tuple[float, ...]
    targets: Callable[[int, float], Sequence[float]]


def _sine(step: int, time_step: float) -> Sequence[float]:
    phase = 2.0 * math.pi * 1.5 * step * time_step
    shift = np.array([0.0, 0.0, 0.5, math.pi, math.pi, math.pi + 0.5])
    return _MID + 0.8 * _HALF * np.sin(phase + shift)


_SINE_START = tuple(_MID + 0.8 * _HALF * np.sin([0.0, 0.0, 0.5, math.pi, math.pi, math.pi + 0.5]))
_KICK = (0.0, _HIGH[1], 0.5 * _LOW[2], 0.0, 0.0, 0.0)

DRIVES: tuple[Drive, ...] = (
    Drive("step", True, 3.0, (0.0,) * 6, lambda step, dt: _STEP_TARGETS),
    Drive("sine", True, 3.0, _SINE_START, _sine),
    Drive("stall", True, -1.0, (0.0, _CROUCH, -2 * _CROUCH, 0.0, _CROUCH, -2 * _CROUCH), lambda step, dt: (0.0,) * 6),
    Drive("push", True, 3.0, (0.0,) * 6, lambda step, dt: _PUSH_TARGETS),
    Drive("kick", False, 0.0, (0.0,) * 6, lambda step, dt: _KICK),
    Drive("walk", False, 0.0, (0.0,) * 6, _sine),
)
"""The six drives, in the order the bench reports them."""


def run_drive(config: SimConfig, drive: Drive, morphology: Morphology | None = None) -> np.ndarray:
    """The joint angles after each of the drive's :data:`DRIVE_STEPS` steps, radians, shape (200, 6).

    Args:
        config: The physics (``max_steps`` and the evaluation's halts do not apply).
        drive: What to drive.
        morphology: The body; run set 1's (the range midpoints, no blocks) by default.
    """
    sim = Simulator(config)
    try:
        return sim.drive(morphology or Morphology(), lambda step: drive.targets(step, config.time_step),
                         steps=DRIVE_STEPS, start=StartPose(lift=drive.lift), angles=drive.angles,
                         held=drive.held)
    finally:
        sim.close()


@dataclass(frozen=True)
class Tracking:
    """How one setting's servos followed one drive, in degrees (the worst of the six joints).

    Attributes:
        drive: The drive's name.
        deviation: Largest |angle - reference angle| over the 200 steps.
        steady_error: |angle - target| averaged over the last 25 steps (for ``stall`` and
            ``push``, how far the stall or the stop holds the joint from its target).
        overshoot: For ``step``, the largest travel past the target, away from where the joint
            started (the targets are the stops, so also how far past a stop it went); ``None``
            for the other drives, whose targets move or cannot be reached.
        limit_excess: Largest excursion beyond a joint's range.
    """

    drive: str
    deviation: float
    steady_error: float
    overshoot: float | None
    limit_excess: float


def tracking(drive: Drive, angles: np.ndarray, reference: np.ndarray, time_step: float) -> Tracking:
    """Scores a drive's angles against its targets and the reference's angles."""
    targets = np.array([drive.targets(i + 1, time_step) for i in range(len(angles))], dtype=float)
    start = np.asarray(drive.angles)
    direction = np.sign(targets[-1] - start)
    past = (angles - targets) * direction  # > 0: beyond the target, coming from the start
    excess = np.maximum(angles - _HIGH, _LOW - angles)
    return Tracking(
        drive=drive.name,
        deviation=float(np.degrees(np.max(np.abs(angles - reference)))),
        steady_error=float(np.degrees(np.max(np.abs(angles[-25:] - targets[-25:]).mean(axis=0)))),
        overshoot=float(np.degrees(max(0.0, float(np.max(past))))) if drive.name == "step" else None,
        limit_excess=float(np.degrees(max(0.0, float(np.max(excess))))),
    )
