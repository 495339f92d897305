"""The one evaluation path: cache and executors, exact, one simulation per distinct genome, refusals."""

import contextlib

import numpy as np
import pytest

from evolve import EvaluationCache, Evaluator, Lineage, SerialExecutor, Where, cache_path_for, open_store
from evolve.cache import problem_key
from landscape import FunctionProblem, GenomeLayout, InputError, Locus, SimConfig, make_problem, rugged_problem
from tests.evolve.helpers import SYNTHETIC, count_evaluations, evolve_store


def test_each_distinct_genome_is_simulated_once_and_comes_back_exact(tmp_path):
    problem = rugged_problem(4, 1)
    calls = count_evaluations(problem)
    rng = np.random.default_rng(0)
    a, b, c = (problem.layout.random(rng) for _ in range(3))
    with Evaluator(problem, tmp_path / "c.db", batch=2) as ev:
        first = ev.evaluate([a, b, a, c, b])
        assert len(calls) == 3 and ev.simulated == 3 and ev.from_cache == 0
    assert [e.fitness for e in first] == [problem.function(g) for g in (a, b, a, c, b)]
    with Evaluator(problem, tmp_path / "c.db") as again:  # a new process would find them in the file
        got = again.evaluate([c, a])
        assert len(calls) == 3 and again.from_cache == 2
    assert [e.fitness.hex() for e in got] == [first[3].fitness.hex(), first[0].fitness.hex()]


def test_the_biped_round_trips_through_the_cache_with_its_gait_and_path(tmp_path):
    problem = make_problem(2, SimConfig(max_steps=80))
    g = problem.layout.random(np.random.default_rng(1))
    cache = EvaluationCache(tmp_path / "c.db")
    with Evaluator(problem, cache) as ev:
        plain = ev.evaluate([g])[0]
        path = ev.evaluate([g], trajectory=True)[0]
        assert ev.simulated == 2  # the stored evaluation had no path, so the path was simulated once
        again = ev.evaluate([g], trajectory=True)[0]
        assert ev.simulated == 2
    direct = problem.evaluate(g, trajectory=True)
    for e in (plain, path, again):
        assert (e.fitness.hex(), e.steps, e.halt, e.gait) == (direct.fitness.hex(), direct.steps, direct.halt,
                                                             direct.gait)
    assert np.array_equal(again.trajectory, direct.trajectory)
    cache.close()


def test_a_pool_gives_the_same_bits_and_starts_only_when_something_is_missing(tmp_path):
    genomes = [SYNTHETIC.layout.random(np.random.default_rng(i)) for i in range(40)]
    with Evaluator(SYNTHETIC, tmp_path / "c.db") as serial:
        want = [e.fitness.hex() for e in serial.evaluate(genomes)]
    with Evaluator(SYNTHETIC, tmp_path / "c.db", where=Where(workers=2)) as cached:
        assert [e.fitness.hex() for e in cached.evaluate(genomes)] == want
        assert cached._executor is None  # everything came from the cache: no worker started
    with Evaluator(SYNTHETIC, where=Where(workers=2)) as pool:
        assert [e.fitness.hex() for e in pool.evaluate(genomes)] == want and pool.simulated == 40


def test_logged_evaluations_seed_the_cache(tmp_path):
    store = tmp_path / "s.db"
    evolve_store(store, SerialExecutor(SYNTHETIC), problem=SYNTHETIC)
    with Lineage(store) as lin:
        inds = [lin.individual(int(i)) for i in lin.individuals()["id"][:5]]
        with Evaluator(lin.rebuild(0), cache_path_for(store)) as ev:
            ev.seed([i.genome for i in inds], [i.evaluation for i in inds])
            assert [e.fitness for e in ev.evaluate([i.genome for i in inds])] == [i.fitness for i in inds]
            assert ev.simulated == 0


def test_problem_key_depends_on_the_physics_and_refuses_what_cannot_be_rebuilt():
    assert problem_key(make_problem(2).describe()) != problem_key(make_problem(2, SimConfig(max_steps=99)).describe())
    assert problem_key(make_problem(2).describe()) == problem_key(make_problem(2).describe())
    layout = GenomeLayout((Locus("x", "control", -1.0, 1.0),))
    anonymous = FunctionProblem(lambda g: float(g[0]), layout, name="anon")
    with pytest.raises(InputError, match="cannot be cached"):
        Evaluator(anonymous)


def test_foreign_files_are_refused_and_left_alone(tmp_path):
    junk = tmp_path / "junk.db"
    junk.write_bytes(b"not sqlite" * 20)
    with pytest.raises(InputError, match="not an SQLite database"):
        EvaluationCache(junk)
    assert junk.read_bytes() == b"not sqlite" * 20
    store = tmp_path / "runs.db"
    open_store(store, mode="create").close()
    with pytest.raises(InputError, match=r"is not an evaluation cache .application 'landscape-lineage'.; pass another"):
        EvaluationCache(store)
    with pytest.raises(InputError, match=r"is not a landscape lineage store .application 'landscape-evaluation"):
        cache = tmp_path / "c.db"
        EvaluationCache(cache).close()
        open_store(cache, mode="read")
    assert cache_path_for(tmp_path / "runs.db") == tmp_path / "runs.cache.db"


def test_a_subspace_of_what_cannot_be_rebuilt_is_not_cached_either():
    from landscape import freeze

    layout = GenomeLayout((Locus("x", "control", -1.0, 1.0), Locus("y", "control", -1.0, 1.0)))
    anonymous = FunctionProblem(lambda g: float(g.sum()), layout, name="anon")
    frozen = freeze(anonymous, [0], [0.0])
    assert frozen.describe()["factory"] is None
    with pytest.raises(InputError, match="cannot be cached"):
        Evaluator(frozen)


class _Recorder(SerialExecutor):
    """A serial executor that records how it was stopped."""

    def __init__(self, problem, stops):
        super().__init__(problem)
        self.stops = stops

    def close(self):
        self.stops.append("close")

    def terminate(self):
        self.stops.append("terminate")


@pytest.mark.parametrize(("error", "stop"), [(None, "close"), (RuntimeError, "terminate"),
                                             (KeyboardInterrupt, "terminate")])
def test_an_evaluator_left_on_an_error_kills_its_workers_and_one_left_normally_lets_them_finish(error, stop):
    stops = []

    class Here(Where):
        def start(self, problem):
            return _Recorder(problem, stops)

    with pytest.raises(error) if error else contextlib.nullcontext(), Evaluator(SYNTHETIC, where=Here()) as ev:
        ev.evaluate([SYNTHETIC.layout.random(np.random.default_rng(0))])
        if error:
            raise error
    assert stops == [stop]


def test_evaluators_keep_one_evaluator_a_problem_description_and_close_them_together(tmp_path):
    from evolve.evaluator import Evaluators

    one, same, other = rugged_problem(4, 1), rugged_problem(4, 1), rugged_problem(4, 1, k=5)
    genome = one.layout.random(np.random.default_rng(0))
    cache = EvaluationCache(tmp_path / "c.db")
    with Evaluators(cache) as evaluators:
        first = evaluators(one)
        assert evaluators(same) is first and evaluators(other) is not first  # by description, not by object
        assert first.evaluate([genome])[0].fitness == one.evaluate(genome).fitness
        assert evaluators(same).evaluate([genome]) and first.simulated == 1 and first.from_cache == 1
    assert cache.get(problem_key(one.describe()), genome) is not None  # the shared cache stays open, its owner's
    cache.close()
