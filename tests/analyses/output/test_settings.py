"""How reports state the physics: a config from before the solver settings reads as it always did."""

from analyses.output.settings import physics_text, solver_text
from landscape.biped.config import SimConfig


def test_old_and_default_configs_read_as_before_and_new_solvers_are_named():
    pgs100 = SimConfig(solver_iterations=100, solver_inner_iterations=1).to_dict()
    old = {k: v for k, v in pgs100.items() if not k.startswith(("solver_inner", "solver_res", "global", "servo_mode",
                                                                 "servo_damping")) and k != "solver"}
    assert solver_text(old) == solver_text(pgs100) == "100 solver iterations"
    assert "1/240 s, 100 solver iterations, weight scale 4" in physics_text(old)
    assert solver_text(SimConfig().to_dict()) == "20 solver iterations of 5 sweeps over the servos and joint limits"
    assert solver_text(SimConfig(solver_iterations=20, solver_inner_iterations=5).to_dict()) == (
        "20 solver iterations of 5 sweeps over the servos and joint limits")
    assert solver_text(SimConfig(solver="dantzig", solver_iterations=100, solver_inner_iterations=1,
                                 global_cfm=1e-6).to_dict()) == (
        "the Dantzig MLCP solver with 100 solver iterations, global CFM 1e-06")
    assert "explicit torques (10 N m s/rad)" in solver_text(SimConfig(servo_mode="torque", servo_damping=10).to_dict())
