"""The evaluation cache: exact round trips, one simulation per distinct genome, refusals."""

import numpy as np
import pytest

from analyses.eval_cache import CachedEvaluator, EvaluationCache, cache_path_for, problem_key
from evolve.store import StoreError
from landscape import SimConfig, make_problem


def test_round_trip_is_exact_and_each_genome_is_simulated_once(tmp_path):
    problem = make_problem(2, SimConfig(max_steps=80))
    calls = []

    def evaluate_many(genomes):
        calls.append(len(genomes))
        return [problem.evaluate(g) for g in genomes]

    cache = EvaluationCache(tmp_path / "c.db")
    ev = CachedEvaluator(cache, problem.describe(), evaluate_many, batch=2)
    rng = np.random.default_rng(0)
    a, b, c = (problem.layout.random(rng) for _ in range(3))
    first = ev.evaluate([a, b, a, c, b])
    assert sum(calls) == 3 and ev.simulated == 3 and ev.from_cache == 0
    assert [e.fitness for e in first] == [problem.evaluate(g).fitness for g in (a, b, a, c, b)]
    again = CachedEvaluator(cache, problem.describe(), evaluate_many).evaluate([c, a])
    assert sum(calls) == 3 and [e.fitness.hex() for e in again] == [first[3].fitness.hex(), first[0].fitness.hex()]
    assert again[0].gait == first[3].gait and again[0].halt == first[3].halt and again[0].steps == first[3].steps
    with_path = problem.evaluate(a, trajectory=True)
    key = problem_key(problem.describe())
    assert cache.get(key, a, trajectory=True) is None
    cache.put(key, [a], [with_path])
    got = cache.get(key, a, trajectory=True)
    assert np.array_equal(got.trajectory, with_path.trajectory)
    cache.close()


def test_problem_key_depends_on_the_physics():
    assert problem_key(make_problem(2).describe()) != problem_key(make_problem(2, SimConfig(max_steps=99)).describe())
    assert problem_key(make_problem(2).describe()) == problem_key(make_problem(2).describe())


def test_foreign_files_are_refused(tmp_path):
    junk = tmp_path / "junk.db"
    junk.write_bytes(b"not sqlite" * 20)
    with pytest.raises(StoreError, match="not an evaluation cache"):
        EvaluationCache(junk)
    assert junk.read_bytes() == b"not sqlite" * 20
    assert cache_path_for(tmp_path / "runs.db") == tmp_path / "runs.cache.db"
