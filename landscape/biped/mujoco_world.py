"""The biped in MuJoCo: the same body, joints, servos and ground as :mod:`landscape.biped.body`.

A second engine asks whether a conclusion about the landscape belongs to the biped or to its
simulator. The model is written as MJCF from :meth:`Morphology.parts` and
:meth:`Morphology.segment_inertia` (so masses, centres and inertias are the pybullet body's,
exactly), with the waist on a free joint, each leg a chain of hinges at the same frames and with
the same axes and limits, and only one leg colliding with the other (contact bits: ground 1,
left leg 2, right leg 4).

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
from dataclasses import dataclass
from typing import Any

import numpy as np

from landscape.biped.body import JOINT_NAMES, JOINT_RANGES
from landscape.biped.config import MUJOCO_ABSENT, SimConfig
from landscape.biped.morphology import HIP_HEIGHT, Morphology, Part
from landscape.biped.start_pose import StartPose
from landscape.biped.units import UL_IN_M, UM_IN_KG
from landscape.errors import InputError

_AXES = {"hip": "0 1 0", "thigh": "1 0 0", "shank": "1 0 0"}
_ZAXIS = {"x": "1 0 0", "y": "0 1 0", "z": "0 0 1"}


def mujoco_module():
    """``mujoco``, or a one-line refusal naming the extra to install."""
    try:
        import mujoco
    except ImportError:
        raise InputError(MUJOCO_ABSENT) from None
    return mujoco


def _f(values: Sequence[float]) -> str:
    return " ".join(repr(float(v)) for v in values)


def _contact(config: SimConfig) -> str:
    """Every contact's softness (also each joint limit's, as ``solreflimit``), or nothing at MuJoCo's defaults."""
    ref = (config.mujoco_contact_timeconst, config.mujoco_contact_dampratio)
    imp = (config.mujoco_contact_dmin, config.mujoco_contact_dmax, config.mujoco_contact_width)
    out = f' solref="{_f(ref)}"' if ref != (0.02, 1.0) else ""
    return out + (f' solimp="{_f(imp)}"' if imp != (0.9, 0.95, 0.001) else "")


def _option(config: SimConfig) -> str:
    """The ``<option>`` element: the step, gravity, and the solver settings that differ from MuJoCo's defaults."""
    step = config.time_step if config.mujoco_substeps == 1 else config.time_step / config.mujoco_substeps
    extra = "".join(f' {key}="{value}"' for key, value, default in (
        ("iterations", config.mujoco_iterations, 100), ("tolerance", repr(config.mujoco_tolerance), repr(1e-8)),
        ("impratio", repr(config.mujoco_impratio), repr(1.0)),
        ("noslip_iterations", config.mujoco_noslip_iterations, 0),
        ("cone", config.mujoco_cone, "pyramidal")) if value != default)
    return f'<option timestep="{step!r}" gravity="0 0 {-config.gravity!r}" integrator="implicitfast"{extra}/>'


def _geom(p: Part, origin: Sequence[float], group: tuple[int, int], friction: str, soft: str) -> str:
    pos = _f([(c - o) * UL_IN_M for c, o in zip(p.centre, origin, strict=True)])
    kind = {"sphere": "sphere", "box": "box", "cylinder": "cylinder"}[p.shape]
    if p.shape == "sphere":
        size = _f([p.size[0] * UL_IN_M])
        extra = ""
    elif p.shape == "box":
        size = _f([0.5 * s * UL_IN_M for s in p.size])
        extra = ""
    else:
        size = _f([p.size[0] * UL_IN_M, 0.5 * p.size[1] * UL_IN_M])
        extra = f' zaxis="{_ZAXIS[p.axis]}"'
    return (f'<geom name="{p.name}" type="{kind}" size="{size}" pos="{pos}"{extra} contype="{group[0]}" '
            f'conaffinity="{group[1]}" condim="4" friction="{friction}"{soft} mass="0"/>')


