"""The slip probe: loaded foot-steps and their contact speeds, in both engines, without changing the evaluation."""

import numpy as np
import pytest

from landscape.biped.config import SimConfig
from landscape.biped.problem import make_problem
from landscape.biped.slip import SLIP_SHARE, SLIP_SPEED, FootSlip, foot_slip

ENGINES = ["pybullet", pytest.param("mujoco", marks=pytest.mark.skipif(
    __import__("importlib").util.find_spec("mujoco") is None, reason="the mujoco extra is not installed"))]


@pytest.mark.parametrize("engine", ENGINES)
def test_a_body_settling_on_both_feet_loads_them_and_they_come_to_rest(engine):
    problem = make_problem(1, SimConfig(engine=engine, max_steps=120))
    genome = np.zeros_like(problem.layout.random(np.random.default_rng(0)))  # no synapse: the servos hold a pose
    evaluation, slip = foot_slip(problem, genome)
    assert evaluation.steps == 120 and slip.loaded >= 180  # both feet loaded nearly every step
    assert np.median(slip.loads) == pytest.approx(0.5, abs=0.15)  # each carries about half the weight
    assert max(slip.speeds[:20]) > SLIP_SPEED > np.median(slip.speeds[-40:])  # it crouches, then stands


@pytest.mark.parametrize("engine", ENGINES)
def test_the_probe_repeats_the_plain_evaluation_and_sees_motion(engine):
    problem = make_problem(2, SimConfig(engine=engine, max_steps=300))
    genome = problem.layout.random(np.random.default_rng(11))
    evaluation, slip = foot_slip(problem, genome)
    plain = problem.evaluate(genome)
    assert (evaluation.fitness, evaluation.steps) == (plain.fitness, plain.steps)
    assert slip.loaded > 0 and max(slip.speeds) > 0


def test_the_share_and_the_rule():
    s = FootSlip(speeds=(0.0, 0.5, 2.0, 5.0), loads=(0.5,) * 4)
    assert s.share() == 0.5 and s.share(0.1) == 0.75 and not s.passes()
    assert FootSlip(speeds=(0.0,) * 9 + (3.0,), loads=(0.5,) * 10).passes()  # 0.1 <= SLIP_SHARE
    assert not FootSlip((), ()).passes() and np.isnan(FootSlip((), ()).share())
    assert SLIP_SPEED == 1.0 and SLIP_SHARE == 0.2
