"""The budget advisor: its counts against what small runs really spend, its timing, its warnings, its lines.

Planned over spent, as checked here: random walks, LON samples by rounded genes and the GA's
individuals exactly 1; bypass detections (both searches) between 1 and 4 on these synthetic
problems; adaptive and ridge walks, knockouts and the landscape report (whose ridge walks are
counted at their patience a step) at least 1, since a climb may end at its first optimum and no
factor bounds them from above.
"""

import json
import re

import numpy as np
import pytest
from scipy import stats

from analyses.budget import (
    Part,
    Plan,
    advise,
    groups_warning,
    least_group,
    least_pairs,
    make_plan,
    pairs_warning,
    render,
    time_problem,
    walk_evaluations,
)
from analyses.bypass.detector import detect
from analyses.bypass.path import PathSettings, detection_evaluations
from analyses.cli.main import main
from evolve.evaluator import Evaluator
from evolve.executors import Where
from evolve.lineage import Lineage
from landscape.synthetic import bypass_family_peaks, bypass_family_problem, bypass_problem
from tests.analyses.helpers import run

PLAN = re.compile(r"^landscape (\S+): plan: (exactly|at most|about) ([\d,]+) evaluations, (.*)$", re.M)


def planned(err):
    """The command, bound and planned evaluations of the one plan line on stderr."""
    found = PLAN.findall(err)
    assert len(found) == 1, err
    command, bound, n, _ = found[0]
    return command, bound, int(n.replace(",", ""))


class Counting:
    """A problem that counts its evaluations (the timing must be the only caller here)."""

    def __init__(self, seconds=0.0):
        self.calls, self.seconds = 0, seconds
        self.inner = bypass_problem(2, 1)
        self.layout = self.inner.layout

    def evaluate(self, genome, **_):
        import time

        self.calls += 1
        time.sleep(self.seconds)
        return self.inner.evaluate(genome)


def test_timing_evaluates_a_few_genomes_directly_and_stops_early():
    p = Counting()
    seconds, n = time_problem(p)
    assert n == p.calls == 3 and seconds is not None and seconds >= 0
    genomes = [p.layout.random(np.random.default_rng(i)) for i in range(10)]
    _, n = time_problem(p, genomes, most=2)
    assert n == 2 and p.calls == 5
    slow = Counting(0.05)
    seconds, n = time_problem(slow, within=0.01)  # the first one already spent it
    assert n == slow.calls == 1 and seconds >= 0.05


def test_a_genome_that_fails_is_not_timed():
    class Bad:
        layout = bypass_problem(1, 1).layout

        def evaluate(self, genome, **_):
            raise ValueError("no")

    p = Bad()
    assert time_problem(p) == (None, 0)
    plan = make_plan("walks", [Part(p, 10)], Where())
    assert plan.seconds is None and plan.estimate is None and "not timed" in render(plan)[0]


def test_the_plan_weights_each_part_and_divides_by_the_workers():
    fast, slow = Counting(0.0), Counting(0.01)
    plan = make_plan("x", [Part(fast, 100), Part(slow, 100), Part(slow, 0)], Where(workers=2),
                     warnings=[None, "too few"])
    assert plan.evaluations == 200 and plan.timed == 6 and plan.workers == 2 and plan.warnings == ("too few",)
    assert 0.005 <= plan.seconds <= 0.05 and plan.overhead > 0  # the default trial: an evaluator's own work
    assert plan.estimate == pytest.approx(200 * (plan.seconds / 2 + plan.overhead))
    assert make_plan("x", [Part(fast, 5)], Where(dask_workers=3)).workers == 3
    with pytest.raises(ValueError):
        make_plan("x", [], Where(), bound="roughly")


def test_render_is_one_line_and_one_a_warning(capsys):
    plan = Plan("bypass", 12_345, "about", 0.02, 3, "the pairs' stored genomes", 2,
                ("warning: below the validated budget", "3 pairs: too few"))
    lines = render(plan)
    assert lines[0] == ("landscape bypass: plan: about 12,345 evaluations, about 2 min 03 s on 2 workers (20 ms an "
                        "evaluation, timed on 3 of the pairs' stored genomes; not counted)")
    assert lines[1:] == ["landscape bypass: warning: below the validated budget",
                         "landscape bypass: warning: 3 pairs: too few"]
    own = render(Plan("walks", 10_000, "exactly", 1e-4, 3, "random genomes", 1, overhead=7e-4))[0]
    assert "about 8 s on 1 worker (0.1 ms an evaluation" in own and "and 0.7 ms of the study's own work each" in own
    assert "up to about" in render(Plan("walks", 10_000, "at most", 0.01, 3, "random genomes", 1))[0]
    assert "under 1 s" in render(Plan("walks", 10, "exactly", 1e-5, 3, "random genomes", 1))[0]
    advise("walks", [Part(Counting(), 0)], Where())  # nothing to do: nothing printed
    out, err = capsys.readouterr()
    assert out == "" and err == ""


