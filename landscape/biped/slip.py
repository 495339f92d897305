"""Whether a gait's loaded feet slide: the slip rule for real walkers, in both engines.

A real walker (:meth:`~landscape.evaluation.GaitSummary.is_walk`) lasts, stays upright, steps
alternately and goes north; a shuffle that skates its feet along the ground at the friction limit
passes that test too. The slip rule adds: the feet it stands on do not slide.

Defined per step of an evaluation, for each foot (its foot segment's parts against the ground):

- **loaded**: the ground's normal force on the foot is at least :data:`LOAD_SHARE` of the body's
  weight (a foot brushing the ground carries no stance);
- **sliding**: the horizontal speed of the foot's material point at its contact (the centre of
  its contact points weighted by their normal forces) exceeds :data:`SLIP_SPEED`. A rolling
  rocker foot moves its contact point along the ground while the material point under it stands
  still, so this is slip, not roll.

The slip share is sliding loaded foot-steps over loaded foot-steps; the rule passes a walker whose
share is at most :data:`SLIP_SHARE`. The thresholds and the distributions they come from:
docs/physics.md, section slip_rule. The probe reads the world after each step and changes nothing
(:func:`foot_slip` checks that the probed evaluation repeats the plain one to the bit).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from landscape.biped._pybullet import pb
from landscape.biped.simulate import Simulator
from landscape.biped.start_pose import StartPose
from landscape.biped.units import UL_IN_M, UM_IN_KG
from landscape.evaluation import Evaluation

LOAD_SHARE = 0.1
"""A foot is loaded when the ground pushes on it with at least this share of the body's weight."""

SLIP_SPEED = 1.0
"""ul/s: a loaded foot slides when its contact point moves faster than this over the ground."""

SLIP_SHARE = 0.2
"""The slip rule: a real walker slides on at most this share of its loaded foot-steps."""


@dataclass(frozen=True)
class FootSlip:
    """The loaded foot-steps of one evaluation and how fast their contact points moved.

    Attributes:
        speeds: Horizontal speed of the contact point of each loaded foot-step, ul/s, in step order
            (left foot before right within a step).
        loads: The ground's normal force on each, over the body's weight.
    """

    speeds: tuple[float, ...]
    loads: tuple[float, ...]

    @property
    def loaded(self) -> int:
        """Loaded foot-steps."""
        return len(self.speeds)

    def share(self, slip_speed: float = SLIP_SPEED) -> float:
        """Share of the loaded foot-steps that slide (NaN when no foot-step is loaded)."""
        if not self.speeds:
            return float("nan")
        return float(np.mean(np.asarray(self.speeds) > slip_speed))

    def passes(self, slip_speed: float = SLIP_SPEED, slip_share: float = SLIP_SHARE) -> bool:
        """The slip rule: some loaded foot-steps, and at most ``slip_share`` of them sliding."""
        return self.loaded > 0 and self.share(slip_speed) <= slip_share


class _Probe:
    """Collects the loaded foot-steps of one run (the simulator's observer)."""

    def __init__(self, sim: Simulator, weight: float) -> None:
        self.sim, self.weight = sim, weight
        self.speeds: list[float] = []
        self.loads: list[float] = []

    def _add(self, points: Sequence[tuple[float, tuple[float, float, float]]], velocity: Any) -> None:
        load = sum(f for f, _ in points)
        if load < LOAD_SHARE * self.weight:
            return
        centre = [sum(f * p[i] for f, p in points) / load for i in range(3)]
        vx, vy = velocity(centre)
        self.loads.append(load / self.weight)
        self.speeds.append(float(np.hypot(vx, vy)) / UL_IN_M)

    def pybullet(self, step: int, biped: Any) -> None:
        if step == 0:
            return
        c = self.sim.client
        for foot in biped.feet:
            points = [(p[9], p[6]) for p in pb.getContactPoints(bodyA=biped.body, linkIndexA=foot, physicsClientId=c)
                      if p[2] != biped.body and p[9] > 0]
            if not points:
                continue
            state = pb.getLinkState(biped.body, foot, computeLinkVelocity=1, computeForwardKinematics=1,
                                    physicsClientId=c)
            com, v, w = np.asarray(state[0]), np.asarray(state[6]), np.asarray(state[7])

            def velocity(p: Sequence[float], com: np.ndarray = com, v: np.ndarray = v, w: np.ndarray = w) -> Any:
                u = v + np.cross(w, np.asarray(p) - com)
                return u[0], u[1]

            self._add(points, velocity)

    def mujoco(self, step: int, world: Any) -> None:
        """Reads MuJoCo's data as its step leaves it: the contacts, forces and velocities the step solved."""
        if step == 0:
            return
        import mujoco

        m, d = world.model, world.data
        ground = m.geom("ground").id
        force, vel = np.zeros(6), np.zeros(6)
        for side in ("left", "right"):
            body = m.body(f"{side}_foot").id
            points = []
            for i in range(d.ncon):
                con = d.contact[i]
                g1, g2 = int(con.geom1), int(con.geom2)
                if ground not in (g1, g2) or m.geom_bodyid[g2 if g1 == ground else g1] != body:
                    continue
                mujoco.mj_contactForce(m, d, i, force)
                if force[0] > 0:
                    points.append((float(force[0]), tuple(float(x) for x in con.pos)))
            if not points:
                continue
            mujoco.mj_objectVelocity(m, d, mujoco.mjtObj.mjOBJ_BODY, body, vel, 0)
            com = np.array(d.xipos[body])
            w, v = vel[:3].copy(), vel[3:].copy()

            def velocity(p: Sequence[float], com: np.ndarray = com, v: np.ndarray = v, w: np.ndarray = w) -> Any:
                u = v + np.cross(w, np.asarray(p) - com)
                return u[0], u[1]

            self._add(points, velocity)


def foot_slip(problem: Any, genome: Any, *, start: StartPose | None = None) -> tuple[Evaluation, FootSlip]:
    """One evaluation of a biped genome with its loaded foot-steps, under the problem's engine.

    Args:
        problem: A biped problem (run sets 1-4, either engine).
        genome: Its genome.
        start: The start (standing still by default: the paper's single start).

    Raises:
        RuntimeError: If the probed evaluation does not repeat the plain one to the bit.
    """
    sim = problem.simulator
    body, policy = problem.morphology(genome), problem.controller(genome)
    weight = body.total_mass * UM_IN_KG * problem.config.gravity  # N
    probe = _Probe(sim, weight)
    observer = probe.mujoco if problem.config.engine == "mujoco" else probe.pybullet
    plain = sim.run(body, policy, start=start)
    probed = sim.run(body, policy, start=start, observer=observer)
    if (probed.fitness, probed.steps) != (plain.fitness, plain.steps):
        raise RuntimeError("reading the contacts changed the evaluation")
    return plain, FootSlip(tuple(probe.speeds), tuple(probe.loads))
