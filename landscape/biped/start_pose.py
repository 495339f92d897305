"""Where the body starts, if not standing still on the ground (both engines read it)."""

from __future__ import annotations

from dataclasses import dataclass

from landscape.biped._pybullet import pb
from landscape.biped.morphology import HIP_HEIGHT
from landscape.biped.units import UL_IN_M


@dataclass(frozen=True)
class StartPose:
    """Where the body starts, if not standing still on the ground.

    Attributes:
        lean: Rotation of the whole straight-legged body about the lateral axis through the feet's
            ground contact, radians; positive leans north.
        yaw: Rotation about the vertical axis, radians; ``pi`` faces the body south.
        roll: Rotation of the whole body about the north axis through the ground under the
            waist, radians (``pi / 2`` lays it on its side, off the ground at first).
        lift: Extra height of the whole body, ul.
        velocity: Initial velocity of the waist, ul/s (east, north, up).
    """

    lean: float = 0.0
    yaw: float = 0.0
    roll: float = 0.0
    lift: float = 0.0
    velocity: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def base_pose(self) -> tuple[tuple[float, float, float], tuple[float, float, float, float]]:
        """The waist's position (m) and orientation for this start."""
        orn = pb.getQuaternionFromEuler((self.lean * -1.0, 0.0, 0.0))
        orn = pb.multiplyTransforms((0, 0, 0), pb.getQuaternionFromEuler((0.0, self.roll, self.yaw)), (0, 0, 0), orn)[1]
        waist = pb.rotateVector(orn, (0.0, 0.0, HIP_HEIGHT * UL_IN_M))
        return (waist[0], waist[1], waist[2] + self.lift * UL_IN_M), orn