def test_the_tests_minimum_sizes_come_from_the_exact_p_values():
    assert least_pairs() == 5 and least_group() == 3
    # cross-checks: every one of n differences positive gives the exact one-sided p 2**-n
    for n in (4, 5):
        assert stats.wilcoxon(np.arange(1, n + 1), alternative="greater").pvalue == pytest.approx(2.0 ** -n)
    assert stats.mannwhitneyu([4, 5, 6], [1, 2, 3], alternative="greater").pvalue == pytest.approx(1 / 20)
    assert pairs_warning(5) is None and "below 5 pairs" in pairs_warning(4) and "0.0625" in pairs_warning(4)
    assert pairs_warning(1) is None  # no test is run at all, and the command says so
    assert groups_warning(3, 3) is None and groups_warning(2, 5) is None  # 1/21 <= 0.05
    assert "3 against 3" in groups_warning(2, 2) and "0.167" in groups_warning(2, 2)
    assert groups_warning(1, 9) is None


@pytest.mark.parametrize("kind", ["random", "adaptive", "ridge"])
@pytest.mark.parametrize("batch", [1, 3])
def test_walk_counts_bound_what_walks_spend(kind, batch):
    from analyses.walks.steps import GaussianStep
    from analyses.walks.study import WalkSettings, run_walks

    p = bypass_problem(4, 2)
    rng = np.random.default_rng(0)
    starts = [(f"r{i}", p.layout.random(rng)) for i in range(3)]
    s = WalkSettings(kind=kind, step=GaussianStep(0.05), length=30, patience=8, budget=120, batch=batch)
    spent = [w.evaluations for w, _ in run_walks(p, starts, s)]
    each = walk_evaluations(kind, s.length, s.budget, s.patience, s.batch)
    assert max(spent) <= each
    if kind == "random":
        assert spent == [each] * 6


@pytest.mark.parametrize("search", ["body", "random"])
def test_detection_counts_bound_what_detections_spend(search):
    cases = [(bypass_problem(2, 1), *(bypass_problem(2, 1).layout.random(np.random.default_rng(i)) for i in (1, 2)))]
    family = bypass_family_problem(kind="ridge", seed=0)
    cases.append((family, *bypass_family_peaks(family)))
    for problem, a, b in cases:
        for budget in (60, 200):
            with Evaluator(problem, ":memory:") as ev:
                d = detect(ev, a, b, replicates=2, settings=PathSettings(budget=budget), search=search)
            plan = sum(detection_evaluations(budget, 2))
            assert d.evaluations <= plan <= 4 * d.evaluations, (budget, d.evaluations, plan)


def test_cli_plans_against_what_each_command_spent(capsys, tmp_path):
    db = tmp_path / "s.db"
    code, _, err = run(capsys, "evolve", "--problem", "bypass:n_control=3", "--runs", "2", "--population", "8",
                       "--generations", "3", "--db", str(db), "--workers", "1")
    with Lineage(db) as lin:
        born = len(lin.individuals())
    assert code == 0 and planned(err) == ("evolve", "at most", born) and "random genomes" in err
    code, _, err = run(capsys, "evolve", "--db", str(db), "--resume", "--generations", "5", "--workers", "1")
    with Lineage(db) as lin:
        more = len(lin.individuals()) - born
    assert code == 0 and planned(err) == ("evolve", "at most", more) and "the runs' bests so far" in err

    code, out, err = run(capsys, "walks", "--store", str(db), "--final-bests", "--length", "12", "--json",
                         "--workers", "1")
    data = json.loads(out)  # stdout is the JSON alone
    assert planned(err) == ("walks", "exactly", sum(w["evaluations"] for w in data["walks"]))
    assert "of the walks' starts" in err

    code, out, err = run(capsys, "knockout", str(db), "--improvements", "--json", "--workers", "1")
    cache = json.loads(out)["cache"]
    assert code == 0 and planned(err)[2] >= cache["simulated"] + cache["from_cache"] > 0

    code, out, err = run(capsys, "bypass", str(db), "--final-bests", "--budget", "60", "--json", "--workers", "1")
    data = json.loads(out)
    _, bound, n = planned(err)
    assert bound == "about" and data["evaluations"] <= n <= 4 * data["evaluations"]
    # a problem that is not a simulation reads the smooth family's budgets (the follow search's 2,961 a path)
    assert "warning: 60 evaluations a path x 3 replicates is below the 2961 x 3 the power curve validated for the " \
           "follow search" in err
    assert sum("warning" in line for line in err.splitlines()) == 1  # one pair: no test, nothing to warn of

    code, out, err = run(capsys, "lon", "--problem", "bypass:n_control=8", "--runs", "3", "--budget", "200",
                         "--out", str(tmp_path / "lon"), "--json", "--workers", "1")
    data = json.loads(out)
    assert planned(err) == ("lon", "at most", sum(r["evaluations"] for r in data["spaces"]))


