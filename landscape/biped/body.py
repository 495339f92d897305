"""The biped as a pybullet multibody, built from a :class:`~landscape.biped.morphology.Morphology`.

The waist is the base. Each leg is a chain of four links::

    waist --hip roll (about y)--> hip socket --hip pitch (about x)--> thigh
          --knee (about x)--> shank --fixed--> foot

Each joint sits at its link's frame origin. A link's collision shape is the compound of its
parts (the knee sphere belongs to the thigh; the blocks to their segment), and its mass, centre
of mass and inertia are computed exactly from the parts (:meth:`Morphology.segment_inertia`)
rather than left to Bullet, which would approximate a compound by its bounding box.

Joint ranges follow SPEC (Table 1 over the text): hip roll +-pi/10 (frontal plane), hip pitch
+-pi/7 (sagittal plane), knee -pi/2 to 0. Signs: positive hip pitch swings the foot north,
negative knee angle folds the foot back (south), positive hip roll swings the foot west (-x).
With ``SimConfig.self_collision`` (the default) one leg collides with the other, so the feet
and shanks cannot pass through each other; no other pair of the body's links collides.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from landscape.biped._pybullet import pb
from landscape.biped.config import SimConfig
from landscape.biped.morphology import HIP_HEIGHT, Morphology, Part
from landscape.biped.units import UL_IN_M, UM_IN_KG

HIP_ROLL_RANGE = (-math.pi / 10, math.pi / 10)
HIP_PITCH_RANGE = (-math.pi / 7, math.pi / 7)
KNEE_RANGE = (-math.pi / 2, 0.0)

JOINT_NAMES: tuple[str, ...] = (
    "left_hip_roll",
    "left_hip_pitch",
    "left_knee",
    "right_hip_roll",
    "right_hip_pitch",
    "right_knee",
)
"""The six actuated joints in controller order (sensors P1-P6, motors M1-M6)."""

JOINT_RANGES: tuple[tuple[float, float], ...] = (HIP_ROLL_RANGE, HIP_PITCH_RANGE, KNEE_RANGE) * 2

_LINKS = ("hip", "thigh", "shank", "foot")
_AXES = {"hip": (0, 1, 0), "thigh": (1, 0, 0), "shank": (1, 0, 0), "foot": (0, 0, 0)}
_TO_X = pb.getQuaternionFromEuler((0.0, math.pi / 2, 0.0))
_TO_Y = pb.getQuaternionFromEuler((math.pi / 2, 0.0, 0.0))


@dataclass(frozen=True)
class BipedHandle:
    """What the evaluation loop needs to know about a built biped.

    Attributes:
        body: The pybullet body id.
        joints: Link indices of the six actuated joints, in :data:`JOINT_NAMES` order.
        feet: Link indices of the left and right foot.
        shanks: Link indices of the left and right shank (their frames sit at the knees).
        masses: Mass of the base then of each link, kg, for the centre of mass.
    """

    body: int
    joints: tuple[int, ...]
    feet: tuple[int, int]
    shanks: tuple[int, int]
    masses: tuple[float, ...]


def _shape(client: int, parts: list[Part], origin: np.ndarray) -> int:
    """A compound collision shape of ``parts`` in the frame of a link whose origin is ``origin``."""
    types, radii, half, lengths, pos, orn = [], [], [], [], [], []
    for p in parts:
        pos.append(list((np.asarray(p.centre) - origin) * UL_IN_M))
        if p.shape == "sphere":
            types.append(pb.GEOM_SPHERE)
            radii.append(p.size[0] * UL_IN_M)
            half.append([0.0, 0.0, 0.0])
            lengths.append(0.0)
            orn.append([0.0, 0.0, 0.0, 1.0])
        elif p.shape == "box":
            types.append(pb.GEOM_BOX)
            radii.append(0.0)
            half.append([0.5 * s * UL_IN_M for s in p.size])
            lengths.append(0.0)
            orn.append([0.0, 0.0, 0.0, 1.0])
        else:
            types.append(pb.GEOM_CYLINDER)
            radii.append(p.size[0] * UL_IN_M)
            half.append([0.0, 0.0, 0.0])
            lengths.append(p.size[1] * UL_IN_M)
            orn.append(list({"x": _TO_X, "y": _TO_Y, "z": (0.0, 0.0, 0.0, 1.0)}[p.axis]))
    return pb.createCollisionShapeArray(
        shapeTypes=types,
        radii=radii,
        halfExtents=half,
        lengths=lengths,
        collisionFramePositions=pos,
        collisionFrameOrientations=orn,
        physicsClientId=client,
    )


def build_biped(
    client: int,
    morphology: Morphology,
    config: SimConfig,
    *,
    base_position: tuple[float, float, float] | None = None,
    base_orientation: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0),
    fixed_base: bool = False,
) -> BipedHandle:
    """Adds the biped, standing with straight legs, to a pybullet world.

    Args:
        client: The pybullet physics client.
        morphology: The body to build.
        config: Friction and restitution of its surfaces.
        base_position: The waist's frame in metres; by default standing on the ground.
        base_orientation: The waist's orientation quaternion.
        fixed_base: Hold the waist fixed in space (a massless, hence immovable, base), for servo
            tests; the handle still reports the waist's real mass.

    Returns:
        The handle the evaluation loop uses.
    """
    parts = morphology.parts()
    by_segment: dict[str, list[Part]] = {}
    for p in parts:
        by_segment.setdefault(p.segment, []).append(p)

    waist_origin = np.array([0.0, 0.0, HIP_HEIGHT])
    origins: dict[str, np.ndarray] = {"waist": waist_origin}
    names, parents, positions, axes, types = [], [], [], [], []
    for side, sx in (("left", -1.0), ("right", 1.0)):
        hip = waist_origin + np.array([sx * 4.0, 0.0, 0.0])
        chain = {"hip": hip, "thigh": hip, "shank": hip - [0, 0, 8.0], "foot": hip - [0, 0, 16.0]}
        parent = "waist"
        for link in _LINKS:
            name = f"{side}_{link}"
            origins[name] = chain[link]
            names.append(name)
            parents.append(0 if parent == "waist" else names.index(parent) + 1)
            positions.append(list((chain[link] - origins[parent]) * UL_IN_M))
            axes.append(_AXES[link])
            types.append(pb.JOINT_FIXED if link == "foot" else pb.JOINT_REVOLUTE)
            parent = name

    inertia: dict[str, tuple[float, list[float], list[float]]] = {}
    for name in ["waist", *names]:
        mass, com, moments = morphology.segment_inertia(name, tuple(origins[name]))
        inertia[name] = (mass * UM_IN_KG, list(com * UL_IN_M), list(moments * UM_IN_KG * UL_IN_M**2))

    shapes = {name: _shape(client, by_segment[name], origins[name]) for name in ["waist", *names]}
    if base_position is None:
        base_position = tuple(waist_origin * UL_IN_M)
    body = pb.createMultiBody(
        baseMass=0.0 if fixed_base else inertia["waist"][0],
        baseCollisionShapeIndex=shapes["waist"],
        baseInertialFramePosition=inertia["waist"][1],
        basePosition=base_position,
        baseOrientation=base_orientation,
        linkMasses=[inertia[n][0] for n in names],
        linkCollisionShapeIndices=[shapes[n] for n in names],
        linkVisualShapeIndices=[-1] * len(names),
        linkPositions=positions,
        linkOrientations=[[0.0, 0.0, 0.0, 1.0]] * len(names),
        linkInertialFramePositions=[inertia[n][1] for n in names],
        linkInertialFrameOrientations=[[0.0, 0.0, 0.0, 1.0]] * len(names),
        linkParentIndices=parents,
        linkJointTypes=types,
        linkJointAxis=axes,
        flags=pb.URDF_USE_SELF_COLLISION if config.self_collision else 0,
        physicsClientId=client,
    )
    for link, name in enumerate(["waist", *names], start=-1):
        if fixed_base and link == -1:
            pb.changeDynamics(body, link, lateralFriction=config.friction, restitution=config.restitution,
                              physicsClientId=client)
            continue
        pb.changeDynamics(
            body,
            link,
            localInertiaDiagonal=inertia[name][2],
            lateralFriction=config.friction,
            spinningFriction=config.spinning_friction * UL_IN_M,
            restitution=config.restitution,
            physicsClientId=client,
        )
    if config.self_collision:
        # Only one leg against the other collides: the waist overlaps the hip sockets and the
        # thighs' tops by construction, and the links of one leg cannot reach each other within
        # the joint ranges, so those pairs are switched off rather than left to lock the legs.
        ids = {name: i for i, name in enumerate(names)}
        for a in ["waist", *names]:
            for b in names:
                la, lb = ids.get(a, -1), ids[b]
                if la < lb and not (a.startswith("left") and b.startswith("right")):
                    pb.setCollisionFilterPair(body, body, la, lb, 0, physicsClientId=client)
    joints = tuple(names.index(f"{side}_{link}") for side in ("left", "right") for link in ("hip", "thigh", "shank"))
    for j, (low, high) in zip(joints, JOINT_RANGES, strict=True):
        pb.changeDynamics(body, j, jointLowerLimit=low, jointUpperLimit=high, physicsClientId=client)
    pb.setJointMotorControlArray(
        body, list(joints), pb.VELOCITY_CONTROL, forces=[0.0] * len(joints), physicsClientId=client
    )
    return BipedHandle(
        body=body,
        joints=joints,
        feet=(names.index("left_foot"), names.index("right_foot")),
        shanks=(names.index("left_shank"), names.index("right_shank")),
        masses=tuple(inertia[n][0] for n in ["waist", *names]),
    )
