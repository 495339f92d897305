"""``bench --part simulation --engines``: both engines on the same genomes, alternated, the work exact."""

import json

import numpy as np
import pytest

from tests.analyses.helpers import run

pytest.importorskip("mujoco", reason="the mujoco extra is not installed (pip install 'landscape[mujoco]')")


def test_both_engines_are_timed_on_the_same_genomes_and_count_their_own_steps(capsys):
    from landscape import SimConfig, make_problem

    code, out, _ = run(capsys, "bench", "--part", "simulation", "--genomes", "2", "--repeats", "2", "--steps", "80",
                       "--seed", "3", "--engines", "pybullet,mujoco", "--json")
    data = json.loads(out)["simulation"]
    assert code == 0 and [b["problem"] for b in data["benches"]] == ["biped-set2 (pybullet)", "biped-set2 (mujoco)"]
    for bench, engine in zip(data["benches"], ("pybullet", "mujoco"), strict=True):
        problem = make_problem(2, SimConfig(max_steps=80, engine=engine))
        rng = np.random.default_rng(3)
        assert bench["steps"] == sum(problem.evaluate(problem.layout.random(rng)).steps for _ in range(2))
        assert bench["ratio"] > 0 and bench["build_ms"] > 0
        assert bench["cpu_loop_us"] > 0 and bench["cpu_physics_us"] > 0 and bench["cpu_build_ms"] > 0
        assert bench["cpu_ratio"] == pytest.approx(bench["cpu_physics_us"] / bench["cpu_loop_us"], rel=0.5)
    assert data["loop_ratio"][0] == 1.0 and data["physics_ratio"][1] > 0 and data["evaluation_ratio"][1] > 0
