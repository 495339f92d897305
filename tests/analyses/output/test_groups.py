"""Groups typed: a run set's number and a problem's name become RunSetGroup and ProblemGroup, named as before."""

import json

import pytest

from analyses.output.groups import ProblemGroup, RunSetGroup, group_of
from analyses.output.tables import group_name, group_order


def test_a_key_becomes_its_typed_group_and_back():
    assert group_of(2) == RunSetGroup(2) and group_of("bypass-2c1m") == ProblemGroup("bypass-2c1m")
    assert group_of(RunSetGroup(3)) == RunSetGroup(3)
    for key in (1, "funnels-2c0m"):
        assert group_of(key).key == key and json.loads(json.dumps(group_of(key).key)) == key


@pytest.mark.parametrize(("key", "name", "short", "label"), [
    (2, "run set 2", "set 2", "run set 2"),
    ("bypass-2c1m", "problem bypass-2c1m", "problem bypass-2c1m", "bypass-2c1m"),
])
def test_each_group_is_named_as_the_reports_named_it(key, name, short, label):
    g = group_of(key)
    assert (g.name, g.short, g.label) == (name, short, label)
    assert group_name(key) == group_name(g) == name


def test_run_sets_come_first_in_number_order_then_problems_by_name():
    keys = ["rugged", 10, "bypass", 2]
    assert sorted(keys, key=group_order) == [2, 10, "bypass", "rugged"]
    assert sorted(map(group_of, keys), key=group_order) == [RunSetGroup(2), RunSetGroup(10), ProblemGroup("bypass"),
                                                            ProblemGroup("rugged")]
