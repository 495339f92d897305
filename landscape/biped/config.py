"""Physics and evaluation settings of the biped, with the reason for each value.

Evolved genomes do not transfer between time steps or solver settings, so fix a :class:`SimConfig`
for a study and store it with every result (``SimConfig.to_dict``). Measured: docs/physics.md,
section genome_transfer.
"""

from __future__ import annotations

import importlib.util
import math
import sys
from dataclasses import asdict, dataclass, fields
from typing import Any, Literal

from landscape.errors import InputError

FallRule = Literal["upright", "literal"]
Solver = Literal["pgs", "dantzig"]
ServoMode = Literal["position", "torque"]
Engine = Literal["pybullet", "mujoco"]
MujocoServo = Literal["constraint", "actuator"]
MujocoCone = Literal["pyramidal", "elliptic"]


@dataclass(frozen=True)
class SimConfig:
    """Everything that decides the fitness of a genome, apart from the genome.

    The measurements behind these values, each with the physics it was measured under, are in
    ``docs/physics.md``.

    Attributes:
        max_steps: The paper evaluates for up to 2000 time steps.
        time_step: Seconds per step. 1/240 s is pybullet's native step, and fine enough for upright
            stepping rather than crawling. Measured: docs/physics.md, section time_step.
        solver_iterations: Constraint solver iterations per step (PGS sweeps over every constraint).
            20, with 5 inner sweeps over the servos each (``solver_inner_iterations``), is closer
            to the converged solver (PGS-1000) than PGS-100 on every servo drive and on evolved
            genomes, at 1.35x PGS-100's speed; the default since 2026-12-17 (stores keep the
            physics they were written with). Measured: docs/physics.md, sections
            solver_iterations and solver.
        solver: Which constraint solver steps the world. ``"pgs"`` is Bullet's default
            sequential-impulse solver, a projected Gauss-Seidel that runs ``solver_iterations``
            sweeps (or stops early at ``solver_residual_threshold``); ``"dantzig"`` hands each
            step's constraints to Bullet's MLCP solver, which solves them by Dantzig's pivoting
            (up to ``global_cfm``). The iteration settings still move its results a little (100
            against 3 iterations: 0.15-0.20 degrees on the servo drives); how Bullet uses them
            there was not traced. Measured: docs/physics.md, section solver.
        solver_inner_iterations: Sweeps over the constraints that are not contacts (the servos and
            the joint limits) within each PGS iteration (pybullet's
            ``numNonContactInnerIterations``; 1, its own, sweeps them once). The servos are what
            converge slowly, and a sweep over them alone costs a fraction of a sweep over the
            contacts, hence 5 with 20 iterations. Measured: docs/physics.md, section solver.
        solver_residual_threshold: The PGS sweeps stop once the squared residual of the impulses
            falls below this; ``None`` leaves pybullet's own (1e-7).
        global_cfm: Constraint force mixing added to every constraint (a softening that keeps
            the MLCP well posed); ``None`` leaves pybullet's own (0).
        servo_mode: How the six servos act. ``"position"`` (default) is pybullet's position
            motor, a velocity constraint the solver meets with at most ``servo_force``:
            ``position_gain * error / time_step`` rad/s, closing the error with time constant
            ``servo_time_constant``. ``"torque"`` applies the same law as an explicit torque,
            ``servo_damping * (error / servo_time_constant - velocity)`` clipped at
            ``servo_force``, which the solver does not iterate on.
        servo_damping: N m s/rad, the gain of ``servo_mode="torque"`` (unused otherwise): the
            torque per rad/s of velocity error. An explicit torque is stable only while
            ``servo_damping * time_step`` stays below the joint's effective inertia, so it cannot
            be as stiff as the position motor. 10, the gain the fidelity bench judged: at 2 the
            servos lagged further (19.7 against 7.0 degrees on the step to the stops), and at 10
            they are still 0.6 to 70 degrees from the converged ones. Measured: docs/physics.md,
            section solver.
        gravity: m/s^2, Earth's.
        friction: Lateral friction of every surface. 1 (rubber on concrete) lets a foot push off
            without sliding.
        restitution: No bounce: the paper's bodies do not bounce.
        spinning_friction: Torsional friction of the body's contacts with the ground, ul: the
            largest twisting torque a contact resists is this length times ``friction`` times
            its normal force (Bullet multiplies the body's spinning friction by the ground's
            lateral friction, and the ground has no spinning friction of its own). Bullet models a
            foot on its rim, or rolling, by one contact point, which resists no twist, so without
            this the stance foot pivots and gaits turn; a foot pressing evenly on a line 3 ul wide
            resists ``friction * N * 3/4 ul`` (N its load), hence 0.75 ul. Stores written before
            this setting existed read it as 0 (:data:`LEGACY_VALUES`). Measured: docs/physics.md,
            section spinning_friction.
        servo_force: Maximum torque of each joint servo, N m. 60 N m is about the weight of the
            whole body (7.25 kg) at a leg's length (0.8 m), so a servo can brake a swinging leg
            within a step and push the body up from a crouch, but cannot hold it against a fall:
            with no ankle, the rocker feet pass no torque to the ground. Measured: docs/physics.md,
            section servo_force.
        servo_time_constant: Seconds for a servo to close about 63 % of an error when unloaded
            (pybullet's position gain is ``time_step / servo_time_constant``). 0.2 s is a human
            joint's order of magnitude: fast enough to step at 1-2 Hz.
        weight_scale: A synapse weight is ``weight_scale * gene`` (the paper's genes are in
            [-1, 1]); weights equal to the genes are too weak to do more than fall. A reading of
            the paper, kept configurable. Measured: docs/physics.md, section weight_scale.
        fall_rule: How "the waist passes below the knees" is read. ``"upright"`` (default)
            halts when the waist centre is less than ``upright_margin`` ul above the mean knee
            centre height: standing that gap is 8 ul, a maximal stride with an upright waist keeps
            it above 7, and a body lying on its back, front or side brings it to about 1 or less,
            which the literal reading misses. ``"literal"`` halts only when the waist centre is
            below both knee centres.
        upright_margin: See ``fall_rule``; 4 ul is half a thigh (the thigh 60 degrees from
            vertical).
        twist_limit_deg: The paper halts when the waist twists more than 90 degrees away from
            north (measured on the waist's forward axis projected on the ground).
        upright_height: A step counts as upright in the gait summary when the waist centre is at
            least this high, ul (three quarters of its standing 18 ul).
        touch_tolerance: A foot's touch sensor reads +1 when the foot's lowest point is within
            this many ul of the ground (0.05 ul = 2.5 mm). Read from the body's geometry (the
            ground is the plane z = 0) rather than from Bullet's contact manifold, which keeps
            points up to 0.02 m (0.4 ul) apart and so would report a lifted foot as touching.
        self_collision: Whether one leg collides with the other. Hip roll lets each foot swing
            about 5 ul inward, as far as the 5 ul gap between the feet, so without it the feet and
            shanks could pass through each other, which no body can.
        blowup_limit: Halt as a physics blow-up when any coordinate of the waist exceeds this many
            ul from the start, or any value turns NaN.
        starts: How many starts a genome is evaluated from; its fitness is the lower median of
            their distances, and its steps, halt and gait are those of that start's evaluation
            (:mod:`landscape.biped.starts`). 1 (default) is the paper's protocol: one evaluation from
            standing still. The biped's gaits are chaotic, so one deterministic start rewards
            luck; with several, a genome scores what it reaches from most of them, at one
            evaluation's cost each. Measured: docs/physics.md, section starts.
        engine: The physics engine: ``"pybullet"`` (every store before 2026-12-24, and the
            default) or ``"mujoco"`` (:mod:`landscape.biped.mujoco_world`, the same body, servos and
            ground in MuJoCo; the pybullet solver settings do not apply to it).
        mujoco_servo: The mujoco engine's servo: ``"constraint"`` (default: friction loss on a
            tendon against a reference joint driven at the asked velocity, a bounded-force
            velocity constraint solved with the contacts, as Bullet's motor; 1.30 degrees at most
            from the converged pybullet servo on a held drive) or ``"actuator"`` (the torque law
            of ``servo_mode="torque"``, 8.15 degrees). Measured: docs/physics.md, section engine.
        mujoco_substeps: MuJoCo steps per step of the loop, each ``time_step / mujoco_substeps``
            long (the servos' targets are set once per loop step, as pybullet's are); more than 1
            only for the fidelity bench's converged reference.
        mujoco_iterations, mujoco_tolerance: MuJoCo's ``iterations`` and ``tolerance`` of its
            Newton solver (its defaults, 100 and 1e-8).
        mujoco_contact_timeconst, mujoco_contact_dampratio: Every contact's and joint limit's
            ``solref``: the time constant (s) and damping ratio with which it pushes a penetration
            out (MuJoCo's defaults 0.02 and 1; at least two of its steps, which MuJoCo needs to
            stay stable).
        mujoco_contact_dmin, mujoco_contact_dmax, mujoco_contact_width: Every contact's and joint
            limit's ``solimp``: the impedance at no and at ``width`` of penetration (m, or rad;
            MuJoCo's 0.9, 0.95, 0.001); nearer 1 is harder.
        mujoco_impratio: MuJoCo's ratio of frictional to normal impedance (1: its default; larger
            makes friction harder, so feet slide less).
        mujoco_noslip_iterations: Iterations of MuJoCo's noslip post-solve, which removes the
            slip soft friction allows (0: off, its default).
        mujoco_cone: MuJoCo's friction cone, ``"pyramidal"`` (its default) or ``"elliptic"``.
        start_lean: The lean of the extra starts, radians north (the k-th pair leans
            ``+-k * start_lean``); 0.001 rad (0.06 degrees) moves the waist 0.02 ul, far less
            than any gait's own variation, yet enough for a chaotic gait to diverge. Measured:
            docs/physics.md, section starts.
    """

    max_steps: int = 2000
    time_step: float = 1.0 / 240.0
    solver_iterations: int = 20
    solver: Solver = "pgs"
    solver_inner_iterations: int = 5
    solver_residual_threshold: float | None = None
    global_cfm: float | None = None
    servo_mode: ServoMode = "position"
    servo_damping: float = 10.0
    gravity: float = 9.81
    friction: float = 1.0
    restitution: float = 0.0
    spinning_friction: float = 0.75
    servo_force: float = 60.0
    servo_time_constant: float = 0.2
    weight_scale: float = 4.0
    fall_rule: FallRule = "upright"
    upright_margin: float = 4.0
    twist_limit_deg: float = 90.0
    upright_height: float = 13.5
    touch_tolerance: float = 0.05
    self_collision: bool = True
    blowup_limit: float = 1000.0
    starts: int = 1
    start_lean: float = 1e-3
    engine: Engine = "pybullet"
    mujoco_servo: MujocoServo = "constraint"
    mujoco_substeps: int = 1
    mujoco_iterations: int = 100
    mujoco_tolerance: float = 1e-8
    mujoco_contact_timeconst: float = 0.02
    mujoco_contact_dampratio: float = 1.0
    mujoco_contact_dmin: float = 0.9
    mujoco_contact_dmax: float = 0.95
    mujoco_contact_width: float = 0.001
    mujoco_impratio: float = 1.0
    mujoco_noslip_iterations: int = 0
    mujoco_cone: MujocoCone = "pyramidal"

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, float) and not math.isfinite(value):
                raise ValueError(f"{f.name} is {value}; expected a finite number")
        if self.max_steps < 1:
            raise ValueError(f"max_steps is {self.max_steps}; expected a positive number of steps")
        if not 0 < self.time_step <= 0.05:
            raise ValueError(f"time_step is {self.time_step} s; expected a value in (0, 0.05]")
        if self.solver_iterations < 1:
            raise ValueError(f"solver_iterations is {self.solver_iterations}; expected at least 1")
        if self.servo_force <= 0 or self.servo_time_constant <= 0 or self.weight_scale <= 0:
            raise ValueError("servo_force, servo_time_constant and weight_scale must be positive")
        if self.spinning_friction < 0:
            raise ValueError(f"spinning_friction is {self.spinning_friction} ul; expected 0 or more")
        if self.starts < 1:
            raise ValueError(f"starts is {self.starts}; expected at least 1 (1 is the paper's single start)")
        if not 0 < self.start_lean <= 0.1 or (self.starts // 2) * self.start_lean > 0.1:
            raise ValueError(f"start_lean is {self.start_lean} rad with {self.starts} starts; expected small leans, "
                             "the largest ((starts // 2) * start_lean) at most 0.1 rad")
        if self.solver_inner_iterations < 1:
            raise ValueError(f"solver_inner_iterations is {self.solver_inner_iterations}; expected at least 1")
        if self.solver not in ("pgs", "dantzig"):
            raise ValueError(f"solver is {self.solver!r}; expected 'pgs' or 'dantzig'")
        if self.servo_mode not in ("position", "torque"):
            raise ValueError(f"servo_mode is {self.servo_mode!r}; expected 'position' or 'torque'")
        for name in ("solver_residual_threshold", "global_cfm"):
            value = getattr(self, name)
            if value is not None and not (math.isfinite(value) and value >= 0):
                raise ValueError(f"{name} is {value}; expected None (pybullet's own) or a number >= 0")
        if self.servo_damping <= 0:
            raise ValueError(f"servo_damping is {self.servo_damping} N m s/rad; expected a positive gain")
        if self.fall_rule not in ("upright", "literal"):
            raise ValueError(f"fall_rule is {self.fall_rule!r}; expected 'upright' or 'literal'")
        if self.engine not in ("pybullet", "mujoco"):
            raise ValueError(f"engine is {self.engine!r}; expected 'pybullet' or 'mujoco'")
        if self.mujoco_servo not in ("constraint", "actuator"):
            raise ValueError(f"mujoco_servo is {self.mujoco_servo!r}; expected 'constraint' or 'actuator'")
        if self.engine == "pybullet":
            given = [f.name for f in fields(self)
                     if f.name.startswith("mujoco_") and getattr(self, f.name) != f.default]
            if given:
                one = len(given) == 1
                raise ValueError(f"{', '.join(given)} {'is a setting' if one else 'are settings'} of the mujoco "
                                 f"engine; pass engine=mujoco with {'it, or drop it' if one else 'them, or drop them'}")
        self._check_mujoco()
        if self.engine == "mujoco" and not mujoco_installed():
            raise InputError(MUJOCO_ABSENT)
        if self.engine == "mujoco":
            pybullet_only = [name for name, value in (("solver", "pgs"), ("solver_residual_threshold", None),
                                                      ("global_cfm", None), ("servo_mode", "position"))
                             if getattr(self, name) != value]
            if pybullet_only:
                raise ValueError(f"{', '.join(pybullet_only)} set pybullet's solver or servos; the mujoco engine "
                                 "has its own (drop them, or use engine=pybullet)")

    def _check_mujoco(self) -> None:
        if self.mujoco_cone not in ("pyramidal", "elliptic"):
            raise ValueError(f"mujoco_cone is {self.mujoco_cone!r}; expected 'pyramidal' or 'elliptic'")
        for name, low, high in (("mujoco_substeps", 1, 64), ("mujoco_iterations", 1, 10_000),
                                ("mujoco_noslip_iterations", 0, 10_000)):
            value = getattr(self, name)
            if not low <= value <= high:
                raise ValueError(f"{name} is {value}; expected a whole number in {low}..{high}")
        if not (self.mujoco_tolerance >= 0 and self.mujoco_impratio >= 1 and self.mujoco_contact_dampratio > 0
                and self.mujoco_contact_width > 0):
            raise ValueError("mujoco_tolerance must be >= 0, mujoco_impratio >= 1, mujoco_contact_dampratio and "
                             "mujoco_contact_width > 0")
        if not 0 < self.mujoco_contact_dmin <= self.mujoco_contact_dmax < 1:
            raise ValueError(f"mujoco_contact_dmin {self.mujoco_contact_dmin} and dmax {self.mujoco_contact_dmax}: "
                             "expected 0 < dmin <= dmax < 1")
        step = self.time_step / self.mujoco_substeps
        if self.mujoco_contact_timeconst < 2 * step:
            raise ValueError(f"mujoco_contact_timeconst is {self.mujoco_contact_timeconst} s, under two MuJoCo steps "
                             f"({2 * step:.6g} s), which MuJoCo would silently raise; pass at least that, or more "
                             "mujoco_substeps")

    @property
    def position_gain(self) -> float:
        """Pybullet's ``positionGain`` for a servo with :attr:`servo_time_constant`."""
        return self.time_step / self.servo_time_constant

    def to_dict(self) -> dict[str, Any]:
        """The settings as plain JSON-ready values.

        A field added after the replication's archives (:data:`QUIET_FIELDS`) is written only when
        it differs from what a config without it means, so a store, cache or study of today's
        physics reads exactly as one written before the field existed.
        """
        d = asdict(self)
        for name, value in QUIET_FIELDS.items():
            if d[name] == value:
                del d[name]
        return d

    @classmethod
    def settings(cls) -> dict[str, Any]:
        """Every setting at its default, the quiet ones included (what ``--physics`` and study files may set)."""
        return asdict(cls())

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> SimConfig:
        """Rebuilds settings from :meth:`to_dict`; unknown keys are refused.

        A key missing from ``data`` takes the value it had before the field existed
        (:data:`LEGACY_VALUES`), else the field's default, so a stored config rebuilds the physics
        it was written with.
        """
        known = {f.name for f in fields(cls)}
        unknown = set(data) - known
        if unknown:
            raise ValueError(f"unknown SimConfig keys {sorted(unknown)}; expected some of {sorted(known)}")
        return cls(**{**LEGACY_VALUES, **data})


MUJOCO_ABSENT = ("engine 'mujoco' (asked for, or the physics a store, archive or study was made with) needs the "
                 "mujoco package, not installed here: pip install 'landscape[mujoco]' (or pip install mujoco)")
"""The one line every command prints for a MuJoCo config where ``mujoco`` cannot be imported."""


def mujoco_installed() -> bool:
    """Whether ``mujoco`` can be imported (asked of every mujoco config, so that nothing starts that cannot run)."""
    if "mujoco" in sys.modules:
        return sys.modules["mujoco"] is not None
    return importlib.util.find_spec("mujoco") is not None


LEGACY_VALUES: dict[str, Any] = {
    "spinning_friction": 0.0,
    "starts": 1,
    "solver": "pgs",
    "solver_inner_iterations": 1,
    "solver_residual_threshold": None,
    "global_cfm": None,
    "servo_mode": "position",
    "servo_damping": 10.0,
}
"""Fields added after stores were first written, with the value a config without them meant."""

QUIET_FIELDS: dict[str, Any] = {"engine": "pybullet", **{f.name: f.default for f in fields(SimConfig)
                                                         if f.name.startswith("mujoco_")}}
"""Fields left out of :meth:`SimConfig.to_dict` at their legacy value (and read back as it)."""
LEGACY_VALUES.update(QUIET_FIELDS)
