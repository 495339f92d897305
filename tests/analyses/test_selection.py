"""One home for choosing individuals from stores, and the --run-set filter every reader takes (issue 23, item 10)."""

import pytest

from analyses.selection import choose, final_bests, open_lineage
from evolve.lineage import Lineage
from landscape.errors import InputError
from tests.analyses.helpers import one_line_error, run


@pytest.fixture(scope="module")
def two(tmp_path_factory):
    """The main job's kind of store, tiny: the biped's run sets 1 and 2 side by side, one run each."""
    from analyses.cli.main import main

    path = tmp_path_factory.mktemp("two") / "compare.db"
    assert main(["compare", "--runs", "1", "--population", "6", "--generations", "2", "--steps", "5",
                 "--workers", "1", "--db", str(path)]) == 0
    return path


def test_runs_of_two_run_sets_are_refused_together_with_the_flag_that_separates_them(two):
    with pytest.raises(InputError, match=r"different problems \(1, 2\); choose one with --run-set 1 or --run-set 2"):
        choose([two], final=True)


def test_the_run_set_filter_keeps_only_its_runs(two):
    chosen = choose([two], final=True, run_set=2)
    with Lineage(two) as lin:
        assert [i.id for _, i in chosen.individuals] == [b.id for b in final_bests(lin, 2)]
        assert all(lin.run_set(i.run) == 2 for _, i in chosen.individuals)
    assert len(chosen.problem.layout) == 63
    with open_lineage(two, 1) as lin:
        assert set(lin.runs()["run_set"]) == {1} and len(lin.evaluated_runs()) == 1


def test_an_id_of_another_run_set_and_a_filter_that_matches_nothing_are_refused(two):
    with Lineage(two) as lin:
        first = final_bests(lin, 1)[0].id
    with pytest.raises(InputError, match=f"individual {first} of .* is of run set 1, not --run-set 2"):
        choose([two], ids=[first], run_set=2)
    with pytest.raises(InputError, match="--run-set 3 matches no run"):
        choose([two], final=True, run_set=3)


def test_the_readers_of_stores_take_the_filter(capsys, two, tmp_path):
    code, out, _ = run(capsys, "runs", str(two), "--run-set", "2")
    rows = [line.split() for line in out.splitlines()[1:]]
    assert code == 0 and len(rows) == 1 and rows[0][1] == "2"
    code, out, err = run(capsys, "walks", "--store", str(two), "--final-bests", "--space", "full", "--length", "2",
                         "--workers", "1")
    assert code == 2 and one_line_error(err) and "--run-set 1 or --run-set 2" in err
    code, out, _ = run(capsys, "walks", "--store", str(two), "--final-bests", "--run-set", "2", "--space", "full",
                       "--length", "2", "--workers", "1")
    assert code == 0 and "biped-set2: 1 random walk" in out
    code, out, _ = run(capsys, "report-evolution", str(two), "--run-set", "1", "--out", str(tmp_path / "r"))
    assert code == 0 and "run set 1: 1 run," in out and "run set 2" not in out
    code, out, _ = run(capsys, "stn", str(two), "--run-set", "1", "--out", str(tmp_path / "s"))
    assert code == 0 and out.startswith("1 run, hypercube")


def test_bypass_chooses_from_the_main_job_store_by_run_set(capsys, two):
    code, _, err = run(capsys, "bypass", str(two), "--final-bests")
    assert code == 2 and one_line_error(err) and "--run-set 1 or --run-set 2" in err, err
    import argparse

    from analyses.cli.bypass import _individuals

    args = argparse.Namespace(db=[str(two)], pair=[], final_bests=True, improvements=None, run_set=2,
                              within_runs=None)
    with pytest.raises(InputError, match="no pair to test"):  # one run of set 2: one final best, no pair
        _individuals(args)
    from analyses.cli.main import main

    with pytest.raises(SystemExit) as e:
        main(["bypass", str(two), "--final-bests", "--budget", "100000000000"])
    err = capsys.readouterr().err
    assert e.value.code == 2 and one_line_error(err) and "above the 10,000,000 allowed" in err, err


