import math

import numpy as np
import pybullet as pb
import pytest

from landscape.biped.body import JOINT_RANGES
from landscape.biped.config import SimConfig
from landscape.biped.kinematics import HeightModel
from landscape.biped.morphology import Blocks, Morphology
from landscape.biped.simulate import Simulator, StartPose
from landscape.biped.units import UL_IN_M


@pytest.mark.parametrize("sign", [1.0, -1.0])
@pytest.mark.parametrize("lift", [0.0, 200.0])
def test_joint_limits_hold_under_targets_beyond_range(sign, lift):
    """Servo targets of +-3 rad, far beyond every range: the joints stop at their limits.

    Standing on the ground (``lift`` 0) and in free fall (``lift`` 200 ul, no contacts). (A body
    pinned to the world by an extra constraint is not a fair case: that constraint fights the
    limits inside the solver.)
    """
    cfg = SimConfig()
    sim = Simulator(cfg)
    _, h = sim.build_world(Morphology(), StartPose(lift=lift))
    c = sim.client
    beyond = [sign * 3.0] * 6
    angles = []
    for _ in range(300):
        pb.setJointMotorControlArray(h.body, list(h.joints), pb.POSITION_CONTROL, beyond, [0.0] * 6,
                                     [cfg.servo_force] * 6, [cfg.position_gain] * 6, [1.0] * 6, c)
        pb.stepSimulation(c)
        angles.append([s[0] for s in pb.getJointStates(h.body, list(h.joints), c)])
    angles = np.array(angles)
    lo, hi = np.array(JOINT_RANGES).T
    tol = 0.02  # radians: Bullet's limit is soft; a 60 N m servo pushing 2.5 rad past it sinks 0.014 in
    assert np.all(angles >= lo - tol) and np.all(angles <= hi + tol)
    if lift > 0:  # in free fall nothing resists: every joint reaches the limit it is driven to
        pushed = hi if sign > 0 else lo
        assert np.abs(angles - pushed).min(axis=0) == pytest.approx(np.zeros(6), abs=0.02)


def test_controller_targets_never_leave_the_ranges():
    """Through the evaluation loop, a saturated network only ever commands in-range targets."""
    seen = []

    class Spy:
        def __init__(self, inner):
            self.inner = inner

        def reset(self):
            self.inner.reset()

        def act(self, tl, tr, angles):
            out = self.inner.act(tl, tr, angles)
            seen.append(out)
            return out

    from landscape.biped.controller import Controller

    sim = Simulator(SimConfig(max_steps=200))
    sim.run(Morphology(), Spy(Controller(np.full(60, 40.0), JOINT_RANGES)))
    lo, hi = np.array(JOINT_RANGES).T
    seen = np.array(seen)
    assert len(seen) > 0 and np.all(seen >= lo) and np.all(seen <= hi)


@pytest.mark.parametrize("blocks", [None, Blocks(lower_block_position=1.0, upper_block_width=3.0)])
def test_link_masses_and_kinematics_match_pybullet(blocks):
    """Masses in the world equal the morphology's; our heights equal pybullet's link states."""
    body = Morphology(0.3, 0.7, 0.6, blocks=blocks)
    sim = Simulator(SimConfig())
    _, h = sim.build_world(body, StartPose(lean=0.3, yaw=0.4, roll=0.2, lift=25.0))
    c = sim.client
    assert sum(h.masses) == pytest.approx(body.total_mass)
    fk = HeightModel(body).heights
    rng = np.random.default_rng(5)
    for _ in range(20):
        for j, (lo, hi) in zip(h.joints, JOINT_RANGES, strict=True):
            pb.resetJointState(h.body, j, rng.uniform(lo, hi), physicsClientId=c)
        q = pb.getQuaternionFromEuler(rng.uniform(-1, 1, 3).tolist())
        pb.resetBasePositionAndOrientation(h.body, [0.1, 0.2, 0.9], q, physicsClientId=c)
        pb.stepSimulation(c)  # refresh link transforms
        (_, _, wz), q = pb.getBasePositionAndOrientation(h.body, c)
        angles = [s[0] for s in pb.getJointStates(h.body, list(h.joints), c)]
        knee_l, knee_r, foot_l, foot_r, com = fk(wz, q, angles)
        # pybullet reports link frames in single precision: agreement to 1e-6 m
        states = pb.getLinkStates(h.body, list(range(8)), 0, 1, c)
        assert knee_l == pytest.approx(states[h.shanks[0]][4][2], abs=1e-6)
        assert knee_r == pytest.approx(states[h.shanks[1]][4][2], abs=1e-6)
        assert com == pytest.approx(sim.centre_of_mass(h)[2], abs=1e-6)
        for foot, got in zip(h.feet, (foot_l, foot_r), strict=True):
            assert got == pytest.approx(_lowest_rim_point(states[foot]), abs=1e-5)