def mjcf(morphology: Morphology, config: SimConfig, *, base_position: Sequence[float],
         base_orientation: Sequence[float], fixed_base: bool = False, servo: str = "constraint") -> str:
    """The MJCF text of the ground and the biped standing with straight legs at the given waist pose.

    Args:
        morphology: The body.
        config: Time step, gravity, friction, servo force and self-collision.
        base_position: The waist's centre, m.
        base_orientation: The waist's orientation, ``(x, y, z, w)`` as pybullet writes it.
        fixed_base: Weld the waist in space (servo tests).
        servo: ``"actuator"`` (the torque law) or ``"constraint"`` (friction loss on a tendon
            between the joint and a heavy reference joint whose velocity is set each step: a
            velocity constraint of bounded force, solved with the contacts, as Bullet's motor).
    """
    by_segment: dict[str, list[Part]] = {}
    for p in morphology.parts():
        by_segment.setdefault(p.segment, []).append(p)
    friction = _f([config.friction, config.spinning_friction * UL_IN_M, 0.0])
    soft = _contact(config)
    limit = soft.replace("solref=", "solreflimit=").replace("solimp=", "solimplimit=")
    legs = {"left": (2, 1 | 4) if config.self_collision else (2, 1),
            "right": (4, 1 | 2) if config.self_collision else (4, 1)}

    def inertial(segment: str, origin: Sequence[float]) -> str:
        mass, com, moments = morphology.segment_inertia(segment, tuple(origin))
        return (f'<inertial pos="{_f(com * UL_IN_M)}" mass="{mass * UM_IN_KG!r}" '
                f'diaginertia="{_f(moments * UM_IN_KG * UL_IN_M**2)}"/>')

    waist_origin = (0.0, 0.0, HIP_HEIGHT)
    x, y, z, w = base_orientation
    body = [f'<body name="waist" pos="{_f(base_position)}" quat="{_f([w, x, y, z])}">',
            "" if fixed_base else '<freejoint name="root"/>', inertial("waist", waist_origin)]
    body += [_geom(p, waist_origin, (0, 1), friction, soft) for p in by_segment["waist"]]
    actuators = []
    for side, sx in (("left", -1.0), ("right", 1.0)):
        hip = (sx * 4.0, 0.0, HIP_HEIGHT)
        frames = {"hip": hip, "thigh": hip, "shank": (hip[0], 0.0, hip[2] - 8.0),
                  "foot": (hip[0], 0.0, hip[2] - 16.0)}
        parent = waist_origin
        opened = 0
        for link in ("hip", "thigh", "shank", "foot"):
            name, frame = f"{side}_{link}", frames[link]
            rel = [(a - b) * UL_IN_M for a, b in zip(frame, parent, strict=True)]
            body.append(f'<body name="{name}" pos="{_f(rel)}">')
            opened += 1
            if link != "foot":
                joint = JOINT_NAMES[("left", "right").index(side) * 3 + ("hip", "thigh", "shank").index(link)]
                low, high = JOINT_RANGES[JOINT_NAMES.index(joint)]
                body.append(f'<joint name="{joint}" type="hinge" axis="{_AXES[link]}" limited="true" '
                            f'range="{low!r} {high!r}"{limit}/>')
                if servo == "actuator":
                    actuators.append(f'<velocity name="{joint}" joint="{joint}" kv="{config.servo_damping!r}" '
                                     f'forcelimited="true" forcerange="{-config.servo_force!r} '
                                     f'{config.servo_force!r}"/>')
            body.append(inertial(name, frame))
            body += [_geom(p, frame, legs[side], friction, soft) for p in by_segment[name]]
            parent = frame
        body += ["</body>"] * opened
    body.append("</body>")
    references, tendons = [], []
    step = config.time_step if config.mujoco_substeps == 1 else config.time_step / config.mujoco_substeps
    if servo == "constraint":
        for k, joint in enumerate(JOINT_NAMES):
            references.append(f'<body name="ref_{joint}" pos="{k} 0 -1"><joint name="ref_{joint}" type="hinge" '
                              'axis="1 0 0" armature="1e9"/><inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/>'
                              "</body>")
            tendons.append(f'<fixed name="servo_{joint}" solreffriction="{2 * step!r} 1" '
                           f'frictionloss="{config.servo_force!r}">'
                           f'<joint joint="{joint}" coef="1"/><joint joint="ref_{joint}" coef="-1"/></fixed>')
    return "\n".join([
        '<mujoco model="biped">',
        '<compiler angle="radian" inertiafromgeom="false"/>',
        _option(config),
        "<worldbody>",
        f'<geom name="ground" type="plane" size="0 0 1" contype="1" conaffinity="0" condim="4" friction="{friction}"'
        f'{soft}/>',
        *body,
        *references,
        "</worldbody>",
        "<actuator>", *actuators, "</actuator>",
        "<tendon>", *tendons, "</tendon>",
        "</mujoco>",
    ])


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


@dataclass
class Compiled:
    """One compiled model and what the loop looks up in it, kept per process (:func:`compiled`).

    Attributes:
        model: The ``MjModel``; shared by every world of the same body, so never to be changed.
        qpos: The six joints' ``qpos`` addresses, controller order.
        refs: The reference joints' ``qvel`` addresses (the constraint servo), else empty.
        waist: The waist's body id.
        spare: The ``MjData`` that worlds built with ``reuse`` take in turn.
    """

    model: Any
    qpos: tuple[int, ...]
    refs: tuple[int, ...]
    waist: int
    spare: Any = None


_COMPILED: dict[str, Compiled] = {}
_KEPT = 8


def compiled(morphology: Morphology, config: SimConfig, *, base_position: Sequence[float],
             base_orientation: Sequence[float], fixed_base: bool = False, servo: str = "constraint") -> Compiled:
    """The model of :func:`mjcf`'s text for these arguments, compiled once per process for the last few asked.

    The key is the ``repr`` of every argument the text is written from (each float exactly, ``-0.0``
    apart from ``0.0``), so equal keys are equal texts and a kept model is the one compiling anew
    would give (MuJoCo's compiler is deterministic). A fixed-body run set compiles once per start;
    a new body still compiles: reshaping one model per body cannot be made exact, as the compiler
    derives the geoms' bounding boxes and the bodies' bounding-volume trees from the sizes
    (docs/physics.md, section engine_speed).
    """
    key = repr((morphology, config, [float(v) for v in base_position], [float(v) for v in base_orientation],
                fixed_base, servo))
    kept = _COMPILED.pop(key, None)
    if kept is None:
        if len(_COMPILED) >= _KEPT:
            del _COMPILED[next(iter(_COMPILED))]  # the least recently asked for
        model = mujoco_module().MjModel.from_xml_string(mjcf(
            morphology, config, base_position=base_position, base_orientation=base_orientation,
            fixed_base=fixed_base, servo=servo))
        refs = tuple(int(model.jnt_dofadr[model.joint(f"ref_{n}").id]) for n in JOINT_NAMES) \
            if servo == "constraint" else ()
        kept = Compiled(model, tuple(int(model.jnt_qposadr[model.joint(n).id]) for n in JOINT_NAMES), refs,
                        model.body("waist").id)
    _COMPILED[key] = kept  # now the most recent
    return kept
