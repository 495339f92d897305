"""Filming an evaluation: the film is the evaluation itself, to the bit, and the camera follows the body."""

import json
from pathlib import Path

import numpy as np
import pytest

from landscape import InputError, SimConfig, make_problem
from landscape.biped.render import LEFT_COLOUR, RIGHT_COLOUR, Camera, animate, film
from landscape.biped.simulate import Simulator
from landscape.registry import rebuild
from landscape.synthetic import bypass_problem

_GOLDEN = json.loads((Path(__file__).parent / "data" / "golden_evaluations.json").read_text())["cases"]
SMALL = Camera(width=64, height=48)


def _case(physics, name, halt=None):
    case = next(c for c in _GOLDEN if c["physics"].startswith(physics) and c["problem"]["name"] == name
                and halt in (None, c["halt"]))
    return rebuild(case["problem"]), np.array([float.fromhex(x) for x in case["genome"]]), case


@pytest.mark.parametrize(("physics", "name"), [("defaults", "biped-set2"), ("first physics", "biped-set4"),
                                               ("three starts", "biped-set3")])
def test_the_film_gives_the_golden_evaluation_to_the_bit(physics, name):
    problem, genome, case = _case(physics, name)
    shot = film(problem, genome, every=20, camera=SMALL)
    e = shot.evaluation
    assert (e.fitness.hex(), e.steps, e.halt, e.gait.__dict__) == (
        case["fitness"], case["steps"], case["halt"], case["gait"])
    assert shot.distances[-1] == e.fitness  # the last frame says the fitness, to the bit
    assert shot.steps[0] == 0 and shot.steps[-1] == e.steps
    assert all(b - a == 20 for a, b in zip(shot.steps[:-1], shot.steps[1:-1], strict=False))
    assert len(shot.frames) == len(shot.steps) == len(shot.distances)
    assert all(f.shape == (48, 64, 3) and f.dtype == np.uint8 for f in shot.frames)
    assert shot.frame_seconds == 20 * problem.config.time_step


def test_under_three_starts_the_scoring_start_is_filmed():
    problem, genome, _ = _case("three starts", "biped-set3")
    shot = film(problem, genome, every=50, camera=SMALL)
    assert shot.start is not None and shot.start.lean != 0.0  # this genome scores on a leaned start
    assert shot.evaluation.fitness == problem.evaluate(genome).fitness


def test_an_observer_leaves_the_run_bit_identical_and_sees_every_step():
    problem, genome, _ = _case("defaults", "biped-set2")
    body, policy = problem.morphology(genome), problem.controller(genome)
    sim = Simulator(problem.config)
    plain = sim.run(body, policy, trajectory=True)
    seen = []
    watched = sim.run(body, policy, trajectory=True, observer=lambda step, biped: seen.append(step))
    assert watched.fitness.hex() == plain.fitness.hex() and watched.gait == plain.gait
    assert np.array_equal(watched.trajectory, plain.trajectory)
    assert seen == list(range(plain.steps + 1))


def test_the_camera_follows_the_body_and_the_text_is_drawn():
    problem, genome, _ = _case("first physics", "biped-set2")  # 9.9 ul in 304 steps
    shot = film(problem, genome, every=25, camera=Camera(width=160, height=120))
    assert shot.distances[-1] > 9
    middles = []
    for frame in shot.frames:
        legs = np.zeros(frame.shape[:2], dtype=bool)
        for colour in (LEFT_COLOUR, RIGHT_COLOUR):
            legs |= (np.abs(frame.astype(int) - np.array(colour[:3]) * 255).sum(axis=2) < 120)
        assert legs.sum() > 20  # the body is in the frame
        middles.append(np.nonzero(legs)[1].mean())
        assert frame[:6].mean() < 150  # the dark band of the time and distance, over a white sky
    # the legs stay within a few pixels of one place in the frame as the body goes 9.9 ul (a camera
    # that stayed where the body started sees them cross 25 of the 160 pixels)
    assert max(middles) - min(middles) < 15 and all(60 < m < 100 for m in middles)
    # the text differs from frame to frame (time and distance change), the scene below it too
    assert not np.array_equal(shot.frames[1][:10], shot.frames[2][:10])


def test_a_problem_without_a_body_is_refused_before_any_simulation(tmp_path):
    problem = bypass_problem(8, 2)
    with pytest.raises(InputError, match="no body to film"):
        film(problem, np.zeros(10))
    with pytest.raises(InputError, match="no body to film"):
        animate(problem, np.zeros(10), tmp_path / "a.gif")
    assert list(tmp_path.iterdir()) == []


def test_bad_settings_are_refused():
    problem = make_problem(1, SimConfig(max_steps=10))
    with pytest.raises(InputError, match="every 0"):
        film(problem, np.zeros(60), every=0)
    with pytest.raises(InputError, match="camera width"):
        Camera(width=8)


def test_animate_writes_the_film_and_refuses_a_bad_path_before_simulating(tmp_path, monkeypatch):
    problem = make_problem(1, SimConfig(max_steps=60))
    genome = np.random.default_rng(0).uniform(-1, 1, 60)
    shot = animate(problem, genome, tmp_path / "w.gif", every=10, camera=SMALL)
    assert (tmp_path / "w.gif").stat().st_size > 0
    assert shot.evaluation.fitness == problem.evaluate(genome).fitness

    def no_simulation(*args, **kwargs):
        raise AssertionError("simulated")

    monkeypatch.setattr(Simulator, "run", no_simulation)
    for bad in (tmp_path / "w.avi", tmp_path / "missing" / "w.gif"):
        with pytest.raises(InputError, match="cannot write"):
            animate(problem, genome, bad)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["w.gif"]
