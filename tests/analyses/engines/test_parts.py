"""The bypass part's pairs: as many on both engines, the fewer of the two, and none when one study has none."""

from dataclasses import dataclass
from types import SimpleNamespace

import pytest

from analyses.engines import parts
from analyses.engines.parts import bypass_evaluations, bypass_plans
from landscape.errors import InputError


@dataclass(frozen=True)
class FakeRunSet:
    """What the cut reads and replaces of a run set's plan."""

    pairs: tuple
    per_pair: tuple = (10, 2)
    budget: int = 2961


@dataclass(frozen=True)
class FakePlan:
    """What the cut reads and replaces of a plan."""

    run_sets: tuple
    settings: object = None


def _runs(paths):
    return SimpleNamespace(of=lambda label: [SimpleNamespace(path=p) for p in paths])


def test_both_engines_get_the_same_number_of_pairs_the_fewer_of_the_two(monkeypatch):
    found = {"a.lineage": 5, "b.lineage": 3}
    asked, searched = [], []

    def plan(stores, settings, *, where, timed):
        asked.append((settings.improvements, settings.finals, settings.budget, timed))
        searched.append((settings.starts, settings.measure_starts))
        return FakePlan((FakeRunSet(tuple(range(min(found[stores[0]], settings.improvements)))),))  # as it takes them

    monkeypatch.setattr(parts, "plan_bypass_test", plan)
    first, second = bypass_plans((_runs(["a.lineage"]), _runs(["b.lineage"])), ("2", "2"), 4, None)
    assert [len(p.run_sets[0].pairs) for p in (first, second)] == [3, 3] and first.run_sets[0].pairs == (0, 1, 2)
    assert asked == [(4, 0, None, False)] * 2  # improvements only, the validated budget, nothing timed (simulated)
    assert bypass_evaluations(first) == 3 * 12
    first, _ = bypass_plans((_runs(["a.lineage"]), _runs(["a.lineage"])), ("2", "2"), 2, None)
    assert len(first.run_sets[0].pairs) == 2 and asked[-1][0] == 2  # never more than asked for
    bypass_plans((_runs(["a.lineage"]), _runs(["b.lineage"])), ("2", "2"), 4, None, starts=5, measure_starts=15)
    assert searched[0] == (1, None) and searched[-1] == (5, 15)  # the starts reach test-bypass's settings


def test_no_pair_on_one_engine_is_no_bypass_part_and_other_refusals_pass_through(monkeypatch):
    def none(stores, settings, *, where, timed):
        raise InputError("no pair to test: no run set holds a body-editing best-so-far improvement or two runs")

    monkeypatch.setattr(parts, "plan_bypass_test", none)
    assert bypass_plans((_runs(["a"]), _runs(["b"])), ("2", "2"), 4, None) is None
    assert bypass_plans((_runs([]), _runs(["b"])), ("2", "2"), 4, None) is None

    def broken(stores, settings, *, where, timed):
        raise InputError("something else")

    monkeypatch.setattr(parts, "plan_bypass_test", broken)
    with pytest.raises(InputError, match="something else"):
        bypass_plans((_runs(["a"]), _runs(["b"])), ("2", "2"), 4, None)


def test_the_bypass_part_shows_its_pairs_as_they_are_searched_and_reads_a_journal_without_figures(
        tmp_path, capsys, monkeypatch):
    from analyses.bypass.journal import Journal
    from analyses.bypass.run_set_test import BypassTestSettings, plan_bypass_test
    from analyses.output.progress import PROGRESS_ENV
    from evolve.cache import EvaluationCache
    from tests.analyses.bypass.run_set_stores import peak_store

    monkeypatch.setenv(PROGRESS_ENV, "0")  # a line at every update
    plan = plan_bypass_test([str(peak_store(tmp_path, "ridge"))], BypassTestSettings(budget=400, replicates=2),
                            timed=False)
    journal, cache = Journal(tmp_path / "pairs.jsonl"), EvaluationCache(":memory:")
    first = parts.bypass_verdict(plan, cache, None, journal, progress=True)
    err = capsys.readouterr().err
    assert "pair 3 of 3" in err and "3/3 pairs (100 %)" in err, err
    again = parts.bypass_verdict(plan, cache, None, Journal(tmp_path / "pairs.jsonl"), progress=True)
    assert again.test == first.test and "pair/s" not in capsys.readouterr().err  # every pair read: no line
