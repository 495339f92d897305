"""Small evolutions for the evolve tests, and a whole-store comparison.

``SYNTHETIC`` (a rugged landscape, microseconds an evaluation) serves every test of the GA and
the store that is not about the biped; ``BIPED`` (run set 2, 120 steps) serves the biped's
exactness and identity tests.
"""

import sqlite3

from evolve import GAConfig, create_runs, evolve_run, open_store
from evolve.store import content_rows
from landscape import SimConfig, make_problem, rugged_problem

BIPED = make_problem(2, SimConfig(max_steps=120))
SYNTHETIC = rugged_problem(8, 2, k=3)
GA = GAConfig.scaled(12, generations=4)


def evolve_store(path, executor, *, problem=BIPED, runs=1, seed=7, ga=GA):
    con = open_store(path, mode="create")
    for r in create_runs(con, runs, seed=seed, problem=problem.describe(), ga=ga):
        evolve_run(con, r, problem.layout, executor)
    con.close()


def dump(path):
    con = sqlite3.connect(path)
    out = content_rows(con)
    con.close()
    return out


def count_evaluations(problem):
    """Makes ``problem.evaluate`` count its calls; returns the list that grows by one a call."""
    calls = []
    evaluate = problem.evaluate

    def counted(genome, **kwargs):
        calls.append(1)
        return evaluate(genome, **kwargs)

    problem.evaluate = counted
    return calls


def tiny_study(seeds: str = "[1]") -> str:
    """A study file of one set of a rugged problem, 12 genomes and 4 generations a run, of ``seeds``."""
    return f"""
[study]
name = "tiny"
archive = "archive"
work = "work"

[protocol]
population = 12
generations = 4

[sets.a]
problem = {{factory = "rugged", args = {{n_control = 8, k = 3}}}}
seeds = {seeds}
"""
