"""The simulator: one fresh world per evaluation, stepped under a controller.

Each evaluation resets the world (``resetSimulation``), re-applies every physics setting (which
``resetSimulation`` silently clears), and builds the ground and the body anew, so that it repeats
bit for bit across clients, processes and pools; reusing a world through ``restoreState`` or the
``reset*`` calls does not (stale contact points survive). Measured: docs/physics.md, section
fresh_world.

The stepping loop itself, sensing, halts and gait summary, is :mod:`landscape.biped.loop`, the
same for both engines; this builds each engine's world and gives the loop its calls.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from landscape.biped._pybullet import pb, silenced
from landscape.biped.body import BipedHandle, build_biped
from landscape.biped.config import SimConfig
from landscape.biped.kinematics import height_model
from landscape.biped.loop import Policy, WorldCalls, stepped
from landscape.biped.morphology import Morphology
from landscape.biped.start_pose import StartPose
from landscape.biped.units import UL_IN_M
from landscape.errors import InputError
from landscape.evaluation import Evaluation

if TYPE_CHECKING:
    from landscape.biped.mujoco_world import MujocoWorld


StepObserver = Callable[[int, BipedHandle], None]
"""Sees the world after each physics step of :meth:`Simulator.run` (step 0: the start), for
rendering (:mod:`landscape.biped.render`) and contact probes (:mod:`landscape.biped.slip`); it may
read the world but must not change it. Under the mujoco engine it is given the
:class:`~landscape.biped.mujoco_world.MujocoWorld` instead of the pybullet body."""


class Simulator:
    """A pybullet client that evaluates bodies under policies; one per process.

    Args:
        config: The physics and evaluation settings.
    """

    def __init__(self, config: SimConfig) -> None:
        self.config = config
        self._client: int | None = None
        self.step_function = pb.stepSimulation
        """What steps the world; ``landscape bench`` swaps in a timed wrapper."""
        self.mujoco_step_wrapper: Callable[[Callable[[], None]], Callable[[], None]] | None = None
        """Wraps a MuJoCo world's step when set (``landscape bench`` times it); ``None``, the bare step."""

    @property
    def client(self) -> int:
        """The pybullet client id, connected on first use."""
        if self._client is None:
            client = pb.connect(pb.DIRECT)
            # The software renderer, loaded into every DIRECT client, tessellates each sphere and
            # cylinder of a new body into a mesh that nothing here draws: 0.3 ms a shape, most of
            # building a world. Unloaded, the physics is the same to the bit (tests/landscape).
            pb.unloadPlugin(pb.loadPlugin("tinyRendererPlugin", physicsClientId=client), physicsClientId=client)
            self._client = client
        return self._client

    def close(self) -> None:
        """Disconnects the pybullet client."""
        if self._client is not None:
            pb.disconnect(self._client)
            self._client = None

    def __getstate__(self) -> dict[str, object]:
        return {"config": self.config, "_client": None, "step_function": pb.stepSimulation, "mujoco_step_wrapper": None}

    def build_world(
        self, morphology: Morphology, start: StartPose | None = None, *, fixed_base: bool = False
    ) -> tuple[int, BipedHandle]:
        """Resets the world and builds the ground and the body (its waist held in space if ``fixed_base``).

        Returns:
            The ground's body id and the biped.
        """
        c, cfg = self.client, self.config
        if cfg.engine != "pybullet":
            raise InputError(f"build_world and drive build pybullet worlds; the {cfg.engine} engine's world is "
                             "landscape.biped.mujoco_world.MujocoWorld")
        pb.resetSimulation(physicsClientId=c)
        pb.setGravity(0.0, 0.0, -cfg.gravity, physicsClientId=c)
        pb.setPhysicsEngineParameter(
            fixedTimeStep=cfg.time_step,
            numSolverIterations=cfg.solver_iterations,
            numSubSteps=0,
            deterministicOverlappingPairs=1,
            physicsClientId=c,
        )
        solver: dict[str, float] = {}
        if cfg.solver == "dantzig":
            solver["constraintSolverType"] = pb.CONSTRAINT_SOLVER_LCP_DANTZIG
        if cfg.solver_inner_iterations != 1:
            solver["numNonContactInnerIterations"] = cfg.solver_inner_iterations
        if cfg.solver_residual_threshold is not None:
            solver["solverResidualThreshold"] = cfg.solver_residual_threshold
        if cfg.global_cfm is not None:
            solver["globalCFM"] = cfg.global_cfm
        if solver:  # only what a config sets, so the default physics makes exactly the calls it always made
            with silenced(1):  # switching to the MLCP solver prints two lines on stdout, from C
                pb.setPhysicsEngineParameter(**solver, physicsClientId=c)
        plane = pb.createMultiBody(0.0, pb.createCollisionShape(pb.GEOM_PLANE, physicsClientId=c), physicsClientId=c)
        pb.changeDynamics(plane, -1, lateralFriction=cfg.friction, restitution=cfg.restitution, physicsClientId=c)
        if start is None:
            biped = build_biped(c, morphology, cfg, fixed_base=fixed_base)
        else:
            position, orientation = start.base_pose()
            biped = build_biped(c, morphology, cfg, base_position=position, base_orientation=orientation,
                                fixed_base=fixed_base)
            v = [x * UL_IN_M for x in start.velocity]
            pb.resetBaseVelocity(biped.body, linearVelocity=v, physicsClientId=c)
        return plane, biped

    def run(
        self,
        morphology: Morphology,
        policy: Policy,
        *,
        trajectory: bool = False,
        start: StartPose | None = None,
        max_steps: int | None = None,
        observer: StepObserver | None = None,
    ) -> Evaluation:
        """Evaluates a body under a policy until a halt or the last step.

        Args:
            morphology: The body.
            policy: What drives the servos.
            trajectory: Also return the centre of mass after every step.
            start: A start other than standing still.
            max_steps: Overrides ``config.max_steps``.
            observer: Called with the step number and the body at the start and after every
                physics step; it wraps the step function, so the loop is the same without it.

        Returns:
            The evaluation; fitness is the centre of mass's northern displacement in ul.
        """
        built = self._mujoco_loop if self.config.engine == "mujoco" else self._pybullet_loop
        world = built(morphology, start, observer)
        n_steps = self.config.max_steps if max_steps is None else max_steps
        return stepped(world, policy, height_model(morphology).heights, self.config, n_steps, trajectory=trajectory)

    def _pybullet_loop(self, morphology: Morphology, start: StartPose | None,
                       observer: StepObserver | None) -> WorldCalls:
        """The world built, and the loop's servos, step, reading and centre of mass as pybullet calls.

        The calls and their order are those the loop always made, so every stored evaluation replays.
        """
        c = self.client
        _, h = self.build_world(morphology, start)
        body, joints = h.body, list(h.joints)
        joint_states, base_pose = pb.getJointStates, pb.getBasePositionAndOrientation
        servos = self.servos(body, joints)
        start_com = self.centre_of_mass(h)
        step_function = self.step_function
        if observer is not None:
            observer(0, h)
            step_function = _observed(step_function, observer, h)
        first = [True]

        def step() -> None:
            step_function(c)

        def read() -> tuple[float, float, float, Any, Any]:
            (wx, wy, wz), q = base_pose(body, c)
            if first[0]:
                first[0] = False
                return wx, wy, wz, q, tuple(s[0] for s in joint_states(body, joints, c))
            (q0, _, _, _), (q1, _, _, _), (q2, _, _, _), (q3, _, _, _), (q4, _, _, _), (q5, _, _, _) = joint_states(
                body, joints, c)
            return wx, wy, wz, q, (q0, q1, q2, q3, q4, q5)

        return WorldCalls(servos, step, read, lambda: self.centre_of_mass(h), start_com)

    def _mujoco_loop(self, morphology: Morphology, start: StartPose | None,
                     observer: StepObserver | None) -> WorldCalls:
        """As :meth:`_pybullet_loop`, for a MuJoCo world; an observer sees the :class:`MujocoWorld`."""
        world = self.mujoco_world(morphology, start)
        step = world.stepper()
        if self.mujoco_step_wrapper is not None:
            step = self.mujoco_step_wrapper(step)
        if observer is not None:
            observer(0, world)  # type: ignore[arg-type]
            count, bare = itertools.count(1), step

            def step() -> None:
                bare()
                observer(next(count), world)  # type: ignore[arg-type]

        return WorldCalls(world.set_targets, step, world.read, world.centre_of_mass, world.centre_of_mass())

    def mujoco_world(self, morphology: Morphology, start: StartPose | None = None) -> MujocoWorld:
        """A fresh MuJoCo world of the body at the start (the mujoco engine's :meth:`build_world`).

        Its ``MjData`` is the one this process's previous world of the same model had, reset
        (``MujocoWorld``'s ``reuse``): the world lasts until the next one of the same body and start.
        """
        from landscape.biped.mujoco_world import world_at  # mujoco is an optional extra

        return world_at(morphology, self.config, start, reuse=True)

    def servos(self, body: int, joints: list[int]) -> Callable[[list[float]], None]:
        """What sets the six servo targets (radians) before a step, under ``servo_mode``.

        ``"position"``: pybullet's position motors, with ``servo_force``, ``position_gain`` and a
        velocity gain of 1. ``"torque"``: each joint gets ``servo_damping * (error /
        servo_time_constant - velocity)`` clipped at ``servo_force``, the velocity law of the
        position motor applied as an explicit torque that the solver does not iterate on.
        """
        cfg, c = self.config, self.client
        motors = pb.setJointMotorControlArray
        if cfg.servo_mode == "position":
            mode, forces, kp = pb.POSITION_CONTROL, [cfg.servo_force] * 6, [cfg.position_gain] * 6
            kd, zeros = [1.0] * 6, [0.0] * 6

            def position(targets: list[float]) -> None:
                motors(body, joints, mode, targets, zeros, forces, kp, kd, c)

            return position
        gain, rate, limit = cfg.servo_damping, 1.0 / cfg.servo_time_constant, cfg.servo_force
        joint_states, torque_mode = pb.getJointStates, pb.TORQUE_CONTROL

        def torque(targets: list[float]) -> None:
            torques = []
            for target, (q, dq, _, _) in zip(targets, joint_states(body, joints, c), strict=True):
                t = gain * ((target - q) * rate - dq)
                torques.append(limit if t > limit else -limit if t < -limit else t)
            motors(body, joints, torque_mode, forces=torques, physicsClientId=c)

        return torque

    def drive(
        self,
        morphology: Morphology,
        targets: Callable[[int], Sequence[float]],
        *,
        steps: int,
        start: StartPose | None = None,
        angles: Sequence[float] | None = None,
        held: bool = True,
    ) -> np.ndarray:
        """Drives the servos of a body along fixed targets, for servo tests.

        A held waist is the multibody's fixed base (not a constraint, so the solver sees only the
        servos, the joint limits and the contacts); everything else is as in :meth:`run`.

        Args:
            morphology: The body.
            targets: The six servo targets (radians) for a step number (1 to ``steps``).
            steps: Physics steps to take.
            start: Where the waist is held (``lift`` raises it, negative lowers it).
            angles: The joints' angles at the start (radians); straight legs by default.
            held: Hold the waist fixed in space; if not, the body stands free on the ground.

        Returns:
            The joint angles after each step, radians, shape ``(steps, 6)``.
        """
        if self.config.engine == "mujoco":
            return self._mujoco_drive(morphology, targets, steps=steps, start=start, angles=angles, held=held)
        c = self.client
        _, h = self.build_world(morphology, start, fixed_base=held)
        joints = list(h.joints)
        for j, a in zip(joints, [0.0] * 6 if angles is None else angles, strict=True):
            pb.resetJointState(h.body, j, a, 0.0, physicsClientId=c)
        servos = self.servos(h.body, joints)
        out = np.empty((steps, 6))
        for i in range(steps):
            servos(list(targets(i + 1)))
            self.step_function(c)
            out[i] = [s[0] for s in pb.getJointStates(h.body, joints, c)]
        return out

    def _mujoco_drive(self, morphology: Morphology, targets: Callable[[int], Sequence[float]], *, steps: int,
                      start: StartPose | None, angles: Sequence[float] | None, held: bool) -> np.ndarray:
        """:meth:`drive` in a MuJoCo world (the held waist welded in space, as pybullet's fixed base)."""
        from landscape.biped.mujoco_world import MujocoWorld

        position, orientation = (start if start is not None else StartPose()).base_pose()
        world = MujocoWorld(morphology, self.config, base_position=position, base_orientation=orientation,
                            fixed_base=held)
        world.set_angles([0.0] * 6 if angles is None else angles)
        out = np.empty((steps, 6))
        for i in range(steps):
            world.set_targets(list(targets(i + 1)))
            world.step()
            out[i] = world.joint_angles()
        return out

    def centre_of_mass(self, biped: BipedHandle) -> tuple[float, float, float]:
        """The whole body's centre of mass from pybullet's link states, m.

        Forward kinematics is recomputed: the link transforms pybullet caches during a step lag the
        base by one step.
        """
        c = self.client
        (bx, by, bz), _ = pb.getBasePositionAndOrientation(biped.body, c)
        states = pb.getLinkStates(biped.body, list(range(len(biped.masses) - 1)), 0, 1, c)
        m_base = biped.masses[0]
        x, y, z = m_base * bx, m_base * by, m_base * bz
        for m, s in zip(biped.masses[1:], states, strict=True):
            px, py, pz = s[0]
            x += m * px
            y += m * py
            z += m * pz
        inv = 1.0 / sum(biped.masses)
        return x * inv, y * inv, z * inv


def _observed(step: Callable[[int], None], observer: StepObserver, biped: BipedHandle) -> Callable[[int], None]:
    """The step function followed by ``observer`` with the number of the step just taken."""
    count = itertools.count(1)

    def observed_step(client: int) -> None:
        step(client)
        observer(next(count), biped)

    return observed_step
