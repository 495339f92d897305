"""Each halt of the evaluation, by a constructed case."""

import math

import numpy as np
import pytest

from landscape.biped.baseline import HoldPose
from landscape.biped.config import SimConfig
from landscape.biped.morphology import Morphology
from landscape.biped.simulate import Simulator, StartPose

STRAIGHT = HoldPose([0.0] * 6)


def run(start=None, *, config=None, steps=400):
    sim = Simulator(config or SimConfig())
    return sim.run(Morphology(), STRAIGHT, start=start, max_steps=steps)


def test_completed_when_no_halt_fires():
    e = run(steps=25)
    assert (e.halt, e.steps) == ("completed", 25)
    assert e.gait.steps_upright == 25 and e.gait.touchdowns_left == 0


def test_feet_off_ground_when_both_feet_leave_it():
    e = run(StartPose(lift=5.0))
    assert (e.halt, e.steps) == ("feet_off_ground", 1)


# Lying on its side: rolled 90 degrees about the north axis, lifted 5.5 ul so that the lower
# foot (now a disc 3 ul tall) rests on the ground. The waist centre is then 4 ul above the lower
# knee and 4 ul below the upper one.
ON_ITS_SIDE = StartPose(roll=math.pi / 2, lift=5.5)


def test_a_body_lying_on_its_side_is_fallen_under_the_default_rule():
    e = run(ON_ITS_SIDE)
    assert (e.halt, e.steps) == ("fallen", 1)


def test_the_literal_rule_misses_the_same_body():
    e = run(ON_ITS_SIDE, config=SimConfig(fall_rule="literal"), steps=200)
    assert (e.halt, e.steps) == ("completed", 200)  # it lies there, and nothing halts it
    assert e.gait.steps_upright == 0


def test_fallen_when_leaning_past_the_upright_margin():
    tilt = math.degrees(math.acos(4.0 / 8.0))  # waist 4 ul above the knees: the margin
    assert run(StartPose(lean=math.radians(tilt + 3)), steps=3).halt == "fallen"
    assert run(StartPose(lean=math.radians(tilt - 10)), steps=3).halt == "completed"


@pytest.mark.parametrize(("yaw_deg", "halt"), [(180.0, "twisted"), (100.0, "twisted"), (80.0, "completed"),
                                               (-100.0, "twisted")])
def test_twisted_when_the_waist_turns_more_than_90_degrees(yaw_deg, halt):
    e = run(StartPose(yaw=math.radians(yaw_deg)), steps=5)
    assert e.halt == halt
    if halt == "twisted":
        assert e.steps == 1


@pytest.mark.parametrize("start", [StartPose(lift=1500.0), StartPose(velocity=(0.0, float("nan"), 0.0))])
def test_blowup_on_runaway_or_nan_state(start):
    e = run(start, steps=5)
    assert e.halt == "blowup" and e.steps == 1
    assert math.isfinite(e.fitness)


def test_halts_are_recorded_by_name_for_random_genomes(short_problem):
    rng = np.random.default_rng(11)
    seen = {short_problem.evaluate(short_problem.layout.random(rng)).halt for _ in range(12)}
    assert seen <= {"completed", "feet_off_ground", "fallen", "twisted", "blowup"}
    assert len(seen) >= 2
