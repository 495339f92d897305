import dataclasses
import json
import sqlite3

import numpy as np
import pytest

from evolve import GAConfig, SerialExecutor, create_runs, evolve_run, open_store
from evolve.records import blob_to_genome
from landscape import SimConfig, StartPose, make_problem
from landscape.biped.starts import lower_median, start_poses
from landscape.evaluation import Evaluation

SHORT = SimConfig(max_steps=300)


def _ev(fitness, steps=10):
    return Evaluation(fitness=fitness, steps=steps, halt="fallen")


def test_starts_are_standing_then_symmetric_leans():
    assert start_poses(SHORT) == [None]
    poses = start_poses(dataclasses.replace(SHORT, starts=4, start_lean=0.002))
    assert poses[0] is None
    assert [p.lean for p in poses[1:]] == [0.002, -0.002, 0.004]


def test_lower_median_picks_the_middle_or_the_worse_and_breaks_ties_by_start():
    evs = [_ev(3.0, 1), _ev(1.0, 2), _ev(2.0, 3)]
    assert lower_median(evs) is evs[2]
    assert lower_median(evs[:2]) is evs[1]
    tied = [_ev(1.0, 1), _ev(1.0, 2), _ev(5.0, 3)]
    assert lower_median(tied) is tied[1]
    with pytest.raises(ValueError, match="at least one"):
        lower_median([])


@pytest.mark.parametrize("bad", [{"starts": 0}, {"start_lean": 0.0}, {"start_lean": 0.5},
                                 {"starts": 5, "start_lean": 0.06}])
def test_bad_start_settings_are_refused(bad):
    with pytest.raises(ValueError, match="start"):
        dataclasses.replace(SHORT, **bad)


def test_one_start_is_the_plain_simulation_to_the_bit():
    problem = make_problem(2, SHORT)
    g = np.random.default_rng(8).uniform(-1, 1, len(problem.layout))
    direct = problem.simulator.run(problem.morphology(g), problem.controller(g))
    got = problem.evaluate(g)
    assert (got.fitness.hex(), got.steps, got.halt, got.gait) == (direct.fitness.hex(), direct.steps, direct.halt,
                                                                 direct.gait)


def test_three_starts_score_the_median_start_with_its_own_steps_and_gait():
    cfg = dataclasses.replace(SHORT, starts=3, start_lean=0.01)
    problem = make_problem(2, cfg)
    single = make_problem(2, SHORT)
    rng = np.random.default_rng(3)
    differed = 0
    for _ in range(4):
        g = rng.uniform(-1, 1, len(problem.layout))
        each = [single.evaluate(g)] + [single.evaluate(g, start=StartPose(lean=s * 0.01)) for s in (1, -1)]
        middle = sorted(each, key=lambda e: e.fitness)[1]
        got = problem.evaluate(g)
        assert (got.fitness, got.steps, got.halt, got.gait) == (middle.fitness, middle.steps, middle.halt, middle.gait)
        differed += len({e.fitness for e in each}) == 3
    assert differed >= 2  # the starts really are different trajectories


def test_an_evolution_with_three_starts_replays_from_its_store(tmp_path):
    cfg = dataclasses.replace(SimConfig(max_steps=120), starts=3)
    problem = make_problem(2, cfg)
    path = tmp_path / "s.db"
    con = open_store(path, mode="create")
    for r in create_runs(con, 1, seed=5, problem=problem.describe(), ga=GAConfig.scaled(8, generations=2)):
        evolve_run(con, r, problem.layout, SerialExecutor(problem))
    con.close()
    con = sqlite3.connect(path)
    stored = json.loads(con.execute("SELECT problem FROM runs").fetchone()[0])
    assert stored["args"]["config"]["starts"] == 3
    rebuilt = make_problem(2, SimConfig.from_dict(stored["args"]["config"]))
    rows = con.execute("SELECT genome, fitness, steps, halt FROM individuals ORDER BY id DESC LIMIT 5").fetchall()
    for blob, fitness, steps, halt in rows:
        e = rebuilt.evaluate(blob_to_genome(blob))
        assert (e.fitness, e.steps, e.halt) == (fitness, steps, halt)
