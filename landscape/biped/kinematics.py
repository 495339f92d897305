"""Heights of the knees, the feet and the centre of mass, from the waist pose and joint angles.

The evaluation loop needs, every step, the knee heights (for the fall halt), the lowest point of
each foot (the touch sensors) and the height of the centre of mass (the gait summary). Asking
pybullet for every link's state costs more than the physics step's share allows, so they are
computed here by forward kinematics from what the loop reads anyway: the waist's pose and the six
joint angles. Only vertical components are needed, so each rotation matrix is reduced to its
bottom row. A test checks these heights against pybullet's own link states.

Chain of one leg (see :mod:`landscape.biped.body`): waist, hip roll about y, hip pitch about x, knee
about x, the foot fixed to the shank. With ``r`` the bottom row of the waist's rotation matrix:

* bottom row after roll ``phi``: ``a = (r0 cos phi - r2 sin phi, r1, r0 sin phi + r2 cos phi)``;
* after pitch ``theta``: ``t = (a0, a1 cos theta + a2 sin theta, -a1 sin theta + a2 cos theta)``;
* after the knee ``kappa``: the shank's ``s2 = -t1 sin kappa + t2 cos kappa``.

The hip centre sits at ``x = -+4`` ul in the waist frame, so its height is ``z_waist -+ 4 r0``;
the knee is 8 ul down the thigh's axis (``-8 t2``), the foot centre 8 ul down the shank's
(``-8 s2``). The foot is a cylinder of radius 2 and width 3 whose axis is the shank's x axis,
with vertical component ``a0``: its lowest point is ``2 sqrt(1 - a0^2) + 1.5 |a0|`` below its
centre.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

from landscape.biped.morphology import (
    FOOT_HEIGHT,
    FOOT_RADIUS,
    FOOT_WIDTH,
    HIP_HEIGHT,
    HIP_OFFSET,
    KNEE_HEIGHT,
    SEGMENT_LENGTH,
    Morphology,
)
from landscape.biped.units import UL_IN_M


class HeightModel:
    """Vertical forward kinematics of one body, in metres.

    Args:
        morphology: The body, for the segment masses and centres of mass.

    Attributes:
        heights: ``heights(wz, q, angles) -> (knee_left, knee_right, foot_left, foot_right,
            com)``. From the waist centre's height ``wz`` (m), the waist's orientation
            quaternion ``q = (x, y, z, w)`` and the six joint angles in controller order, the
            two knee centres, the lowest point of each foot and the centre of mass, all in metres
            above the ground. A closure over the body's constants: the loop calls it every step.
    """

    heights: Callable[[float, tuple[float, float, float, float], Sequence[float]], tuple[float, ...]]

    def __init__(self, morphology: Morphology) -> None:
        def seg(name: str, origin_z: float) -> tuple[float, float]:
            mass, com, _ = morphology.segment_inertia(name, (0.0, 0.0, origin_z))
            return float(mass), float(-com[2] * UL_IN_M)

        self.m_waist, _ = seg("waist", HIP_HEIGHT)
        self.m_hip, _ = seg("left_hip", HIP_HEIGHT)
        self.m_thigh, self.d_thigh = seg("left_thigh", HIP_HEIGHT)
        self.m_shank, self.d_shank = seg("left_shank", KNEE_HEIGHT)
        self.m_foot, _ = seg("left_foot", FOOT_HEIGHT)
        self.mass = self.m_waist + 2 * (self.m_hip + self.m_thigh + self.m_shank + self.m_foot)
        self.heights = _heights(self)


_MODELS: dict[str, HeightModel] = {}
_KEPT = 64


def height_model(morphology: Morphology) -> HeightModel:
    """The :class:`HeightModel` of a body, kept per process for the bodies last asked for.

    Every evaluation of a fixed-body run set, and of a control-gene neighbour, asks for the same
    body; its five segment inertias cost more than a hundred loop steps' kinematics. The key is
    the body's ``repr`` (every field's float written exactly, ``-0.0`` apart from ``0.0``), so a
    kept model is the one a fresh one would be, to the bit.
    """
    key = repr(morphology)
    model = _MODELS.get(key)
    if model is None:
        if len(_MODELS) >= _KEPT:
            del _MODELS[next(iter(_MODELS))]  # the oldest first
        model = _MODELS[key] = HeightModel(morphology)
    return model


def _heights(model: HeightModel) -> Callable[..., tuple[float, ...]]:
    """The per-step kinematics as a closure over ``model``'s constants (see the module doc)."""
    m_waist, m_hip, m_thigh, m_shank, m_foot = model.m_waist, model.m_hip, model.m_thigh, model.m_shank, model.m_foot
    d_thigh, d_shank = model.d_thigh, model.d_shank
    inv_mass = 1.0 / model.mass
    hip_x = HIP_OFFSET * UL_IN_M
    seg = SEGMENT_LENGTH * UL_IN_M
    foot_r = FOOT_RADIUS * UL_IN_M
    foot_b = 0.5 * FOOT_WIDTH * UL_IN_M
    cos, sin, sqrt = math.cos, math.sin, math.sqrt

    def heights(
        wz: float, q: tuple[float, float, float, float], angles: Sequence[float]
    ) -> tuple[float, float, float, float, float]:
        qx, qy, qz, qw = q
        r0 = 2.0 * (qx * qz - qw * qy)
        r1 = 2.0 * (qy * qz + qw * qx)
        r2 = 1.0 - 2.0 * (qx * qx + qy * qy)
        roll_l, pitch_l, knee_l, roll_r, pitch_r, knee_r = angles
        hip = hip_x * r0

        cr, sr = cos(roll_l), sin(roll_l)
        a0_l = r0 * cr - r2 * sr
        a2 = r0 * sr + r2 * cr
        cp, sp = cos(pitch_l), sin(pitch_l)
        t1 = r1 * cp + a2 * sp
        t2_l = a2 * cp - r1 * sp
        s2_l = t2_l * cos(knee_l) - t1 * sin(knee_l)
        hip_l = wz - hip
        kz_l = hip_l - seg * t2_l
        fz_l = kz_l - seg * s2_l

        cr, sr = cos(roll_r), sin(roll_r)
        a0_r = r0 * cr - r2 * sr
        a2 = r0 * sr + r2 * cr
        cp, sp = cos(pitch_r), sin(pitch_r)
        t1 = r1 * cp + a2 * sp
        t2_r = a2 * cp - r1 * sp
        s2_r = t2_r * cos(knee_r) - t1 * sin(knee_r)
        hip_r = wz + hip
        kz_r = hip_r - seg * t2_r
        fz_r = kz_r - seg * s2_r

        com = (
            m_waist * wz
            + m_hip * (hip_l + hip_r)
            + m_thigh * (hip_l + hip_r - d_thigh * (t2_l + t2_r))
            + m_shank * (kz_l + kz_r - d_shank * (s2_l + s2_r))
            + m_foot * (fz_l + fz_r)
        ) * inv_mass
        foot_l = fz_l - foot_r * sqrt(abs(1.0 - a0_l * a0_l)) - foot_b * abs(a0_l)
        foot_rr = fz_r - foot_r * sqrt(abs(1.0 - a0_r * a0_r)) - foot_b * abs(a0_r)
        return kz_l, kz_r, foot_l, foot_rr, com

    return heights