@pytest.fixture(scope="module")
def climbing(tmp_path_factory):
    """A synthetic store with a body whose runs improve many times (3 runs, 12 generations)."""
    from analyses.cli.main import main

    path = tmp_path_factory.mktemp("climb") / "c.db"
    assert main(["evolve", "--problem", "rugged:n_control=20,n_morphology=10", "--runs", "3", "--population", "12",
                 "--generations", "12", "--db", str(path)]) == 0
    return path


def test_pairs_within_runs_are_one_per_best_so_far_improvement(climbing):
    from analyses.knockout.study import improvements
    from analyses.selection import best_so_far, within_run_pairs

    with Lineage(climbing) as lin:
        consecutive = within_run_pairs(lin, "consecutive")
        body = within_run_pairs(lin, "body")
        news = improvements(lin)
        assert [b.id for _, b in consecutive] == news and len(news) >= 3
        for a, b in consecutive:  # each new best with the one it replaced, in its run, fitter
            assert a.run == b.run and a.generation < b.generation and b.fitness > a.fitness
            assert lin.best(b.run, b.generation).id == b.id
        bests = {r: [i.id for i in best_so_far(lin, r)] for r in lin.evaluated_runs()}
        assert sum(len(v) - 1 for v in bests.values()) == len(news)
        assert body and len({b.id for _, b in body}) == len(body)  # no event twice
        morph = lin.rebuild(0).layout.morphology_loci
        for parent, child in body:
            assert child.id in news and child.parent1 == parent.id and child.fitness > parent.fitness
            assert (parent.genome[morph] != child.genome[morph]).any()
        def moved(i):
            ind = lin.individual(i)
            return (ind.genome[morph] != lin.individual(ind.parent1).genome[morph]).any()

        assert [c.id for _, c in body] == [b for b in news if moved(b)]
        mutants = [c for _, c in body if c.origin == "mutation"]
        assert all(any(k == "morphology" for _, k, _, _ in c.mutations) for c in mutants)
    chosen = choose([climbing], within="body")
    assert [(a.id, b.id) for _, a, b in chosen.pairs] == [(a.id, b.id) for a, b in body]


def test_an_unknown_kind_of_pair_within_runs_is_one_line(capsys, climbing):
    from analyses.cli.main import main

    with pytest.raises(SystemExit) as stop:
        main(["bypass", str(climbing), "--within-runs", "sideways"])
    err = capsys.readouterr().err
    assert stop.value.code == 2 and one_line_error(err) and "--within-runs" in err
    with Lineage(climbing) as lin, pytest.raises(InputError, match="expected one of body, consecutive"):
        from analyses.selection import within_run_pairs

        within_run_pairs(lin, "sideways")


def test_bypass_within_runs_gives_the_paired_effect_and_what_it_could_detect(capsys, climbing):
    import json

    code, out, _ = run(capsys, "bypass", str(climbing), "--within-runs", "consecutive", "--budget", "300",
                       "--replicates", "1", "--json")
    data = json.loads(out)
    n = data["test"]["pairs"]
    assert code == 0 and n >= 3 and all(p["run_a"] == p["run_b"] for p in data["pairs"])
    c = data["test"]["comparison"]
    assert c["pairs"] == n and c["alternative"] == "greater" and -1 <= c["r_rb"]["estimate"] <= 1
    assert c["rejected"] or c["detectable"] is None or 0 < c["detectable"] <= 1
    code, out, _ = run(capsys, "bypass", str(climbing), "--within-runs", "consecutive", "--budget", "300",
                       "--replicates", "1")
    import re

    line = next(x for x in out.splitlines() if x.startswith("frozen barrier > free barrier (paired): r_rb = "))
    assert code == 0 and re.search(r"; (rejected, \d+ nonzero pairs|not rejected, (smallest detectable r_rb at "
                                   r"\d+ nonzero pairs.*: \d\.\d\d|no r_rb is detectable at .*))$", line), line
    assert ("; rejected," in line) == c["rejected"]
