"""The settings the fidelity bench judges under the mujoco engine, and its converged reference.

PGS at 1000 iterations is pybullet's converged reference; MuJoCo's Newton solver converges in a
few iterations, and what it leaves is in its model: soft contacts (``solref``/``solimp``), soft
friction (``impratio``, the pyramidal cone, no noslip) and the step. Its reference is the same
body and servos stepped 16 times finer, with contacts and friction as hard as those steps allow
(time constant two substeps, impedance 0.99-0.999, the elliptic cone, noslip), so the limit that
rigid contacts with Coulomb friction approach; 8 and 32 substeps are measured beside it, to show how
far it has converged. The candidates change one contact setting at a time at the loop's own step,
and a few of them together.
"""

from __future__ import annotations

from typing import Any

from analyses.bench.candidates import CHAOS_LEAN, Candidate

_STEP = 1.0 / 240.0


def hard(substeps: int) -> dict[str, Any]:
    """MuJoCo's stiffest contacts and friction at ``substeps`` steps a loop step, iterated to convergence."""
    return {"mujoco_substeps": substeps, "mujoco_contact_timeconst": 2 * _STEP / substeps,
            "mujoco_contact_dmin": 0.99, "mujoco_contact_dmax": 0.999, "mujoco_cone": "elliptic",
            "mujoco_noslip_iterations": 20, "mujoco_iterations": 200, "mujoco_tolerance": 1e-10}


MUJOCO_REFERENCE = Candidate("hard x16 (reference)", hard(16))
MUJOCO_CANDIDATES: tuple[Candidate, ...] = (
    Candidate("hard x32", hard(32)),
    Candidate("hard x8", hard(8)),
    Candidate("hard x4", hard(4)),
    Candidate("hard x2", hard(2)),
    Candidate("hard x1", hard(1)),
    Candidate("tc 0.01", {"mujoco_contact_timeconst": 0.01}),
    Candidate("tc 2 steps", {"mujoco_contact_timeconst": 2 * _STEP}),
    Candidate("imp 0.99", {"mujoco_contact_dmin": 0.99, "mujoco_contact_dmax": 0.999}),
    Candidate("impratio 10", {"mujoco_impratio": 10.0}),
    Candidate("elliptic", {"mujoco_cone": "elliptic"}),
    Candidate("noslip 10", {"mujoco_noslip_iterations": 10}),
    Candidate("elliptic noslip", {"mujoco_cone": "elliptic", "mujoco_noslip_iterations": 10}),
    Candidate("no torsion", {"spinning_friction": 0.0}),
    Candidate("x2", {"mujoco_substeps": 2}),
    Candidate("x2 elliptic noslip", {"mujoco_substeps": 2, "mujoco_cone": "elliptic", "mujoco_noslip_iterations": 10}),
    Candidate("x4", {"mujoco_substeps": 4}),
    Candidate(f"reference leaned {CHAOS_LEAN:g}", hard(16), lean=CHAOS_LEAN),
)
"""The settings judged under the mujoco engine by default, after the reference (base: MuJoCo's defaults)."""
