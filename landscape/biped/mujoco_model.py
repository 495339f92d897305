"""The biped as MuJoCo's model: its MJCF text, and the compiled models kept per process.

:func:`mjcf` writes the body (:meth:`Morphology.parts` and :meth:`Morphology.segment_inertia`,
so masses, centres and inertias are the pybullet body's, exactly), the ground, the servos and the
settings; :mod:`landscape.biped.mujoco_world` steps it. Compiling costs a third of a short
evaluation, so :func:`compiled` keeps the models of the bodies last asked for, and compiles a new
body from its layout's parsed spec rather than from new text (docs/physics.md, engine_speed).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from landscape.biped.body import JOINT_NAMES, JOINT_RANGES
from landscape.biped.config import MUJOCO_ABSENT, SimConfig
from landscape.biped.morphology import HIP_HEIGHT, Morphology, Part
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


def _geom_values(p: Part, origin: Sequence[float]) -> tuple[list[float], list[float]]:
    """A part's MJCF ``size`` (as many values as its shape takes) and ``pos`` in its link's frame, m."""
    pos = [(c - o) * UL_IN_M for c, o in zip(p.centre, origin, strict=True)]
    if p.shape == "sphere":
        return [p.size[0] * UL_IN_M], pos
    if p.shape == "box":
        return [0.5 * s * UL_IN_M for s in p.size], pos
    return [p.size[0] * UL_IN_M, 0.5 * p.size[1] * UL_IN_M], pos


def _inertial_values(morphology: Morphology, segment: str, origin: Sequence[float]) -> tuple[float, Any, Any]:
    """A link's mass (kg), centre of mass in its frame (m) and principal inertia (kg m^2)."""
    mass, com, moments = morphology.segment_inertia(segment, tuple(origin))
    return mass * UM_IN_KG, com * UL_IN_M, moments * UM_IN_KG * UL_IN_M**2


def link_frames() -> dict[str, tuple[float, float, float]]:
    """Each link's frame origin in the standing body (ul): the waist's centre, the hips, the knees, the ankles."""
    frames: dict[str, tuple[float, float, float]] = {"waist": (0.0, 0.0, HIP_HEIGHT)}
    for side, sx in (("left", -1.0), ("right", 1.0)):
        hip = (sx * 4.0, 0.0, HIP_HEIGHT)
        frames.update({f"{side}_hip": hip, f"{side}_thigh": hip, f"{side}_shank": (hip[0], 0.0, hip[2] - 8.0),
                       f"{side}_foot": (hip[0], 0.0, hip[2] - 16.0)})
    return frames


def _geom(p: Part, origin: Sequence[float], group: tuple[int, int], friction: str, soft: str) -> str:
    size, pos = _geom_values(p, origin)
    kind = {"sphere": "sphere", "box": "box", "cylinder": "cylinder"}[p.shape]
    extra = f' zaxis="{_ZAXIS[p.axis]}"' if p.shape == "cylinder" else ""
    return (f'<geom name="{p.name}" type="{kind}" size="{_f(size)}" pos="{_f(pos)}"{extra} contype="{group[0]}" '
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
        mass, com, moments = _inertial_values(morphology, segment, origin)
        return f'<inertial pos="{_f(com)}" mass="{mass!r}" diaginertia="{_f(moments)}"/>'

    origins = link_frames()
    waist_origin = origins["waist"]
    x, y, z, w = base_orientation
    body = [f'<body name="waist" pos="{_f(base_position)}" quat="{_f([w, x, y, z])}">',
            "" if fixed_base else '<freejoint name="root"/>', inertial("waist", waist_origin)]
    body += [_geom(p, waist_origin, (0, 1), friction, soft) for p in by_segment["waist"]]
    actuators = []
    for side in ("left", "right"):
        frames = {name: origins[f"{side}_{name}"] for name in ("hip", "thigh", "shank", "foot")}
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
_SPECS: dict[str, Any] = {}
_KEPT = 32


def compiled(morphology: Morphology, config: SimConfig, *, base_position: Sequence[float],
             base_orientation: Sequence[float], fixed_base: bool = False, servo: str = "constraint") -> Compiled:
    """The model of :func:`mjcf`'s text for these arguments, compiled once per process for the last 32 asked.

    The key is the ``repr`` of every argument the text is written from (each float exactly, ``-0.0``
    apart from ``0.0``), so equal keys are equal texts and a kept model is the one compiling anew
    would give (MuJoCo's compiler is deterministic). A new body of a layout seen before (the same
    settings, start and parts, other sizes) is written into that layout's parsed ``MjSpec`` and
    compiled from it, which skips writing and parsing the text; the compiler still derives
    everything (bounding boxes and volume trees, invweights, the statistics), so the model is,
    array by array, the text's (``tests/landscape/test_golden_mujoco.py``). Reshaping a compiled
    model instead would not be: those derived arrays have no call that recomputes them.
    """
    pose = ([float(v) for v in base_position], [float(v) for v in base_orientation], fixed_base, servo)
    key = repr((morphology, config, *pose))
    kept = _COMPILED.pop(key, None)
    if kept is None:
        if len(_COMPILED) >= _KEPT:
            del _COMPILED[next(iter(_COMPILED))]  # the least recently asked for
        layout = repr((config, *pose, [(p.name, p.segment, p.shape, p.axis) for p in morphology.parts()]))
        spec = _SPECS.get(layout)
        if spec is None:
            if len(_SPECS) >= _KEPT:
                del _SPECS[next(iter(_SPECS))]
            spec = _SPECS[layout] = mujoco_module().MjSpec.from_string(mjcf(
                morphology, config, base_position=base_position, base_orientation=base_orientation,
                fixed_base=fixed_base, servo=servo))
        else:
            _reshape(spec, morphology)
        model = spec.compile()
        refs = tuple(int(model.jnt_dofadr[model.joint(f"ref_{n}").id]) for n in JOINT_NAMES) \
            if servo == "constraint" else ()
        kept = Compiled(model, tuple(int(model.jnt_qposadr[model.joint(n).id]) for n in JOINT_NAMES), refs,
                        model.body("waist").id)
    _COMPILED[key] = kept  # now the most recent
    return kept


def _reshape(spec: Any, morphology: Morphology) -> None:
    """Writes a body's inertials and part sizes and places into a spec of its layout, the values :func:`mjcf` writes."""
    frames = link_frames()
    for segment, origin in frames.items():
        body = spec.body(segment)
        body.mass, body.ipos, body.inertia = _inertial_values(morphology, segment, origin)
    for p in morphology.parts():
        geom = spec.geom(p.name)
        size, geom.pos = _geom_values(p, frames[p.segment])
        geom.size = [*size, *geom.size[len(size):]]  # a sphere's and a cylinder's unused sizes stay the parser's
