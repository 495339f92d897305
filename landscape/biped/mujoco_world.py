"""The biped in MuJoCo: the same body, joints, servos and ground as :mod:`landscape.biped.body`.

A second engine asks whether a conclusion about the landscape belongs to the biped or to its
simulator. The model (:mod:`landscape.biped.mujoco_model`) is written as MJCF from
:meth:`Morphology.parts` and :meth:`Morphology.segment_inertia` (so masses, centres and inertias
are the pybullet body's, exactly), with the waist on a free joint, each leg a chain of hinges at
the same frames and with the same axes and limits, and only one leg colliding with the other
(contact bits: ground 1, left leg 2, right leg 4).

The servo is Bullet's position motor in MuJoCo's terms (``SimConfig.mujoco_servo``, default
``"constraint"``): a heavy reference joint per servo, its velocity set each step to
``(target - angle) / servo_time_constant``, and friction loss of ``servo_force`` on a tendon
that joins it to the servo's joint. Friction loss is a bounded-force velocity constraint that
MuJoCo solves together with the contacts, as Bullet solves its motor (time constant two steps,
the stiffest MuJoCo keeps stable). ``"actuator"`` is the torque law of pybullet's
``servo_mode="torque"`` as a velocity actuator of gain ``servo_damping``; a stiffer actuator
kicked the feet off the ground, its force applied before the contact solve. Foot
friction: ``friction`` sliding and ``spinning_friction`` torsional (condim 4). The softness of
the contacts and joint limits, the friction cone, ``impratio``, noslip, the solver's iterations
and substeps are ``SimConfig``'s ``mujoco_*`` settings (docs/physics.md, section engine).

``mujoco`` is an optional extra (``pip install "landscape[mujoco]"``); without it,
``SimConfig(engine="mujoco")`` is refused in one line.
"""

from __future__ import annotations

import functools
import math
import operator
from collections.abc import Callable, Sequence

import numpy as np

from landscape.biped.config import SimConfig
from landscape.biped.morphology import Morphology
from landscape.biped.mujoco_model import compiled, mjcf, mujoco_module
from landscape.biped.start_pose import StartPose
from landscape.biped.units import UL_IN_M

__all__ = ["MujocoWorld", "mjcf", "mujoco_module", "tilt", "world_at"]


