"""The physics settings the fidelity bench judges under pybullet, and what a setting is.

Apart from :mod:`analyses.bench.fidelity` (which measures them) so that the mujoco engine's
table (:mod:`analyses.bench.mujoco_candidates`) can build on :class:`Candidate` without an import
cycle.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

from landscape.biped.config import SimConfig

CHAOS_LEAN = 1e-4
"""Radians: the lean of the reference's own second start (the agreement no setting can beat)."""


@dataclass(frozen=True)
class Candidate:
    """A physics setting to judge: settings over the bench's base physics.

    Attributes:
        name: A short label for the table.
        settings: ``SimConfig`` fields that differ from the base physics.
        lean: Evaluate from a start leaned this many radians (only the chaos row does).
    """

    name: str
    settings: dict[str, Any] = field(default_factory=dict)
    lean: float = 0.0

    def config(self, base: SimConfig) -> SimConfig:
        """The full physics of this candidate."""
        return replace(base, **self.settings)


PGS = {"solver": "pgs", "solver_inner_iterations": 1, "solver_residual_threshold": None, "global_cfm": None,
       "servo_mode": "position"}

REFERENCE = Candidate("pgs-1000 (reference)", {**PGS, "solver_iterations": 1000})
CANDIDATES: tuple[Candidate, ...] = (
    Candidate("pgs-2000", {**PGS, "solver_iterations": 2000}),
    Candidate("pgs-500", {**PGS, "solver_iterations": 500}),
    Candidate("pgs-100", {**PGS, "solver_iterations": 100}),
    Candidate("pgs-50", {**PGS, "solver_iterations": 50}),
    Candidate("pgs-30", {**PGS, "solver_iterations": 30}),
    Candidate("pgs-100 r1e-4", {**PGS, "solver_iterations": 100, "solver_residual_threshold": 1e-4}),
    Candidate("pgs-50 r1e-5", {**PGS, "solver_iterations": 50, "solver_residual_threshold": 1e-5}),
    Candidate("pgs-20 inner-3", {**PGS, "solver_iterations": 20, "solver_inner_iterations": 3}),
    Candidate("pgs-20 inner-5", {**PGS, "solver_iterations": 20, "solver_inner_iterations": 5}),
    Candidate("pgs-5 inner-10", {**PGS, "solver_iterations": 5, "solver_inner_iterations": 10}),
    Candidate("pgs-10 inner-10", {**PGS, "solver_iterations": 10, "solver_inner_iterations": 10}),
    Candidate("pgs-5 inner-20", {**PGS, "solver_iterations": 5, "solver_inner_iterations": 20}),
    Candidate("dantzig", {**PGS, "solver": "dantzig"}),
    Candidate("dantzig cfm1e-6", {**PGS, "solver": "dantzig", "global_cfm": 1e-6}),
    Candidate("dantzig cfm1e-4", {**PGS, "solver": "dantzig", "global_cfm": 1e-4}),
    Candidate("torque-pd pgs-20", {**PGS, "servo_mode": "torque", "servo_damping": 10.0, "solver_iterations": 20}),
    Candidate(f"reference leaned {CHAOS_LEAN:g}", {**PGS, "solver_iterations": 1000}, lean=CHAOS_LEAN),
)
"""The settings the bench judges by default, after the reference."""
