"""The command contract: exact flag names, and a Ctrl-C that says what it lost and how --cache keeps it."""

import sqlite3

import pytest

from analyses.cli.main import build_parser
from tests.analyses.helpers import run


def test_a_flag_is_taken_only_by_its_exact_name(capsys):
    with pytest.raises(SystemExit) as exc:
        build_parser().parse_args(["walks", "--walk", "3"])
    err = capsys.readouterr().err
    assert exc.value.code == 2 and "unrecognized arguments: --walk 3" in err
    assert build_parser().parse_args(["walks", "--walks", "3"]).walks == 3


def test_every_command_refuses_abbreviations():
    parser = build_parser()
    commands = next(a for a in parser._actions if a.dest == "command").choices
    for name, sub in commands.items():
        assert not sub.allow_abbrev, name


def _interrupt(*_args, **_kwargs):
    raise KeyboardInterrupt


WALK = ["walks", "--problem", "bypass", "--walks", "2", "--length", "30", "--workers", "1"]


def test_ctrl_c_without_cache_says_the_evaluations_are_lost_and_names_cache(capsys, monkeypatch):
    monkeypatch.setattr("analyses.walks.walks_study.spread", _interrupt)  # after the walks, before any output
    code, out, err = run(capsys, *WALK)
    assert code == 130 and out == ""
    assert "in memory only and are lost" in err and "pass --cache FILE" in err


def test_ctrl_c_with_cache_keeps_the_evaluations_and_a_rerun_simulates_none(capsys, monkeypatch, tmp_path):
    cache = tmp_path / "c.db"
    monkeypatch.setattr("analyses.walks.walks_study.spread", _interrupt)
    code, _, err = run(capsys, *WALK, "--cache", str(cache))
    assert code == 130 and f"kept in {cache}" in err and "--cache FILE" not in err
    with sqlite3.connect(cache) as con:
        kept = con.execute("SELECT COUNT(*) FROM evaluations").fetchone()[0]
    assert kept > 2 * 31  # the walks finished: their distinct genomes, over both spaces
    monkeypatch.undo()
    from analyses.budget.free import FreeProblem
    from evolve.evaluator import Evaluator

    calls, simulate = [], Evaluator._simulate

    def counted(self, genomes, trajectory):
        if not isinstance(self.problem, FreeProblem):  # the plan's trial of the walks' own work is not the walks'
            calls.append(genomes)
        return simulate(self, genomes, trajectory)

    monkeypatch.setattr(Evaluator, "_simulate", counted)  # a rerun simulates nothing
    code, out, _ = run(capsys, *WALK, "--cache", str(cache))
    assert code == 0 and not calls and "bypass" in out


def test_ctrl_c_of_a_command_without_cache_says_nothing_was_kept(capsys, monkeypatch, tmp_path):
    store = tmp_path / "s.db"
    assert run(capsys, "evolve", "--problem", "bypass", "--population", "10", "--generations", "1", "--workers", "1",
               "--db", str(store))[0] == 0
    monkeypatch.setattr("analyses.cli.lineage.format_steps", _interrupt)  # as imported there
    code, _, err = run(capsys, "lineage", str(store), "--individual", "12")
    assert code == 130 and "nothing it computed was kept" in err and "--cache" not in err


def test_walks_settings_come_from_one_dataclass_and_dry_run_stops_after_the_plan(capsys, tmp_path):
    from analyses.cli.settings import settings_of
    from analyses.walks.walks_study import WalksSettings

    args = build_parser().parse_args(["walks", "--problem", "bypass"])
    assert settings_of(WalksSettings, args) == WalksSettings()  # no flag: the dataclass's defaults, all of them
    args = build_parser().parse_args(["walks", "--problem", "bypass", "--kind", "ridge", "--share", "0.5"])
    assert settings_of(WalksSettings, args) == WalksSettings(kind="ridge", share=0.5)
    help_text = build_parser()._subparsers._group_actions[0].choices["walks"].format_help()
    assert f"(default {WalksSettings.length})" in help_text and f"(default {WalksSettings.patience})" in help_text
    code, out, err = run(capsys, *WALK, "--dry-run", "--csv", str(tmp_path / "w"), "--cache", str(tmp_path / "c.db"))
    assert code == 0 and out == "" and "landscape walks: plan: exactly 124 evaluations" in err
    assert not list(tmp_path.iterdir())  # nothing written: no walk, no cache


