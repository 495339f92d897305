"""``bench --part slip`` and ``--part chaos`` on a small store: the counts and the steps are the store's own."""

import json

import numpy as np
import pytest

from analyses.bench.chaos import one_gene_step
from analyses.bench.slip import RunSlip, walker_counts
from landscape.biped.slip import FootSlip
from tests.analyses.helpers import one_line_error, run


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    from analyses.cli.main import main

    db = tmp_path_factory.mktemp("slip") / "runs.db"
    assert main(["evolve", "--run-set", "1", "--runs", "2", "--population", "6", "--generations", "1", "--steps",
                 "150", "--workers", "1", "--db", str(db)]) == 0
    return db


def test_the_slip_bench_probes_every_final_best_and_repeats_its_fitness(capsys, store):
    from evolve.lineage import Lineage

    code, out, _ = run(capsys, "bench", "--part", "slip", "--store", str(store), "--json")
    rows = json.loads(out)["slip"]
    with Lineage(store) as lin:
        bests = [lin.best(r).fitness for r in (0, 1)]
    assert code == 0 and [r["fitness"] for r in rows] == bests and all(r["loaded"] > 0 for r in rows)
    assert {r["label"] for r in rows} == {"run set 1"} and all(r["engine"] == "pybullet" for r in rows)
    code, out, _ = run(capsys, "bench", "--part", "slip", "--store", str(store))
    assert code == 0 and "| run set 1 | 2 |" in out


def test_walker_counts_apply_both_rules():
    still, skate = FootSlip((0.0,) * 10, (0.5,) * 10), FootSlip((5.0,) * 10, (0.5,) * 10)
    slips = [RunSlip("set1", "a", "pybullet", True, 20.0, still), RunSlip("set1", "b", "pybullet", True, 20.0, skate),
             RunSlip("set1", "c", "pybullet", False, 2.0, still), RunSlip("set2", "d", "mujoco", True, 9.0, skate)]
    assert walker_counts(slips) == {"set1": (3, 2, 1), "set2": (1, 1, 0)}
    assert walker_counts(slips, slip_speed=10.0) == {"set1": (3, 2, 2), "set2": (1, 1, 1)}


def test_the_chaos_bench_steps_around_each_final_best(capsys, store):
    code, out, _ = run(capsys, "bench", "--part", "chaos", "--store", str(store), "--neighbours", "2", "--json")
    (row,) = json.loads(out)["chaos"]
    assert code == 0 and row["engine"] == "pybullet" and row["bests"] == 2 and row["neighbours"] == 2
    assert 0 <= row["gaussian_median"] <= row["gaussian_max"] and 0 <= row["one_gene_median"] <= row["one_gene_max"]
    g = np.zeros(5)
    moved = one_gene_step(np.random.default_rng(0), g, 1e-4) - g
    assert np.count_nonzero(moved) == 1 and abs(moved).max() == pytest.approx(1e-4)


@pytest.mark.parametrize("part", ["slip", "chaos"])
def test_without_a_store_the_parts_say_so(capsys, part):
    code, _, err = run(capsys, "bench", "--part", part)
    assert code == 2 and one_line_error(err) and "--store" in err


@pytest.mark.parametrize("part", ["slip", "chaos"])
def test_a_store_of_another_problem_or_physics_given_is_refused_in_one_line(capsys, tmp_path, store, part):
    from analyses.cli.main import main

    other = tmp_path / "syn.db"
    assert main(["evolve", "--problem", "bypass:n_control=3", "--population", "8", "--generations", "1",
                 "--workers", "1", "--db", str(other)]) == 0
    capsys.readouterr()
    code, out, err = run(capsys, "bench", "--part", part, "--store", str(store), "--store", str(other))
    assert code == 2 and one_line_error(err) and "not the biped" in err and out == ""
    code, out, err = run(capsys, "bench", "--part", part, "--store", str(store), "--physics", "servo_force=40")
    assert code == 2 and one_line_error(err) and "its own physics" in err and out == ""
