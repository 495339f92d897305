import pytest

from landscape.config import LEGACY_VALUES, SimConfig
from landscape.evaluation import WALK_MIN_DISTANCE, GaitSummary


def test_a_stored_config_without_a_newer_field_rebuilds_its_old_physics():
    stored = SimConfig().to_dict()
    for key in LEGACY_VALUES:
        stored.pop(key)
    rebuilt = SimConfig.from_dict(stored)
    for key, value in LEGACY_VALUES.items():
        assert getattr(rebuilt, key) == value
    assert SimConfig.from_dict(SimConfig(spinning_friction=0.75).to_dict()).spinning_friction == 0.75


def test_unknown_config_keys_are_refused():
    with pytest.raises(ValueError, match="unknown SimConfig keys"):
        SimConfig.from_dict({**SimConfig().to_dict(), "ankle": 1})


def _gait(alternating=6, upright=2000):
    return GaitSummary(touchdowns_left=4, touchdowns_right=4, alternating_touchdowns=alternating,
                       single_support_share=0.5, steps_upright=upright, lowest_com_height=9.0)


@pytest.mark.parametrize(
    ("gait", "steps", "distance", "walks"),
    [
        (_gait(), 2000, 20.0, True),
        (_gait(), 2000, WALK_MIN_DISTANCE, True),
        (_gait(), 2000, 1.8, False),  # stepping in place
        (_gait(), 2000, -30.0, False),  # walking south
        (_gait(), 1999, 20.0, False),  # halted a step early
        (_gait(upright=1999), 2000, 20.0, False),  # crouched once
        (_gait(alternating=3), 2000, 20.0, False),  # a scoot, not strides
    ],
)
def test_a_real_walker_lasts_stands_strides_and_goes_north(gait, steps, distance, walks):
    assert gait.is_walk(steps, 2000, distance) is walks
