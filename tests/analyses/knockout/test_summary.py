"""What ``landscape knockout`` prints of a result: one line a run set, each with the unit the stores share."""

from analyses.knockout.edits import Knockout
from analyses.knockout.knockout_study import CacheUse, KnockoutResult, KnockoutSettings
from analyses.knockout.study import KnockoutEvent
from analyses.knockout.summary import cache_lines, knockout_json, knockout_lines


def _event(individual, run_set, gain):
    k = Knockout(parent_fitness=10.0, child_fitness=10.0 + gain, gain=gain, morphology_undone_fitness=10.0,
                 control_undone_fitness=10.0, morphology_part=gain / 2, control_part=gain / 2, interaction=0.0,
                 label="none", paper_morphology_contribution=gain, paper_control_contribution=0.0, morphology_edits=1,
                 control_edits=1, edits=(), interactions=None, evaluations=4)
    return KnockoutEvent("/nowhere/s.db", run_set, 0, 3, individual, "mutation", individual - 1, None, k)


def _result(units, settings=None):
    events = (_event(5, 1, 1.5), _event(9, 2, 2.5))
    return KnockoutResult(settings or KnockoutSettings(), events, (CacheUse("s.cache.db", 3, 5, "simulated"),), units)


def test_every_run_sets_line_states_the_unit_the_stores_share():
    lines = knockout_lines(_result(("ul",)))
    assert [line.split(",")[1] for line in lines] == [" total gain 1.50 ul", " total gain 2.50 ul"]
    assert all(" ul," not in line for line in knockout_lines(_result(("ul", "m"))))  # they differ: none stated


def test_one_childs_lines_json_and_caches():
    result = _result(("ul",), KnockoutSettings(selection="individual", individual=5))
    assert knockout_lines(result)[0].startswith("individual 5 (run 0, set 1, generation 3, mutation of 4)")
    data = knockout_json(result)
    assert data["individual"] == 5 and data["cache"] == {"path": "s.cache.db", "simulated": 3, "from_cache": 5}
    assert cache_lines(result) == ["cache s.cache.db: 3 genomes simulated, 5 found in the cache"]
    assert [s["events"] for s in knockout_json(_result(("ul",)))["summary"]] == [1, 1]
