import pytest

from landscape.biped.config import LEGACY_VALUES, SimConfig


def test_a_stored_config_without_a_newer_field_rebuilds_its_old_physics():
    stored = SimConfig().to_dict()
    del stored["spinning_friction"]  # as in every store written before the field existed
    assert SimConfig.from_dict(stored).spinning_friction == 0.0 != SimConfig().spinning_friction
    assert LEGACY_VALUES["spinning_friction"] == 0.0 and LEGACY_VALUES["starts"] == 1
    assert SimConfig.from_dict(SimConfig(spinning_friction=0.3).to_dict()).spinning_friction == 0.3


def test_negative_spinning_friction_is_refused():
    with pytest.raises(ValueError, match="spinning_friction"):
        SimConfig(spinning_friction=-0.1)


def test_unknown_config_keys_are_refused():
    with pytest.raises(ValueError, match="unknown SimConfig keys"):
        SimConfig.from_dict({**SimConfig().to_dict(), "ankle": 1})


def test_a_stored_config_from_before_the_solver_settings_reads_as_the_solver_it_ran_under():
    stored = SimConfig().to_dict()
    for key in ("solver", "solver_inner_iterations", "solver_residual_threshold", "global_cfm", "servo_mode",
                "servo_damping"):
        del stored[key]
    old = SimConfig.from_dict(stored)
    assert (old.solver, old.solver_residual_threshold, old.global_cfm) == ("pgs", None, None)
    assert old.servo_mode == "position"
    assert SimConfig.from_dict(SimConfig(solver="dantzig", global_cfm=1e-6).to_dict()).solver == "dantzig"


@pytest.mark.parametrize("bad", [{"solver": "ode"}, {"servo_mode": "velocity"}, {"global_cfm": -1.0},
                                 {"solver_residual_threshold": float("nan")}, {"servo_damping": 0.0}])
def test_bad_solver_settings_are_refused(bad):
    with pytest.raises(ValueError, match=next(iter(bad))):
        SimConfig(**bad)
