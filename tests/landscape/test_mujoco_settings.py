"""The mujoco engine's own settings: absent at MuJoCo's defaults, in the model when set, refused for pybullet."""

import numpy as np
import pytest

from landscape.biped.config import SimConfig

mujoco = pytest.importorskip("mujoco", reason="the mujoco extra is not installed (pip install 'landscape[mujoco]')")

from landscape.biped.morphology import Morphology  # noqa: E402
from landscape.biped.mujoco_world import MujocoWorld, mjcf  # noqa: E402
from landscape.biped.problem import make_problem  # noqa: E402
from landscape.biped.simulate import Simulator  # noqa: E402
from landscape.biped.start_pose import StartPose  # noqa: E402

POSE = {"base_position": (0.0, 0.0, 0.9), "base_orientation": (0.0, 0.0, 0.0, 1.0)}


def test_at_the_defaults_the_model_states_none_of_them():
    text = mjcf(Morphology(), SimConfig(engine="mujoco"), **POSE)
    for word in ("solref=", "solimp=", "solreflimit", "iterations", "tolerance", "impratio", "noslip", "cone"):
        assert word not in text
    assert SimConfig(engine="mujoco").to_dict() == {**SimConfig().to_dict(), "engine": "mujoco"}


def test_set_they_reach_the_model():
    cfg = SimConfig(engine="mujoco", mujoco_substeps=4, mujoco_contact_timeconst=0.003, mujoco_contact_dmin=0.99,
                    mujoco_contact_dmax=0.999, mujoco_impratio=10.0, mujoco_noslip_iterations=7, mujoco_cone="elliptic",
                    mujoco_iterations=50, mujoco_tolerance=1e-10)
    m = MujocoWorld(Morphology(), cfg, **POSE).model
    assert m.opt.timestep == pytest.approx(1 / 960) and m.opt.impratio == 10 and m.opt.noslip_iterations == 7
    assert m.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC and m.opt.iterations == 50 and m.opt.tolerance == 1e-10
    assert tuple(m.geom_solref[m.geom("ground").id]) == (0.003, 1.0)
    assert tuple(m.jnt_solimp[m.joint("left_knee").id][:3]) == (0.99, 0.999, 0.001)
    assert m.tendon_solref_fri[m.tendon("servo_left_knee").id][0] == pytest.approx(2 / 960)
    with pytest.raises(ValueError, match="under two MuJoCo steps"):
        SimConfig(engine="mujoco", mujoco_contact_timeconst=0.003)


def test_a_config_round_trips_and_settings_change_the_physics():
    cfg = SimConfig(engine="mujoco", mujoco_noslip_iterations=10, mujoco_cone="elliptic", max_steps=300)
    assert SimConfig.from_dict(cfg.to_dict()) == cfg
    genome = make_problem(2).layout.random(np.random.default_rng(4))
    a = make_problem(2, cfg).evaluate(genome)
    b = make_problem(2, SimConfig(engine="mujoco", max_steps=300)).evaluate(genome)
    assert (a.fitness, a.steps) != (b.fitness, b.steps)


def test_mujoco_settings_given_to_pybullet_are_named():
    with pytest.raises(ValueError, match="mujoco_substeps, mujoco_cone are settings of the mujoco engine"):
        SimConfig(mujoco_substeps=2, mujoco_cone="elliptic")


def test_the_drive_of_the_servo_bench_runs_in_mujoco_as_a_hand_loop_does():
    def targets(i):
        return [0.1, 0.3, -0.5, -0.1, -0.3, -0.6] if i > 20 else [0.0] * 6

    cfg = SimConfig(engine="mujoco")
    out = Simulator(cfg).drive(Morphology(), targets, steps=60, start=StartPose(lift=3.0))
    pos, orn = StartPose(lift=3.0).base_pose()
    w = MujocoWorld(Morphology(), cfg, base_position=pos, base_orientation=orn, fixed_base=True)
    by_hand = []
    for i in range(60):
        w.set_targets(targets(i + 1))
        w.step()
        by_hand.append(w.joint_angles())
    assert np.array_equal(out, np.array(by_hand)) and -0.5 < out[-1, 2] < -0.2  # on its way (time constant 0.2 s)


def test_an_observer_sees_the_mujoco_world_and_changes_nothing():
    problem = make_problem(1, SimConfig(engine="mujoco", max_steps=200))
    genome = problem.layout.random(np.random.default_rng(2))
    seen = []
    sim = problem.simulator
    plain = sim.run(problem.morphology(genome), problem.controller(genome))
    watched = sim.run(problem.morphology(genome), problem.controller(genome),
                      observer=lambda step, world: seen.append((step, type(world).__name__)))
    assert (watched.fitness, watched.steps) == (plain.fitness, plain.steps)
    assert seen[0] == (0, "MujocoWorld") and [s for s, _ in seen] == list(range(plain.steps + 1))


def test_filming_under_mujoco_is_refused_in_one_line():
    from landscape.biped.render import film
    from landscape.errors import InputError

    problem = make_problem(1, SimConfig(engine="mujoco", max_steps=20))
    with pytest.raises(InputError, match="filming uses pybullet's renderer"):
        film(problem, problem.layout.random(np.random.default_rng(0)))
