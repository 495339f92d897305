"""A store written under an earlier default physics keeps it: it resumes and replays under its own.

The default became PGS-20 with 5 inner sweeps on 2026-12-17; stores of PGS-100 with one sweep (the
default before) store that physics, and a store of a time before ``solver_inner_iterations``
existed has no such key and reads it as 1 (``LEGACY_VALUES``).
"""

import json
import sqlite3

import numpy as np
import pytest

from evolve import GAConfig, SerialExecutor, create_runs, evolve_run, open_store
from evolve.lineage import Lineage
from evolve.runs import resume_targets
from landscape import SimConfig, make_problem
from landscape.registry import rebuild
from tests.evolve.helpers import dump

_OLD = SimConfig(max_steps=120, solver_iterations=100, solver_inner_iterations=1)
_GA = GAConfig.scaled(10, generations=3)


class _StopError(Exception):
    pass


def _stop_at_1(stats) -> None:
    if stats.generation == 1:
        raise _StopError


def _old_description() -> dict:
    """Run set 2 as a store of 2026-12-14 described it: no solver settings besides the iterations."""
    d = make_problem(2, _OLD).describe()
    for key in ("solver", "solver_inner_iterations", "solver_residual_threshold", "global_cfm", "servo_mode",
                "servo_damping"):
        d["args"]["config"].pop(key)
    return d


def test_the_new_default_differs_from_the_old_one():
    assert (SimConfig().solver_iterations, SimConfig().solver_inner_iterations) == (20, 5)
    assert rebuild(_old_description()).config == _OLD


def test_an_old_physics_store_resumes_under_its_own_physics_to_the_same_bits(tmp_path):
    straight, broken = tmp_path / "straight.db", tmp_path / "broken.db"
    for path in (straight, broken):
        con = open_store(path, mode="create")
        create_runs(con, 1, seed=3, problem=_old_description(), ga=_GA)
        con.close()
    problem = rebuild(_old_description())
    con = open_store(straight, mode="append")
    evolve_run(con, 0, problem.layout, SerialExecutor(problem))
    con.close()
    con = open_store(broken, mode="append")  # two generations, then stopped
    with pytest.raises(_StopError):
        evolve_run(con, 0, problem.layout, SerialExecutor(problem), on_generation=_stop_at_1)
    con.close()
    con = open_store(broken, mode="append")
    assert resume_targets(con) == [0]
    resumed = rebuild(json.loads(con.execute("SELECT problem FROM runs").fetchone()[0]))
    assert resumed.config.solver_iterations == 100 and resumed.config.solver_inner_iterations == 1
    evolve_run(con, 0, resumed.layout, SerialExecutor(resumed))
    con.close()
    assert dump(broken) == dump(straight)
    with Lineage(straight) as lin:
        best = lin.best(0)
        replayed = lin.rebuild(0).evaluate(best.genome)
        default = make_problem(2, SimConfig(max_steps=120)).evaluate(best.genome)
    assert replayed.fitness.hex() == best.fitness.hex()
    assert np.isfinite(default.fitness)
    with sqlite3.connect(straight) as raw:
        stored = json.loads(raw.execute("SELECT problem FROM runs").fetchone()[0])["args"]["config"]
    assert "solver_inner_iterations" not in stored