class MujocoWorld:
    """One evaluation's world: the model built for a body, stepped under servo targets.

    The model is compiled once per process for each body, settings and pose (:func:`compiled`)
    and shared by the worlds built from them; ``reuse`` also takes the model's kept ``MjData``,
    reset, instead of allocating one (0.45 ms, a third of a world's building), so a world built
    with it lasts only until the next such world of the same model: for a loop that runs one
    world at a time (:meth:`Simulator.run <landscape.biped.simulate.Simulator.run>`).

    Attributes:
        model, data: MuJoCo's ``MjModel`` (shared: read it, never change it) and ``MjData``.
    """

    def __init__(self, morphology: Morphology, config: SimConfig, *, base_position: Sequence[float],
                 base_orientation: Sequence[float], velocity: Sequence[float] = (0.0, 0.0, 0.0),
                 fixed_base: bool = False, servo: str | None = None, reuse: bool = False) -> None:
        mj = mujoco_module()
        self._mj = mj
        servo = servo if servo is not None else config.mujoco_servo
        self.config = config
        kept = compiled(morphology, config, base_position=base_position, base_orientation=base_orientation,
                        fixed_base=fixed_base, servo=servo)
        self.model = kept.model
        self._servo = servo
        self._ref = list(kept.refs)
        if not reuse:
            self.data = mj.MjData(self.model)
        elif kept.spare is None:
            self.data = kept.spare = mj.MjData(self.model)
        else:  # a reset MjData is a new one (mj_makeData ends in mj_resetData): 3 us, not 0.45 ms
            self.data = kept.spare
            mj.mj_resetData(self.model, self.data)
        self._q = list(kept.qpos)
        self._free = not fixed_base
        if self._free:
            self.data.qvel[0:3] = list(velocity)
        mj.mj_forward(self.model, self.data)
        self._rate = 1.0 / config.servo_time_constant
        self._waist = kept.waist
        self._substeps = config.mujoco_substeps
        # The loop's reads and writes, bound once: one copy of qpos a call instead of an indexing a joint
        # (a third of the loop's own time, profiled; the same floats, so the same bits).
        self._qpos = self.data.qpos
        where = self._ref if servo == "constraint" else list(range(6))
        out = self.data.qvel if servo == "constraint" else self.data.ctrl
        # the six servo outputs are consecutive dofs (or controls): a slice, written without fancy indexing
        self._out = out[where[0]:where[0] + 6] if where == list(range(where[0], where[0] + 6)) else None
        self._full_out, self._where = out, np.array(where, dtype=np.intp)
        self._angles = operator.itemgetter(*self._q)

    def base_pose(self) -> tuple[tuple[float, float, float], tuple[float, float, float, float]]:
        """The waist's centre (m) and orientation ``(x, y, z, w)``."""
        d = self.data
        if self._free:
            x, y, z, qw, qx, qy, qz = d.qpos[0:7].tolist()
        else:
            x, y, z = d.xpos[self._waist].tolist()
            qw, qx, qy, qz = d.xquat[self._waist].tolist()
        return (x, y, z), (qx, qy, qz, qw)

    def read(self) -> tuple[float, float, float, tuple[float, float, float, float], tuple[float, ...]]:
        """What the loop senses after a step: the waist's centre, its orientation, the joint angles."""
        if not self._free:
            (x, y, z), q = self.base_pose()
            return x, y, z, q, self.joint_angles()
        v = self._qpos.tolist()
        x, y, z, qw, qx, qy, qz = v[0:7]
        return x, y, z, (qx, qy, qz, qw), self._angles(v)

    def joint_angles(self) -> tuple[float, ...]:
        """The six joint angles, radians, in controller order."""
        q = self.data.qpos
        return tuple(float(q[i]) for i in self._q)

    def set_targets(self, targets: Sequence[float]) -> None:
        """Asks each servo for the velocity that closes its error with ``servo_time_constant``."""
        q0, q1, q2, q3, q4, q5 = self._angles(self._qpos.tolist())
        t0, t1, t2, t3, t4, t5 = targets
        rate = self._rate
        v = [(t0 - q0) * rate, (t1 - q1) * rate, (t2 - q2) * rate, (t3 - q3) * rate, (t4 - q4) * rate,
             (t5 - q5) * rate]
        if self._out is not None:
            self._out[:] = v
        else:
            self._full_out[self._where] = v

    def stepper(self) -> Callable[[], None]:
        """:meth:`step` as one bound call (the loop's), without the method's attribute reads."""
        return functools.partial(self._mj.mj_step, self.model, self.data, self._substeps)

    def step(self) -> None:
        """One time step of the loop (``mujoco_substeps`` MuJoCo steps)."""
        self._mj.mj_step(self.model, self.data, self._substeps)

    def set_angles(self, angles: Sequence[float]) -> None:
        """Puts the six joints at these angles, at rest (servo tests start from them)."""
        for i, a in zip(self._q, angles, strict=True):
            self.data.qpos[i] = a
        self._mj.mj_forward(self.model, self.data)

    def centre_of_mass(self) -> tuple[float, float, float]:
        """The whole body's centre of mass now, m (kinematics recomputed, as the step leaves it a step behind)."""
        self._mj.mj_kinematics(self.model, self.data)
        self._mj.mj_comPos(self.model, self.data)
        x, y, z = self.data.subtree_com[self._waist].tolist()
        return x, y, z


def tilt(q: Sequence[float]) -> float:
    """How far from upright a quaternion ``(x, y, z, w)`` turns the vertical, radians (for tests)."""
    qx, qy, _, _ = q
    return math.acos(max(-1.0, min(1.0, 1.0 - 2.0 * (qx * qx + qy * qy))))


def world_at(morphology: Morphology, config: SimConfig, start: StartPose | None, *,
             reuse: bool = False) -> MujocoWorld:
    """A MuJoCo world of the body at the start's pose (standing still by default).

    ``reuse``: the :class:`MujocoWorld` ``reuse`` flag (for a loop that runs one world at a time).
    """
    start = start if start is not None else StartPose()
    position, orientation = start.base_pose()
    return MujocoWorld(morphology, config, base_position=position, base_orientation=orientation,
                       velocity=[v * UL_IN_M for v in start.velocity], reuse=reuse)
