"""The body of the biped (the paper's Table 1), and what a researcher asks of it.

Coordinates are those of the standing body: ``x`` points east (the body's right), ``y`` north (the
direction of travel), ``z`` up, with the origin on the ground under the waist's centre. All
lengths are in ``ul`` and masses in ``um`` (see :mod:`landscape.biped.units`).

Standing, the foot centres are 2 ul above the ground, the knee centres 10, the hip centres 18,
and the top of the hip spheres 19: the body is 19 ul tall. The hip sockets sit at the waist's
ends, 4 ul either side of its centre. Leg and waist segments have constant density, so a
segment's mass scales with its radius squared: 0.25 um at r = 0.5 ul, i.e. ``r**2`` um.

With blocks (the agent of Fig. 1b), five boxes of 0.512/5 um each are added: a pair on the lower
legs, a pair on the upper legs, and one on the waist, each centred on its segment's axis. The
block pairs slide along their segment: their centres sit ``lower_position`` / ``upper_position``
ul above the segment's lower end (the foot centre, the knee centre). Block sizes follow Table 1:
lower and waist blocks are ``length`` ul along north and ``width`` ul laterally and vertically
(``w = h``); upper blocks are ``width`` ul along north and laterally (``l = w``) and ``length`` ul
tall. Blocks never change mass; their sizes change only the inertia.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
from typing import Literal

import numpy as np

from landscape.fixed_order import numpy_sum, weighted_sum

RADIUS_RANGE: tuple[float, float] = (0.2, 0.8)
BLOCK_WIDTH_RANGE: tuple[float, float] = (0.2, 3.0)
BLOCK_LENGTH_RANGE: tuple[float, float] = (0.4, 3.6)
BLOCK_POSITION_RANGE: tuple[float, float] = (0.8, 7.2)

SPHERE_RADIUS = 1.0
SPHERE_MASS = 1.0
FOOT_RADIUS = 2.0
FOOT_WIDTH = 3.0
FOOT_MASS = 1.0
SEGMENT_LENGTH = 8.0
WAIST_WIDTH = 8.0
BLOCKS_TOTAL_MASS = 0.512
FOOT_HEIGHT = 2.0
KNEE_HEIGHT = FOOT_HEIGHT + SEGMENT_LENGTH
HIP_HEIGHT = KNEE_HEIGHT + SEGMENT_LENGTH
BODY_HEIGHT = HIP_HEIGHT + SPHERE_RADIUS
HIP_OFFSET = WAIST_WIDTH / 2

SEGMENTS: tuple[str, ...] = (
    "waist",
    "left_hip",
    "left_thigh",
    "left_shank",
    "left_foot",
    "right_hip",
    "right_thigh",
    "right_shank",
    "right_foot",
)
"""The rigid bodies of the biped, one pybullet link each (the waist is the base)."""

Shape = Literal["sphere", "cylinder", "box"]
Axis = Literal["x", "y", "z"]


@dataclass(frozen=True)
class Part:
    """One primitive solid of the body.

    Attributes:
        name: Readable name, e.g. ``"left_knee"``.
        segment: The rigid body (one of :data:`SEGMENTS`) it is fixed to.
        shape: ``"sphere"``, ``"cylinder"`` or ``"box"``.
        size: ``(r,)`` for a sphere, ``(r, length)`` for a cylinder, full extents ``(x, y, z)``
            for a box, in ul.
        axis: The cylinder's axis (ignored for spheres and boxes).
        mass: In um.
        centre: Its centre in the standing pose, in ul.
    """

    name: str
    segment: str
    shape: Shape
    size: tuple[float, ...]
    axis: Axis
    mass: float
    centre: tuple[float, float, float]

    def inertia(self) -> np.ndarray:
        """The principal moments (about x, y, z) through the part's own centre, in um ul^2."""
        m = self.mass
        if self.shape == "sphere":
            (r,) = self.size
            return np.full(3, 0.4 * m * r * r)
        if self.shape == "box":
            a, b, c = self.size
            return m / 12.0 * np.array([b * b + c * c, a * a + c * c, a * a + b * b])
        r, length = self.size
        along, across = 0.5 * m * r * r, m * (3.0 * r * r + length * length) / 12.0
        return np.array([along if ax == self.axis else across for ax in "xyz"])


@dataclass(frozen=True)
class Blocks:
    """The five mass blocks of Fig. 1b; defaults are the midpoints of Table 1's ranges."""

    lower_block_width: float = 1.6
    upper_block_width: float = 1.6
    waist_block_width: float = 1.6
    lower_block_length: float = 2.0
    upper_block_length: float = 2.0
    waist_block_length: float = 2.0
    lower_block_position: float = 4.0
    upper_block_position: float = 4.0
    total_mass: float = BLOCKS_TOTAL_MASS


