"""The two reports plan themselves: their counts are their own runs', on synthetic problems."""

import numpy as np
import pytest

from analyses.lon.sample import LonSettings
from analyses.report.landscape_study import LandscapeReportStudy, LandscapeSettings
from analyses.report.networks import NetworkReportStudy, NetworkSettings
from analyses.walks.steps import ReplaceStep
from evolve.executors import Where
from landscape.errors import InputError
from landscape.synthetic import bypass_problem, rugged_problem
from tests.analyses.helpers import run

HERE = Where(workers=1)


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    from analyses.cli.main import main

    db = tmp_path_factory.mktemp("plans") / "s.db"
    assert main(["evolve", "--problem", "bypass:n_control=3", "--runs", "3", "--population", "8", "--generations",
                 "3", "--db", str(db), "--workers", "1"]) == 0
    return str(db)


def test_the_landscape_plan_bounds_what_its_run_spends_and_counts_each_random_walk(store):
    settings = LandscapeSettings(walks=2, length=10, grid=5, budget=60, replicates=2, improvements=3)
    study = LandscapeReportStudy((store,), settings)
    plan = study.plan(HERE)
    said: list[tuple[str, int]] = []
    result = study.run(HERE, progress=lambda name, n: said.append((name, n)))
    assert sum(n for _, n in said) == plan.evaluations  # the progress's total and ETA are the plan's
    assert [name.split(": ")[-1] for name, _ in said][:3] == ["random walks", "ridge walks", "plane"]
    spent = {c.analysis.split(": ")[-1]: c.evaluations for c in result.costs()}
    assert plan.command == "report-landscape" and plan.bound == "about"
    assert sum(spent.values()) <= plan.evaluations
    # one more random start: one random walk more in each of the two spaces, 11 evaluations each
    more = LandscapeReportStudy((store,), LandscapeSettings(**{**settings.__dict__, "walks": 3})).plan(HERE)
    assert more.evaluations - plan.evaluations == 2 * 11
    assert spent["random walks"] == (2 + 3) * 2 * 11  # two random starts and three final bests, two spaces
    from analyses.bypass.validated import budget_warning

    # the power curve's word on this budget first, the smooth family's for a problem that is not a simulation
    assert plan.warnings[0] == budget_warning(60, 2, "body", landscape="smooth")


def test_the_landscape_plan_refuses_what_its_run_refuses(store):
    with pytest.raises(InputError, match="has no starts to smooth over"):
        LandscapeReportStudy((store,), LandscapeSettings(starts=(1, 3))).plan(HERE)
    with pytest.raises(InputError, match="--budget 0: expected at least 1 evaluation a path"):
        LandscapeSettings(budget=0)


def test_the_network_plan_is_what_its_lons_spend(tmp_path):
    problem = bypass_problem(3)
    settings = NetworkSettings(lon=LonSettings(runs=2, budget=120, kick=ReplaceStep(2)), precisions=(1,),
                               resamples=20)
    body = ("a body", problem.layout.random(np.random.default_rng(1)))
    study = NetworkReportStudy(problem, settings, body=body)
    plan = study.plan(HERE)
    assert plan.evaluations == 3 * 2 * 120 and plan.bound == "at most"  # three spaces, two runs of 120
    report = study.run(HERE, cache=str(tmp_path / "c.db"))
    assert sum(space.evaluations for space in report.landscapes[1].study.spaces) == plan.evaluations


def test_the_network_plan_refuses_before_any_work():
    problem = bypass_problem(3)
    with pytest.raises(InputError, match="replacement step of 6 loci"):
        NetworkReportStudy(problem).plan(HERE)  # the default kick replaces 6 loci; the control space has 3
    with pytest.raises(InputError, match="has no starts"):  # before the move, as the run refuses it
        NetworkReportStudy(problem, NetworkSettings(starts=(1, 3))).plan(HERE)
    kick = NetworkSettings(lon=LonSettings(runs=2, budget=50, kick=ReplaceStep(2)), starts=(1, 3))
    with pytest.raises(InputError, match="no morphological locus"):
        NetworkReportStudy(rugged_problem(3, 0), kick).plan(HERE)


def test_a_dry_run_of_a_landscape_the_run_refuses_is_refused_in_one_line(capsys, store, tmp_path):
    from tests.analyses.helpers import one_line_error

    for argv in (["report-landscape", store], ["report-networks", "--problem", "bypass:n_control=8", "--runs", "2"]):
        code, out, err = run(capsys, *argv, "--starts", "1,3", "--out", str(tmp_path / "r"), "--workers", "1",
                             "--dry-run")
        assert code == 2 and out == "" and one_line_error(err) and "no starts" in err, err
