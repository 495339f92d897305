import itertools

import numpy as np
import pytest

from evolve import Lineage, SerialExecutor
from landscape import InputError
from tests.evolve.helpers import BIPED, GA, SYNTHETIC, evolve_store


@pytest.fixture(scope="module")
def lineage(tmp_path_factory):
    path = tmp_path_factory.mktemp("lin") / "s.db"
    evolve_store(path, SerialExecutor(SYNTHETIC), problem=SYNTHETIC, runs=2)
    with Lineage(path) as lin:
        yield lin


def test_runs_and_generation_stats(lineage):
    runs = lineage.runs()
    assert runs["run"].tolist() == [0, 1] and (runs["generations_completed"] == GA.generations).all()
    stats = lineage.generation_stats(1)
    assert stats["generation"].tolist() == list(range(GA.generations + 1))
    assert (stats["best"] >= stats["mean"]).all() and stats["best"].is_monotonic_increasing
    with pytest.raises(InputError, match="no run 5"):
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
    with pytest.raises(InputError, match="no individual"):
        lineage.individual(10**6)


def test_real_walkers_are_found_by_their_logged_gait(tmp_path):
    """Rows edited into walkers are found, fittest first; near misses and other runs are not."""
    import json
    import sqlite3

    path = tmp_path / "w.db"
    evolve_store(path, SerialExecutor(BIPED), runs=2)
    with Lineage(path) as lin:
        assert lin.real_walkers(0).empty  # these short random evaluations never walk
        max_steps = lin.physics(0)["max_steps"]
        (a, b, c, d) = lin.individuals(0)["id"].tolist()[:4]
        other = lin.individuals(1)["id"].iloc[0]
    gait = {"touchdowns_left": 3, "touchdowns_right": 3, "alternating_touchdowns": 5,
            "single_support_share": 0.5, "steps_upright": max_steps, "lowest_com_height": 9.0}
    edits = [(a, 12.0, gait), (b, 20.0, gait), (c, 30.0, {**gait, "alternating_touchdowns": 3}),
             (d, 3.0, gait), (other, 40.0, gait)]
    con = sqlite3.connect(path)
    with con:
        for ident, fitness, g in edits:
            con.execute("UPDATE individuals SET fitness = ?, steps = ?, gait = ? WHERE id = ?",
                        (fitness, max_steps, json.dumps(g), int(ident)))
    con.close()
    with Lineage(path) as lin:
        walks = lin.real_walkers(0)
    assert walks["id"].tolist() == [b, a] and walks["fitness"].tolist() == [20.0, 12.0]
    assert (walks["alternating_touchdowns"] == 5).all()


def test_morphological_improvements_are_the_fitter_mutants_with_a_body_mutation(tmp_path):
    from evolve import GAConfig

    path = tmp_path / "syn.db"
    evolve_store(path, SerialExecutor(SYNTHETIC), problem=SYNTHETIC, ga=GAConfig.scaled(30, generations=10))
    with Lineage(path) as lin:
        found = lin.morphological_improvements(0)
        expected = []
        for row in lin.individuals(0).itertuples():
            if row.origin != "mutation":
                continue
            child = lin.individual(int(row.id))
            parent = lin.individual(int(child.parent1))
            kinds = [m[1] for m in child.mutations]
            if child.fitness > parent.fitness and "morphology" in kinds:
                expected.append((child.id, parent.id, child.fitness - parent.fitness, kinds.count("morphology")))
    expected.sort(key=lambda e: (-e[2], e[0]))
    assert [(r.child, r.parent, r.body_mutations) for r in found.itertuples()] == [(c, p, b) for c, p, _, b in expected]
    assert np.allclose(found["gain"], [g for _, _, g, _ in expected]) and len(found) > 0