def test_the_walks_plan_counts_the_studys_own_work(capsys):
    """On a cheap problem the walks' own work is most of their time: the plan's estimate holds it."""
    from analyses.walks.walks_study import WalksSettings, WalksStudy, random_starts
    from evolve.executors import Where
    from landscape.registry import rebuild

    problem = rebuild({"factory": "bypass", "args": {}})
    study = WalksStudy(problem, random_starts(problem, 2, 0), WalksSettings(length=300))
    plan = study.plan(Where(workers=1))
    assert plan.evaluations == 2 * 2 * 301 and plan.overhead > 0
    assert plan.estimate == pytest.approx(plan.evaluations * (plan.seconds + plan.overhead))


def test_evolve_and_compare_dry_runs_plan_and_write_nothing(capsys, tmp_path):
    store = tmp_path / "s.db"
    evolve = ["evolve", "--problem", "bypass", "--population", "10", "--generations", "2", "--workers", "1"]
    code, out, err = run(capsys, *evolve, "--runs", "3", "--db", str(store), "--dry-run")
    assert code == 0 and out == "" and not list(tmp_path.iterdir())
    assert "plan: at most 60 evaluations" in err and "of the study's own work each" in err
    assert run(capsys, *evolve, "--db", str(store))[0] == 0
    before = store.read_bytes()
    code, _, err = run(capsys, *evolve, "--db", str(store), "--dry-run")
    assert code == 2 and "already exists" in err
    code, _, err = run(capsys, "evolve", "--db", str(store), "--resume", "--generations", "4", "--dry-run")
    assert code == 0 and "plan: at most 10 evaluations" in err  # 2 generations more of 5 children
    assert store.read_bytes() == before and sorted(p.name for p in tmp_path.iterdir()) == ["s.db"]
    code, out, err = run(capsys, "compare", "--run-sets", "1,2", "--runs", "2", "--population", "10",
                         "--generations", "1", "--steps", "20", "--db", str(tmp_path / "c.db"), "--dry-run")
    assert code == 0 and out == "" and "landscape compare: plan: at most 60 evaluations" in err
    assert "warning" in err and not (tmp_path / "c.db").exists()  # 2 runs a set: the test cannot reject


@pytest.mark.parametrize("command", [
    ["project", "{db}", "--plane", "0,1,2", "--grid", "5"],
    ["lon", "--problem", "bypass", "--runs", "2", "--budget", "50", "--kick", "replace:2"],
    ["report-landscape", "{db}", "--walks", "1", "--length", "5"],
    ["report-networks", "--stores", "{db}", "--runs", "2", "--budget", "50", "--kick", "replace:2"],
])
def test_every_command_that_plans_stops_after_the_plan_with_dry_run(capsys, tmp_path, command):
    db = tmp_path / "s.db"
    assert run(capsys, "evolve", "--problem", "bypass", "--population", "10", "--generations", "2", "--workers", "1",
               "--db", str(db))[0] == 0
    out_dir = tmp_path / "out"
    argv = [a.format(db=db) for a in command] + ["--out", str(out_dir), "--workers", "1", "--dry-run"]
    code, out, err = run(capsys, *argv)
    assert code == 0 and out == "", err
    assert f"landscape {command[0]}: plan:" in err and not out_dir.exists()


def test_smoothing_plans_and_stops_with_dry_run(capsys, tmp_path):
    from analyses.walks.smoothing import SmoothingSettings

    db = tmp_path / "s.db"
    assert run(capsys, "evolve", "--run-set", "2", "--population", "6", "--generations", "1", "--steps", "60",
               "--workers", "1", "--db", str(db))[0] == 0
    capsys.readouterr()
    args = build_parser().parse_args(["smoothing", str(db)])
    from analyses.cli.settings import settings_of

    assert settings_of(SmoothingSettings, args) == SmoothingSettings()
    code, out, err = run(capsys, "smoothing", str(db), "--starts", "1,3", "--neighbours", "2", "--workers", "1",
                         "--dry-run", "--cache", str(tmp_path / "c.db"))
    assert code == 0 and out == "" and "landscape smoothing: plan: at most 12 evaluations" in err  # 1 x 3 x (1 + 3)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.db"]
