"""``landscape bypass-power`` end to end on a small family, and its bad input."""

import json

import pytest

from tests.analyses.helpers import one_line_error, run

SMALL = "n_control=16,n_morphology=2,peak_width=0.3"


def test_a_small_power_curve_is_written_and_printed(capsys, tmp_path):
    out = tmp_path / "power"
    code, text, _ = run(capsys, "bypass-power", "--family", SMALL, "--seeds", "2", "--budgets", "4000",
                        "--detector", "new", "--out", str(out), "--json")
    data = json.loads(text)
    assert code == 0 and data["validated"] == {"new": 4000} and data["seeds"] == [0, 1]
    (point,) = data["points"]
    assert point["detection"] == 1.0 and point["false_bypass"] == 0.0 and point["seeds"] == 2
    saved = json.loads((out / "power.json").read_text())
    assert len(saved["trials"]) == 6 and saved["points"] == data["points"]
    assert (out / "power.png").stat().st_size > 0
    rows = (out / "trials.csv").read_text().splitlines()
    assert len(rows) == 1 + 6 and rows[0].startswith("detector,budget,kind,seed,verdict")
    code, text, _ = run(capsys, "bypass-power", "--family", SMALL, "--seeds", "1", "--first-seed", "5", "--budgets",
                        "3000", "--detector", "new", "--kinds", "none", "--out", str(tmp_path / "none"))
    assert code == 0 and "false bypass" in text and "not tried" in text  # no bypass member: no detection rate
    (point,) = json.loads((tmp_path / "none" / "power.json").read_text())["points"]
    assert point["detection"] is None and point["false_bypass"] == 0.0


@pytest.mark.parametrize(("argv", "fragment"), [
    (["--detector", "older"], "--detector"),
    (["--kinds", "tunnel"], "--kinds"),
    (["--budgets", "0"], "--budgets"),
    (["--seeds", "0"], "--seeds"),
    (["--family", "n_control"], "--family"),
])
def test_bad_flags_are_one_line(capsys, argv, fragment):
    with pytest.raises(SystemExit) as exit_:
        run(capsys, "bypass-power", *argv)
    err = capsys.readouterr().err
    assert exit_.value.code == 2 and one_line_error(err) and fragment in err, err


@pytest.mark.parametrize(("argv", "fragment"), [
    (["--budgets", "100"], "a budget of 100 evaluations a detection"),
    (["--family", "n_control=abc"], "n_control"),
    (["--family", "seed=3"], "kind and seed are what the power curve varies"),
    (["--family", "colour=3"], "colour"),
])
def test_bad_values_are_one_line_and_write_nothing(capsys, tmp_path, argv, fragment):
    out = tmp_path / "never"
    code, _, err = run(capsys, "bypass-power", *argv, "--out", str(out))
    assert code == 2 and one_line_error(err) and fragment in err, err
    assert not out.exists()


def _trial(detector, budget, kind, seed, verdict, right):
    return {"detector": detector, "budget": budget, "kind": kind, "seed": seed, "verdict": verdict, "right": right,
            "evaluations": budget - 10, "relative": 0.0, "low": None, "high": None}


def test_collect_puts_earlier_runs_in_one_table_and_draws_each_case_at_its_largest_budget(capsys, tmp_path):
    curves = {"bent": {"family": {"bend": 0.3}, "trials": [
                  _trial("follow", b, "ridge", s, "bypass" if s or b == 20000 else "no bypass (barrier in both)",
                         bool(s or b == 20000)) for b in (5000, 20000) for s in range(2)]
                  + [_trial("follow", b, "control", s, "bypass", False) for b in (5000, 20000) for s in range(2)]},
              "plain": {"family": {}, "trials": [_trial("new", 20000, "ridge", 0, "bypass", True)]},
              # a piece of the first curve run apart: its seed 2 is pooled with it, its seed 0 (again) counted once
              "more": {"family": {"bend": 0.3}, "trials": [_trial("follow", 20000, "ridge", s, "bypass", True)
                                                           for s in (0, 2)]}}
    folders = []
    for name, curve in curves.items():
        (tmp_path / name).mkdir()
        (tmp_path / name / "power.json").write_text(json.dumps(curve))
        folders.append(str(tmp_path / name))
    code, text, _ = run(capsys, "bypass-power", "--collect", *folders, "--out", str(tmp_path / "cases"))
    assert code == 0 and "right  1/2" in text and "right  3/3" in text and "false  2/2" in text
    rows = (tmp_path / "cases" / "cases.csv").read_text().splitlines()
    assert rows[0].startswith("case,kind,detector,budget") and len(rows) == 1 + 5
    assert (tmp_path / "cases" / "cases.png").stat().st_size > 0
    assert (tmp_path / "cases" / "curves.png").stat().st_size > 0  # bend=0.3 was measured at two budgets

    from analyses.bypass.power_cases import largest_budgets

    data = json.loads((tmp_path / "cases" / "cases.json").read_text())["rows"]
    drawn = largest_budgets(data)
    assert sorted((r["case"], r["kind"], r["budget"]) for r in drawn) == [
        ("bend=0.3", "control", 20000), ("bend=0.3", "ridge", 20000), ("defaults", "ridge", 20000)]
    code, _, err = run(capsys, "bypass-power", "--collect", str(tmp_path / "nowhere"), "--out", str(tmp_path / "no"))
    assert code == 2 and one_line_error(err) and "no power.json" in err and not (tmp_path / "no").exists()


def test_settings_come_from_one_dataclass_and_dry_run_stops_after_the_plan(capsys, tmp_path):
    from analyses.bypass.power_study import PowerSettings
    from analyses.cli.main import build_parser
    from analyses.cli.settings import settings_of

    assert settings_of(PowerSettings, build_parser().parse_args(["bypass-power"])) == PowerSettings()
    args = build_parser().parse_args(["bypass-power", "--family", SMALL, "--detector", "new", "--budgets", "3000"])
    assert settings_of(PowerSettings, args) == PowerSettings(family={"n_control": 16, "n_morphology": 2,
                                                                     "peak_width": 0.3}, detectors=("new",),
                                                             budgets=(3000,))
    help_text = " ".join(build_parser()._subparsers._group_actions[0].choices["bypass-power"].format_help().split())
    assert "(default 20, at most 1,000)" in help_text and "(default 2000,5000,10000,20000)" in help_text
    out = tmp_path / "never"
    code, text, err = run(capsys, "bypass-power", "--family", SMALL, "--seeds", "2", "--budgets", "4000",
                          "--detector", "new", "--out", str(out), "--dry-run")
    assert code == 0 and text == "" and "landscape bypass-power: plan: about" in err and not out.exists()
    code, text, _ = run(capsys, "bypass-power", "--collect", str(tmp_path), "--dry-run")
    assert code == 2  # the folders are read (and refused) before a dry run stops


def test_collect_refuses_the_flags_of_a_run_rather_than_ignoring_them(capsys, tmp_path):
    code, out, err = run(capsys, "bypass-power", "--collect", str(tmp_path), "--seeds", "3", "--kinds", "ridge")
    assert code == 2 and one_line_error(err) and "--seeds, --kinds would set nothing" in err and out == ""
