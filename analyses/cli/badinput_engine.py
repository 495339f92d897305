"""The engine's cases of the bad-input sweep (:mod:`analyses.cli.badinput`), issue 32.

The ``engine`` and ``mujoco_*`` physics settings given wrong to every command that takes ``--physics``:
an unknown engine, MuJoCo's settings given to pybullet, pybullet's solver given to MuJoCo, values out of
range and of the wrong type; and the bench's engine parts: ``--part slip`` and ``--part chaos`` without a
store, on stores that are not stores or not of the biped, with physics of their own (the stores' is theirs),
``--neighbours`` out of range, ``--engines``
naming no engine, an unknown one, or given to a part that has no engines. Every one must be refused, in
one line, before any work. The study files' ``[physics]`` keys are :mod:`analyses.cli.badinput_studies`'s.
"""

from __future__ import annotations

MUJOCO = "engine=mujoco"

TO_PYBULLET = ("mujoco_substeps=8", "mujoco_cone=elliptic", "mujoco_impratio=10", "mujoco_noslip_iterations=20",
               "mujoco_servo=actuator", "mujoco_contact_timeconst=0.01")
"""Valid MuJoCo settings, refused without ``engine=mujoco`` (the default engine is pybullet)."""

ENGINES = ("engine=ode", "engine=", "engine=MuJoCo", "engine=1")
"""Engines that are not one."""

TO_MUJOCO = (
    # out of range
    "mujoco_substeps=0", "mujoco_substeps=1000", "mujoco_iterations=0", "mujoco_iterations=100000",
    "mujoco_noslip_iterations=-1", "mujoco_tolerance=-1", "mujoco_impratio=0.5", "mujoco_contact_dampratio=0",
    "mujoco_contact_width=0", "mujoco_contact_dmin=0", "mujoco_contact_dmin=0.99", "mujoco_contact_dmax=1",
    "mujoco_contact_timeconst=0.001", "mujoco_cone=round", "mujoco_servo=spring", "mujoco_tolerance=nan",
    "mujoco_impratio=inf",
    # the wrong type
    "mujoco_substeps=1.5", "mujoco_substeps=abc", "mujoco_iterations=true", "mujoco_impratio=abc",
    "mujoco_contact_dmin=x", "mujoco_noslip_iterations=2.5",
    # pybullet's own settings
    "solver=dantzig", "servo_mode=torque", "global_cfm=0.001", "solver_residual_threshold=0.1",
    # an unknown setting of the family
    "mujoco_substep=8",
)
"""Settings refused with ``engine=mujoco`` (``mujoco_contact_dmin=0.99`` is above the default dmax 0.95;
``mujoco_contact_timeconst=0.001`` is under two MuJoCo steps at one substep)."""

PHYSICS_COMMANDS = (
    ("evaluate", "--run-set", "2", "--random", "1"),
    ("evolve", "--db", "new.db", "--population", "8", "--generations", "1"),
    ("compare", "--db", "new.db", "--runs", "1", "--population", "8", "--generations", "1"),
    ("walks", "--run-set", "2", "--length", "3", "--walks", "2"),
    ("lon", "--run-set", "2", "--runs", "2", "--budget", "20", "--out", "lo"),
    ("report-networks", "--run-set", "2", "--runs", "2", "--budget", "20", "--out", "rn"),
    ("bench", "--part", "simulation", "--genomes", "1", "--repeats", "1"),
    ("bench", "--part", "fidelity", "--random", "1"),
)
"""Every command that takes ``--physics``, with what a run of it needs besides."""

PHYSICS_SHORT = ("mujoco_substeps=8", "engine=ode", "mujoco_substeps=0", "mujoco_substeps=abc", "solver=dantzig")
"""The few given to the commands after the first two (one of each kind; the first two take every one)."""


def _physics(values: tuple[str, ...], *, mujoco: bool) -> list[tuple[str, ...]]:
    return [("--physics", MUJOCO, "--physics", v) if mujoco else ("--physics", v) for v in values]


def engine_cases() -> list[tuple[str, ...]]:
    """Every case of the engine, command by command."""
    every = _physics(TO_PYBULLET + ENGINES, mujoco=False) + _physics(TO_MUJOCO, mujoco=True)
    short = [f for f in every if f[-1] in PHYSICS_SHORT and (f[-1] != "mujoco_substeps=8" or MUJOCO not in f)]
    out: list[tuple[str, ...]] = []
    for i, command in enumerate(PHYSICS_COMMANDS):
        out += [(*command, *flags) for flags in (every if i < 2 else short)]
    out += [("evaluate", "--run-set", "2", "--random", "1", "--physics", "mujoco_cone=elliptic", "--physics",
             "mujoco_impratio=10")]  # two at once: both named
    for part in ("slip", "chaos"):
        bench = ("bench", "--part", part)
        out += [bench, (*bench, "--store", "syn.db"), (*bench, "--store", "two.db", "--store", "missing.db")]
        out += [(*bench, "--store", s) for s in ("missing.db", "junk.db", "empty.db", "corrupt.db", "notes.txt",
                                                 "adir", "halfmade.db")]
        out += [(*bench, "--store", "two.db", "--physics", "engine=ode"),  # a part of the stores' own physics
                (*bench, "--store", "two.db", "--steps", "10"), (*bench, "--store", "two.db", "--engines", "mujoco")]
    chaos = ("bench", "--part", "chaos", "--store", "two.db")
    out += [(*chaos, "--neighbours", v) for v in ("0", "-1", "abc", "1.5", "10**9", "100000")]
    simulation = ("bench", "--part", "simulation", "--genomes", "1", "--repeats", "1")
    out += [(*simulation, "--engines", v) for v in ("", ",", "ode", "pybullet,ode", "PyBullet", "pybullet;mujoco")]
    out += [(*simulation, "--engines", "pybullet,mujoco", "--physics", MUJOCO, "--physics", "mujoco_substeps=0"),
            (*simulation, "--engines", "pybullet,mujoco", "--physics", "mujoco_substeps=8")]
    out += [("bench", "--part", part, "--engines", "pybullet,mujoco") for part in ("ga", "fidelity", "crash")]
    return out