def test_a_move_no_space_can_take_is_refused_before_the_plan(capsys, tmp_path):
    from tests.analyses.helpers import one_line_error

    for command in ("lon", "report-networks"):
        code = main([command, "--problem", "bypass:n_control=3", "--runs", "2", "--budget", "50", "--out",
                     str(tmp_path / command), "--workers", "1"])
        err = capsys.readouterr().err
        assert code == 2 and one_line_error(err) and "replacement step of 6 loci" in err, err
        assert not (tmp_path / command).exists()


def test_the_landscape_report_plans_above_what_it_spends(capsys, tmp_path):
    db = tmp_path / "s.db"
    assert main(["evolve", "--problem", "bypass:n_control=3", "--runs", "4", "--population", "8", "--generations",
                 "4", "--db", str(db), "--workers", "1"]) == 0
    capsys.readouterr()
    code, _, err = run(capsys, "report-landscape", str(db), "--out", str(tmp_path / "r"), "--walks", "2", "--length",
                       "10", "--grid", "5", "--budget", "60", "--replicates", "2", "--improvements", "3",
                       "--workers", "1")
    summary = json.loads((tmp_path / "r" / "summary.json").read_text())
    spent = sum(c["simulations"] for c in summary["costs"])
    assert code == 0 and spent <= planned(err)[2]  # ridge walks counted at 50 tries a step: no factor above
    tested = [t["pairs"] for g in summary["landscapes"]["single start"]["groups"].values()
              for t in g.get("bypass", {}).values()]
    assert "below the 790 x 3 the power curve validated for the body search" in err  # the smooth family's
    assert "chaotic twin" not in err  # a problem that is not a simulation
    assert tested == [3] and "3 pairs of bypass verdicts in problem bypass-3c1m: a one-sided Wilcoxon" in err



def test_compare_warns_when_its_test_cannot_reject_and_keeps_its_output(capsys, tmp_path):
    code, out, err = run(capsys, "compare", "--runs", "2", "--population", "6", "--generations", "1", "--steps",
                         "10", "--db", str(tmp_path / "c.db"), "--workers", "1")
    assert code == 0 and planned(err) == ("compare", "at most", 2 * 2 * (6 + 3))
    assert "warning: 2 against 2 runs a set: a one-sided Mann-Whitney test cannot reach p <= 0.05" in err
    assert "plan:" not in out and "warning" not in out and "run set 1" in out


@pytest.mark.parametrize("command", ["report-landscape", "report-networks"])
def test_a_report_that_will_refuse_its_landscapes_prints_no_plan(capsys, tmp_path, command):
    from tests.analyses.helpers import one_line_error

    db = tmp_path / "s.db"
    assert main(["evolve", "--problem", "bypass:n_control=8", "--population", "6", "--generations", "1", "--db",
                 str(db), "--workers", "1"]) == 0
    capsys.readouterr()
    argv = [str(db)] if command == "report-landscape" else ["--problem", "bypass:n_control=8", "--runs", "2"]
    code = main([command, *argv, "--starts", "1,3", "--out", str(tmp_path / "r"), "--workers", "1"])
    err = capsys.readouterr().err
    assert code == 2 and one_line_error(err) and "no starts" in err and not (tmp_path / "r").exists(), err
