"""The same genome gives the same fitness to the last bit: twice, in another order, in another process."""

import json
import subprocess
import sys

import numpy as np

from landscape.biped.config import SimConfig
from landscape.biped.problem import make_problem


def _genomes(problem, n=4, seed=21):
    rng = np.random.default_rng(seed)
    return [problem.layout.random(rng) for _ in range(n)]


def _bits(e):
    return (e.fitness.hex(), e.steps, e.halt, e.gait)


def test_repeat_and_reorder_are_bit_exact(problems):
    for n in (2, 4):
        p = problems[n]
        gs = _genomes(p)
        first = [_bits(p.evaluate(g)) for g in gs]
        again = [_bits(p.evaluate(g)) for g in reversed(gs)][::-1]
        assert first == again
        assert len({b[0] for b in first}) == len(gs)  # distinct genomes, distinct fitnesses


def test_another_problem_instance_and_another_process_agree(problems):
    p = problems[2]
    gs = _genomes(p)
    here = [p.evaluate(g).fitness.hex() for g in gs]
    fresh = make_problem(2)
    assert [fresh.evaluate(g).fitness.hex() for g in gs] == here
    code = (
        "import json, sys, numpy as np\n"
        "from landscape.biped.problem import make_problem\n"
        "gs = json.loads(sys.stdin.read())\n"
        "p = make_problem(2)\n"
        "print(json.dumps([p.evaluate(np.array(g)).fitness.hex() for g in gs]))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], input=json.dumps([g.tolist() for g in gs]),
                         capture_output=True, text=True, check=True)
    assert json.loads(out.stdout.strip().splitlines()[-1]) == here


def test_trajectory_ends_where_fitness_says():
    p = make_problem(1, SimConfig(max_steps=300))
    g = _genomes(p, 1)[0]
    e = p.evaluate(g, trajectory=True)
    assert e.trajectory.shape == (e.steps + 1, 3)
    assert e.trajectory[-1, 1] - e.trajectory[0, 1] == e.fitness
    # the gait summary's lowest centre of mass (our kinematics) against pybullet's link states
    assert abs(e.gait.lowest_com_height - e.trajectory[:, 2].min()) < 1e-4
