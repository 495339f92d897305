import itertools

import numpy as np
import pytest

from evolve import Lineage, SerialExecutor, StoreError
from tests.evolve.helpers import GA, SPEC, evolve_store


@pytest.fixture(scope="module")
def lineage(tmp_path_factory):
    path = tmp_path_factory.mktemp("lin") / "s.db"
    evolve_store(path, SerialExecutor(SPEC), runs=2)
    with Lineage(path) as lin:
        yield lin


def test_runs_and_generation_stats(lineage):
    runs = lineage.runs()
    assert runs["run"].tolist() == [0, 1] and (runs["generations_completed"] == GA.generations).all()
    stats = lineage.generation_stats(1)
    assert stats["generation"].tolist() == list(range(GA.generations + 1))
    assert (stats["best"] >= stats["mean"]).all() and stats["best"].is_monotonic_increasing
    with pytest.raises(StoreError, match="no run 5"):
        lineage.generation_stats(5)


def test_best_and_ancestry(lineage):
    best = lineage.best(0)
    assert best.fitness == lineage.generation_stats(0)["best"].iloc[-1]
    line = lineage.ancestry(best.id)
    assert line[0].id == best.id and line[-1].origin == "initial"
    for child, parent in itertools.pairwise(line):
        assert child.parent1 == parent.id and child.generation > parent.generation
        if child.origin == "mutation":
            rebuilt = parent.genome.copy()
            for locus, _, old, new in child.mutations:
                assert rebuilt[locus] == old
                rebuilt[locus] = new
            assert np.array_equal(rebuilt, child.genome)
    with pytest.raises(StoreError, match="no individual"):
        lineage.individual(10**6)
