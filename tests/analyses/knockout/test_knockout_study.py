"""The knockout study: its settings are the flags' defaults, it plans itself, and it reads each store once."""

import pytest

from analyses.cli.main import build_parser, main
from analyses.cli.settings import settings_of
from analyses.knockout.knockout_study import KnockoutSettings, KnockoutStudy
from analyses.knockout.study import knockout_events, mutants
from evolve.cache import MEMORY, EvaluationCache
from evolve.evaluator import Evaluator
from evolve.executors import Where
from evolve.lineage import Lineage
from landscape.errors import InputError


@pytest.fixture(scope="module")
def stores(tmp_path_factory):
    """Two small evolutions of two multilinear landscapes, one with a body of two genes."""
    folder = tmp_path_factory.mktemp("kostudy")
    out = []
    for name, spec in (("a.db", "multilinear:n_control=6,n_morphology=2,seed=3"),
                       ("b.db", "multilinear:n_control=5,n_morphology=1,seed=4")):
        assert main(["evolve", "--problem", spec, "--runs", "2", "--population", "10", "--generations", "3",
                     "--mutations", "3", "--workers", "1", "--db", str(folder / name)]) == 0
        out.append(str(folder / name))
    return out


def test_the_settings_are_the_flags_defaults(stores):
    args = build_parser().parse_args(["knockout", stores[0], "--mutants"])
    assert settings_of(KnockoutSettings, args, selection="mutants") == KnockoutSettings(selection="mutants")
    args = build_parser().parse_args(["knockout", stores[0], "--individual", "12", "--max-subset-edits", "3"])
    assert settings_of(KnockoutSettings, args, selection="individual") == KnockoutSettings(
        selection="individual", individual=12, max_subset_edits=3)
    help_text = build_parser()._subparsers._group_actions[0].choices["knockout"].format_help()
    assert f"(default {KnockoutSettings.max_subset_edits};" in help_text
    for bad in ({"selection": "everyone"}, {"individual": 3}, {"max_subset_edits": 17}):
        with pytest.raises(InputError):
            KnockoutSettings(**bad)


def test_each_store_is_opened_once_and_the_plan_counts_what_the_run_evaluates(stores, monkeypatch):
    names = []
    for store in stores:
        with Lineage(store) as lin:
            names.append(lin.problem(0)["name"])
    opened, init = [], Lineage.__init__

    def counted(self, path):
        opened.append(str(path))
        init(self, path)

    monkeypatch.setattr(Lineage, "__init__", counted)
    study = KnockoutStudy.read(stores, KnockoutSettings(selection="mutants"))
    assert opened == stores

    def refuse(*_):
        raise AssertionError("a store was opened after the study read it")

    monkeypatch.setattr(Lineage, "__init__", refuse)
    plan = study.plan(Where(workers=1))
    result = study.run(Where(workers=1), cache=MEMORY, report=True)
    assert {e.store for e in result.events} == set(stores) and result.report is not None
    assert plan.command == "knockout" and plan.bound == "at most"
    assert plan.evaluations == sum(e.knockout.evaluations for e in result.events) > 0
    assert result.report.fig5 is result.fig5 and result.report.synthetic == tuple(sorted(names))
    assert [c.path for c in result.caches] == [MEMORY, MEMORY]


def test_the_study_knocks_out_as_knockout_events_does(stores):
    result = KnockoutStudy.read(stores[:1], KnockoutSettings(selection="mutants")).run(Where(workers=1),
                                                                                        cache=MEMORY)
    cache = EvaluationCache(MEMORY)
    with Lineage(stores[0]) as lin:
        events = knockout_events(lin, mutants(lin), lambda problem: Evaluator(problem, cache))
    cache.close()
    assert [e.to_dict() for e in result.events] == [e.to_dict() for e in events]
    assert result.report is None and result.fig5 is None and result.units == ("",)


def test_the_studys_refusals(stores, tmp_path):
    with pytest.raises(InputError, match="initial population"):
        KnockoutStudy.read(stores[:1], KnockoutSettings(selection="individual", individual=0))
    with pytest.raises(InputError, match="one store"):
        KnockoutStudy.read(stores, KnockoutSettings(selection="individual", individual=12))
    empty = KnockoutStudy.read(stores[:1], KnockoutSettings(selection="mutants", run_set=1))
    assert all(not s.children for s in empty.stores)
    with pytest.raises(InputError, match="no events to plot or report"):
        empty.run(Where(workers=1), cache=MEMORY, fig5=True)


def test_the_command_plans_with_dry_run_and_writes_nothing(stores, tmp_path, capsys):
    from tests.analyses.helpers import run

    outputs = ["--cache", str(tmp_path / "c.db"), "--report", str(tmp_path / "r"), "--out", str(tmp_path / "e.csv")]
    code, out, err = run(capsys, "knockout", *stores, "--improvements", "--workers", "1", "--dry-run", *outputs)
    study = KnockoutStudy.read(stores, KnockoutSettings())
    expected = study.plan(Where(workers=1)).evaluations
    assert code == 0 and out == "" and not list(tmp_path.iterdir())
    assert f"landscape knockout: plan: at most {expected:,} evaluations" in err and expected > 0
