"""A LON sampling holds its cache: the plan's pilots and the run share it, so nothing is simulated twice."""

import numpy as np
import pytest

from analyses.budget.free import FreeProblem
from analyses.lon.sampling import LonSampling, SamplingSettings
from evolve.cache import EvaluationCache
from evolve.evaluator import Evaluator
from evolve.executors import Where
from landscape.subspace import freeze_morphology
from landscape.synthetic import bypass_problem

HERE = Where(workers=1)


@pytest.fixture
def simulated(monkeypatch):
    """The genomes simulated (the plan's trial on a free problem left out), in order."""
    calls, simulate = [], Evaluator._simulate

    def counted(self, genomes, trajectory):
        if not isinstance(self.problem, FreeProblem):
            calls.extend(genomes)
        return simulate(self, genomes, trajectory)

    monkeypatch.setattr(Evaluator, "_simulate", counted)
    return calls


def _sampling(**kwargs):
    problem = bypass_problem(4, 2)
    spaces = {"full": problem, "control": freeze_morphology(problem)}
    return LonSampling(spaces, SamplingSettings(runs=2, budget=150, kick="replace:2", resamples=20), **kwargs)


def test_the_run_finds_the_pilots_evaluations_in_the_sampling_cache(simulated):
    fresh = _sampling().run(HERE)
    alone = len(simulated)
    simulated.clear()
    with _sampling().opened() as sampling:
        sampling.plan(HERE)
        piloted = len(simulated)
        study = sampling.run(HERE)
    assert 0 < piloted < alone  # the pilots climbed a first climb a space
    assert len(simulated) == alone  # pilots and run together simulate what the run alone does
    assert [r.evaluations for r in study.spaces] == [r.evaluations for r in fresh.spaces]


def test_a_cache_file_keeps_the_sample_and_a_rerun_simulates_nothing(simulated, tmp_path):
    path = tmp_path / "c.db"
    with _sampling(cache=str(path)).opened() as sampling:
        assert isinstance(sampling.cache, EvaluationCache)
        sampling.plan(HERE)
        sampling.run(HERE)
    assert simulated and path.exists()
    simulated.clear()
    _sampling(cache=str(path)).run(HERE)
    assert simulated == []


def test_the_spaces_are_built_in_order_and_the_body_is_read_only_when_reached():
    from analyses.lon.sampling import lon_spaces
    from landscape.errors import InputError
    from landscape.synthetic import rugged_problem

    problem, reads = bypass_problem(4, 2), []

    def body():
        reads.append(1)
        return 7, problem.layout.random(np.random.default_rng(0))

    spaces = lon_spaces(problem, ("control", "body", "full"), body)
    assert list(spaces) == ["control", "body-7", "full"] and reads == [1]
    assert len(spaces["control"].layout) == 4 and spaces["full"] is problem
    with pytest.raises(InputError, match="--space 'bogus'"):
        lon_spaces(problem, ("body", "bogus"), body)  # refused before the body is read
    with pytest.raises(InputError, match="add --store DB --body ID"):
        lon_spaces(problem, ("full", "body"))
    with pytest.raises(InputError, match="no morphological locus"):
        lon_spaces(rugged_problem(3, 0), ("full", "control"), body)
    assert reads == [1]
