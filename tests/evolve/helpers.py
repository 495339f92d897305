"""Small evolutions for the evolve tests, and a whole-store comparison."""

import sqlite3

from evolve import GAConfig, ProblemSpec, create_runs, evolve_run, open_store
from evolve.store import content_rows
from landscape import SimConfig, make_problem

SPEC = ProblemSpec(make_problem, (2, SimConfig(max_steps=120)))
GA = GAConfig.scaled(12, generations=4)



def evolve_store(path, executor, *, runs=1, seed=7, ga=GA):
    con = open_store(path, mode="create")
    problem = SPEC.build()
    for r in create_runs(con, runs, run_set=2, seed=seed, problem=problem.describe(), ga=ga):
        evolve_run(con, r, problem.layout, executor)
    con.close()


def dump(path):
    con = sqlite3.connect(path)
    out = content_rows(con)
    con.close()
    return out
