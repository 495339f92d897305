"""The bad-input sweep covers every command with 300+ cases and judges each by the house rule."""

from analyses.cli.badinput import CHECKS, judge, sweep
from analyses.cli.badinput_cases import cases, registered_commands
from analyses.cli.main import COMMANDS


def test_the_cases_cover_every_command():
    argvs = cases()
    assert len(argvs) >= 300
    names = set(registered_commands())
    assert len(names) >= len(COMMANDS) and names <= {a[0] for a in argvs if a}


def test_a_case_fails_each_check_it_breaks():
    before = {"s.db": "h1"}
    good = judge(("runs", "x.db"), 2, "landscape runs: error: no such store\n", "", before, before, 0.1)
    assert good.failed == ()
    bad = judge(("walks",), 0, "Traceback (most recent call last):\nboom\n", "rows", before,
                {"s.db": "h2", "out": "dir"}, 0.1)
    assert bad.failed == CHECKS and "changed: s.db" in bad.stderr and "new: out" in bad.stderr


def test_the_sweep_of_one_command_passes():
    outcomes = sweep(only="runs")
    assert len(outcomes) >= 8 and all(not o.failed for o in outcomes), [o for o in outcomes if o.failed]