@dataclass(frozen=True)
class Morphology:
    """A biped body: the three segment radii and, optionally, the five blocks.

    Attributes:
        lower_leg_radius: In ul, in :data:`RADIUS_RANGE`.
        upper_leg_radius: In ul, in :data:`RADIUS_RANGE`.
        waist_radius: In ul, in :data:`RADIUS_RANGE`.
        blocks: The mass blocks, or ``None`` for the agent without them (Fig. 1a).
    """

    lower_leg_radius: float = 0.5
    upper_leg_radius: float = 0.5
    waist_radius: float = 0.5
    blocks: Blocks | None = None

    @classmethod
    def from_parameters(cls, values: dict[str, float], *, blocks: bool) -> Morphology:
        """Builds a body from named parameter values, defaults for the rest.

        Args:
            values: Parameter name to value; names are the field names of :class:`Morphology`
                and :class:`Blocks`.
            blocks: Whether the body carries the five blocks.

        Raises:
            ValueError: On a name that is not a body parameter.
        """
        own = {f.name for f in fields(cls)} - {"blocks"}
        block_names = {f.name for f in fields(Blocks)} - {"total_mass"}
        unknown = set(values) - own - (block_names if blocks else set())
        if unknown:
            raise ValueError(f"unknown body parameters {sorted(unknown)}")
        body = cls(**{k: v for k, v in values.items() if k in own})
        if blocks:
            body = replace(body, blocks=Blocks(**{k: v for k, v in values.items() if k in block_names}))
        return body

    def parts(self) -> tuple[Part, ...]:
        """Every primitive solid of the body, in the standing pose."""
        parts = [
            Part("waist", "waist", "cylinder", (self.waist_radius, WAIST_WIDTH), "x",
                 self.waist_radius**2, (0.0, 0.0, HIP_HEIGHT)),
        ]
        b = self.blocks
        if b is not None:
            m = b.total_mass / 5
            parts.append(Part("waist_block", "waist", "box",
                              (b.waist_block_width, b.waist_block_length, b.waist_block_width), "x", m,
                              (0.0, 0.0, HIP_HEIGHT)))
        for side, sx in (("left", -1.0), ("right", 1.0)):
            x = sx * HIP_OFFSET
            parts += [
                Part(f"{side}_hip_socket", f"{side}_hip", "sphere", (SPHERE_RADIUS,), "x", SPHERE_MASS,
                     (x, 0.0, HIP_HEIGHT)),
                Part(f"{side}_upper_leg", f"{side}_thigh", "cylinder",
                     (self.upper_leg_radius, SEGMENT_LENGTH), "z", self.upper_leg_radius**2,
                     (x, 0.0, KNEE_HEIGHT + SEGMENT_LENGTH / 2)),
                Part(f"{side}_knee", f"{side}_thigh", "sphere", (SPHERE_RADIUS,), "x", SPHERE_MASS,
                     (x, 0.0, KNEE_HEIGHT)),
                Part(f"{side}_lower_leg", f"{side}_shank", "cylinder",
                     (self.lower_leg_radius, SEGMENT_LENGTH), "z", self.lower_leg_radius**2,
                     (x, 0.0, FOOT_HEIGHT + SEGMENT_LENGTH / 2)),
                Part(f"{side}_foot", f"{side}_foot", "cylinder", (FOOT_RADIUS, FOOT_WIDTH), "x", FOOT_MASS,
                     (x, 0.0, FOOT_HEIGHT)),
            ]
            if b is not None:
                m = b.total_mass / 5
                parts += [
                    Part(f"{side}_upper_block", f"{side}_thigh", "box",
                         (b.upper_block_width, b.upper_block_width, b.upper_block_length), "x", m,
                         (x, 0.0, KNEE_HEIGHT + b.upper_block_position)),
                    Part(f"{side}_lower_block", f"{side}_shank", "box",
                         (b.lower_block_width, b.lower_block_length, b.lower_block_width), "x", m,
                         (x, 0.0, FOOT_HEIGHT + b.lower_block_position)),
                ]
        return tuple(parts)

    @property
    def total_mass(self) -> float:
        """Mass of the whole body, in um."""
        return float(sum(p.mass for p in self.parts()))

    @property
    def centre_of_mass(self) -> np.ndarray:
        """Centre of mass of the standing body, in ul."""
        parts = self.parts()
        masses = [p.mass for p in parts]
        return np.array(weighted_sum(masses, [p.centre for p in parts])) / numpy_sum(masses)

    @property
    def height(self) -> float:
        """Height of the standing body, in ul (the top of the hip spheres)."""
        return BODY_HEIGHT

    @property
    def com_height_ratio(self) -> float:
        """Vertical centre of mass relative to body height: the paper's 0.49 to 0.59."""
        return float(self.centre_of_mass[2] / self.height)

    def segment_inertia(self, segment: str, origin: tuple[float, float, float]) -> tuple[float, np.ndarray, np.ndarray]:
        """Mass, centre of mass and principal inertia of one rigid body.

        Every part of a segment lies on a line parallel to an axis through the segment's centre
        of mass, and every part's principal axes are the world axes, so the segment's inertia
        tensor is diagonal in the world axes; this returns its diagonal.

        Args:
            segment: One of :data:`SEGMENTS`.
            origin: The point the centre of mass is given relative to (the link frame), in ul.

        Returns:
            ``(mass, com, inertia)``: um; ul relative to ``origin``; um ul^2 about the centre of
            mass.
        """
        parts = [p for p in self.parts() if p.segment == segment]
        if not parts:
            raise ValueError(f"unknown segment {segment!r}; expected one of {SEGMENTS}")
        masses = [p.mass for p in parts]
        centres = np.array([p.centre for p in parts])
        mass = numpy_sum(masses)
        com = np.array(weighted_sum(masses, [p.centre for p in parts])) / mass
        inertia = np.zeros(3)
        for p, c in zip(parts, centres, strict=True):
            d = c - com
            shift = np.array([d[1] ** 2 + d[2] ** 2, d[0] ** 2 + d[2] ** 2, d[0] ** 2 + d[1] ** 2])
            inertia += p.inertia() + p.mass * shift
        return mass, com - np.asarray(origin, dtype=float), inertia
