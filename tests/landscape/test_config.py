import pytest

from landscape.config import LEGACY_VALUES, SimConfig


def test_a_stored_config_without_a_newer_field_rebuilds_its_old_physics():
    stored = SimConfig().to_dict()
    del stored["spinning_friction"]  # as in every store written before the field existed
    assert SimConfig.from_dict(stored).spinning_friction == 0.0 != SimConfig().spinning_friction
    assert LEGACY_VALUES == {"spinning_friction": 0.0, "starts": 1}
    assert SimConfig.from_dict(SimConfig(spinning_friction=0.3).to_dict()).spinning_friction == 0.3


def test_negative_spinning_friction_is_refused():
    with pytest.raises(ValueError, match="spinning_friction"):
        SimConfig(spinning_friction=-0.1)


def test_unknown_config_keys_are_refused():
    with pytest.raises(ValueError, match="unknown SimConfig keys"):
        SimConfig.from_dict({**SimConfig().to_dict(), "ankle": 1})
