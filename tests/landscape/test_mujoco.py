"""The biped in MuJoCo: the same body, joints and problem protocol as in pybullet; old stores stay pybullet."""

import json
import subprocess
import sys

import numpy as np
import pytest

from landscape.biped.body import JOINT_NAMES, JOINT_RANGES
from landscape.biped.config import SimConfig
from landscape.biped.morphology import HIP_HEIGHT, SEGMENTS
from landscape.biped.problem import make_problem
from landscape.check import check_problem
from landscape.errors import InputError

mujoco = pytest.importorskip("mujoco", reason="the mujoco extra is not installed (pip install 'landscape[mujoco]')")

from landscape.biped.mujoco_world import world_at as mujoco_world  # noqa: E402

MJ = SimConfig(engine="mujoco", max_steps=300)


@pytest.mark.parametrize("run_set", [1, 2, 3, 4])
def test_every_run_set_passes_the_problem_checks_under_mujoco(run_set):
    check_problem(make_problem(run_set, MJ))


def test_the_model_has_the_pybullet_bodys_masses_inertias_joints_and_limits():
    problem = make_problem(4, MJ)
    body = problem.morphology(problem.layout.random(np.random.default_rng(3)))
    world = mujoco_world(body, MJ, None)
    m = world.model
    for name in SEGMENTS:
        origin = {"waist": (0.0, 0.0, HIP_HEIGHT)}.get(name)
        mass, _, moments = body.segment_inertia(name, origin or (0.0, 0.0, 0.0))
        i = m.body(name).id
        assert m.body_mass[i] == pytest.approx(mass, rel=1e-12)
        assert sorted(m.body_inertia[i] * 400.0) == pytest.approx(sorted(moments), rel=1e-9)  # kg m^2 -> um ul^2
    for name, (low, high) in zip(JOINT_NAMES, JOINT_RANGES, strict=True):
        j = m.joint(name)
        assert tuple(j.range) == pytest.approx((low, high)) and j.limited
    assert world.joint_angles() == (0.0,) * 6
    (x, y, z), q = world.base_pose()
    assert (x, y) == (0.0, 0.0) and z == pytest.approx(HIP_HEIGHT * 0.05) and q == pytest.approx((0, 0, 0, 1))


def test_mujoco_repeats_to_the_bit_across_processes():
    code = ("import json, numpy as np; from landscape.biped.config import SimConfig; "
            "from landscape.biped.problem import make_problem; p = make_problem(4, SimConfig(engine='mujoco', "
            "max_steps=300)); r = np.random.default_rng(5); "
            "print(json.dumps([p.evaluate(p.layout.random(r)).fitness.hex() for _ in range(4)]))")
    here = make_problem(4, MJ)
    rng = np.random.default_rng(5)
    mine = [here.evaluate(here.layout.random(rng)).fitness.hex() for _ in range(4)]
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert json.loads(out) == mine and len(set(mine)) == 4


def test_todays_pybullet_physics_is_described_as_before_and_mujoco_says_so():
    assert "engine" not in make_problem(2).describe()["args"]["config"]
    assert make_problem(2, MJ).describe()["args"]["config"]["engine"] == "mujoco"
    assert SimConfig.from_dict({k: v for k, v in SimConfig().to_dict().items()}).engine == "pybullet"


def test_pybullet_settings_given_to_mujoco_and_unknown_engines_are_refused():
    with pytest.raises(ValueError, match="engine is 'ode'"):
        SimConfig(engine="ode")
    with pytest.raises(ValueError, match="solver, servo_mode set pybullet's solver or servos"):
        SimConfig(engine="mujoco", solver="dantzig", servo_mode="torque")


def test_without_mujoco_the_engine_is_one_line(monkeypatch):
    from landscape.biped import mujoco_world as mw

    monkeypatch.setitem(sys.modules, "mujoco", None)
    with pytest.raises(InputError, match=r"pip install 'landscape\[mujoco\]'"):
        mw.mujoco_module()


def test_the_constraint_servo_follows_pybullets_converged_servo_on_a_held_drive():
    import math

    from landscape.biped.morphology import Morphology
    from landscape.biped.mujoco_world import MujocoWorld
    from landscape.biped.simulate import Simulator
    from landscape.biped.start_pose import StartPose

    def targets(i):
        r = 0.25 * math.sin(2 * math.pi * 1.5 * i / 240.0)
        return [r, math.pi / 7, -math.pi / 4, -r, -math.pi / 7, -math.pi / 3]

    body, steps = Morphology(), 240
    ref = Simulator(SimConfig(solver_iterations=1000, solver_inner_iterations=1)).drive(body, targets, steps=steps)
    pos, orn = StartPose().base_pose()
    worst = {}
    for servo in ("constraint", "actuator"):
        w = MujocoWorld(body, SimConfig(engine="mujoco", mujoco_servo=servo), base_position=pos,
                        base_orientation=orn, fixed_base=True)
        out = []
        for i in range(steps):
            w.set_targets(targets(i + 1))
            w.step()
            out.append(w.joint_angles())
        worst[servo] = float(np.degrees(np.abs(np.array(out) - ref)).max())
    assert worst["constraint"] < 2.0 < worst["actuator"]  # 1.30 and 8.15 degrees when measured


def test_a_mujoco_setting_given_to_pybullet_is_refused():
    with pytest.raises(ValueError, match="mujoco_servo is a setting of the mujoco engine"):
        SimConfig(mujoco_servo="actuator")
    assert "mujoco_servo" not in SimConfig(engine="mujoco").to_dict()
    assert SimConfig(engine="mujoco", mujoco_servo="actuator").to_dict()["mujoco_servo"] == "actuator"
