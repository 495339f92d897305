import pytest

from landscape.evaluation import WALK_MIN_DISTANCE, GaitSummary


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