def _lowest_rim_point(state):
    """Lowest point of a foot cylinder (r 2 ul, width 3 ul, axis the link's x), by sampling its rims."""
    centre = np.array(state[4])
    rot = np.array(pb.getMatrixFromQuaternion(state[5])).reshape(3, 3)
    axis, u, v = rot[:, 0], rot[:, 1], rot[:, 2]
    phi = np.linspace(0, 2 * np.pi, 20001)
    ring = 2.0 * UL_IN_M * (np.outer(np.cos(phi), u) + np.outer(np.sin(phi), v))
    rims = np.vstack([centre + 1.5 * UL_IN_M * axis + ring, centre - 1.5 * UL_IN_M * axis + ring])
    return rims[:, 2].min()


def test_self_collision_keeps_the_feet_apart():
    """Hip roll drives the feet inwards; with self-collision they stop against each other."""
    inward = [-math.pi / 10, 0.0, 0.0, math.pi / 10, 0.0, 0.0]
    gaps = {}
    for on in (True, False):
        sim = Simulator(SimConfig(self_collision=on))
        _, h = sim.build_world(Morphology())
        c = sim.client
        pb.createConstraint(h.body, -1, -1, -1, pb.JOINT_FIXED, [0, 0, 0], [0, 0, 0], [0, 0, 1.2],
                            physicsClientId=c)
        for _ in range(400):
            pb.setJointMotorControlArray(h.body, list(h.joints), pb.POSITION_CONTROL, inward, [0.0] * 6,
                                         [20.0] * 6, [0.02] * 6, [1.0] * 6, c)
            pb.stepSimulation(c)
        left = pb.getAABB(h.body, h.feet[0], physicsClientId=c)
        right = pb.getAABB(h.body, h.feet[1], physicsClientId=c)
        gaps[on] = right[0][0] - left[1][0]
    assert gaps[True] > -0.005  # touching, not overlapping (within the collision margins)
    assert gaps[False] < -0.02  # without it the feet pass into each other


def test_spinning_friction_reaches_every_link_and_resists_twist():
    """The setting is a length in ul on every link, and a spinning body standing on one foot slows."""
    spins = {}
    for spin in (0.0, 0.75):
        sim = Simulator(SimConfig(spinning_friction=spin))
        _, h = sim.build_world(Morphology())
        c = sim.client
        for link in range(-1, len(h.masses) - 1):
            assert pb.getDynamicsInfo(h.body, link, physicsClientId=c)[7] == pytest.approx(spin * UL_IN_M)
        # The right foot is held up, so the body turns on the left foot's contact alone.
        pb.resetJointState(h.body, h.joints[5], -1.2, physicsClientId=c)
        pb.resetBaseVelocity(h.body, [0, 0, 0], [0, 0, 2.0], physicsClientId=c)
        for _ in range(120):
            pb.setJointMotorControlArray(h.body, list(h.joints), pb.POSITION_CONTROL, [0, 0, 0, 0, 0, -1.2],
                                         [0.0] * 6, [20.0] * 6, [0.02] * 6, [1.0] * 6, c)
            pb.stepSimulation(c)
        spins[spin] = abs(pb.getBaseVelocity(h.body, physicsClientId=c)[1][2])
    assert spins[0.75] < 0.5 * spins[0.0]  # measured: 0.19 against 0.89 rad/s
