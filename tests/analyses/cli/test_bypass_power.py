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
