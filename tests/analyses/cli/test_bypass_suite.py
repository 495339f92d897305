"""``landscape bypass-power --suite``: every case in one command, a folder a case, resumed by case, then collected."""

import json

import pytest

from analyses.bypass import power_suite
from analyses.bypass.power_suite import WIDENED, SuiteCase, SuiteSettings
from tests.analyses.helpers import one_line_error, run

SMALL = {"n_control": 16, "n_morphology": 2, "peak_width": 0.3}
TINY = (SuiteCase("ridge", SMALL, ("ridge", "none")), SuiteCase("bent", SMALL | {"bend": 0.1}, ("ridge",)))
ARGS = ("--suite", "tiny", "--seeds", "1", "--budgets", "3000", "--detector", "new")


@pytest.fixture(scope="module")
def tiny():
    with pytest.MonkeyPatch.context() as m:
        m.setitem(power_suite.SUITES, "tiny", TINY)
        yield


@pytest.fixture(scope="module")
def whole(tiny, tmp_path_factory):
    """The tiny suite run once, whole: its folder and what it printed."""
    import io
    from contextlib import redirect_stderr, redirect_stdout

    from analyses.cli.main import main

    out, text, err = tmp_path_factory.mktemp("suite") / "whole", io.StringIO(), io.StringIO()
    with redirect_stdout(text), redirect_stderr(err):
        assert main(["bypass-power", *ARGS, "--out", str(out)]) == 0
    return out, text.getvalue(), err.getvalue()


def _copy(source, target, names):
    for name in names:
        (target / name).mkdir(parents=True)
        for f in (source / name).iterdir():
            (target / name / f.name).write_bytes(f.read_bytes())


def test_every_case_is_written_then_collected_and_a_rerun_reads_them(capsys, tmp_path, whole):
    out, text, err = whole
    assert "2 cases (ridge, bent); 0 held" in err and "2 cases run" in text, err
    ridge = json.loads((out / "ridge" / "power.json").read_text())
    assert {t["kind"] for t in ridge["trials"]} == {"ridge", "none"} and ridge["family"] == SMALL
    assert json.loads((out / "bent" / "power.json").read_text())["family"] == SMALL | {"bend": 0.1}
    rows = json.loads((out / "collected" / "cases.json").read_text())["rows"]
    assert [(r["case"], r["kind"]) for r in rows] == [("n_control=16,n_morphology=2,peak_width=0.3", "ridge"),
                                                      ("n_control=16,n_morphology=2,peak_width=0.3", "none"),
                                                      ("n_control=16,n_morphology=2,peak_width=0.3,bend=0.1", "ridge")]
    again = tmp_path / "again"
    _copy(out, again, ("ridge", "bent"))
    (again / "ridge" / "power.png").unlink()  # a figure is derived: the rerun draws it again from power.json
    code, text, err = run(capsys, "bypass-power", *ARGS, "--out", str(again))
    assert code == 0 and "2 held" in err and "0 cases run" in text, err  # nothing run again
    assert (again / "ridge" / "power.png").stat().st_size > 0
    assert (again / "ridge" / "power.json").read_bytes() == (out / "ridge" / "power.json").read_bytes()
    assert (again / "collected" / "cases.csv").read_text() == (out / "collected" / "cases.csv").read_text()


def test_a_suite_killed_between_cases_runs_only_the_rest(capsys, tmp_path, whole):
    out, _, _ = whole
    cut = tmp_path / "cut"
    _copy(out, cut, ("ridge",))  # the first case written, the second never reached
    code, text, err = run(capsys, "bypass-power", *ARGS, "--out", str(cut))
    assert code == 0 and "1 held" in err and "1 cases run" in text, err
    assert (cut / "bent" / "trials.csv").read_text() == (out / "bent" / "trials.csv").read_text()  # the same bits
    assert (cut / "collected" / "cases.csv").read_text() == (out / "collected" / "cases.csv").read_text()


def test_a_case_written_under_other_settings_is_refused_and_kept(capsys, tmp_path, whole):
    kept = tmp_path / "kept"
    _copy(whole[0], kept, ("ridge",))
    before = (kept / "ridge" / "power.json").read_text()
    code, _, err = run(capsys, "bypass-power", *ARGS[:-4], "--budgets", "4000", "--detector", "new", "--out", str(kept))
    assert code == 2 and one_line_error(err) and "holds case ridge under other settings" in err and "budgets" in err
    assert (kept / "ridge" / "power.json").read_text() == before and not (kept / "bent").exists()
    (tmp_path / "other" / "ridge").mkdir(parents=True)
    code, _, err = run(capsys, "bypass-power", *ARGS, "--out", str(tmp_path / "other"))
    assert code == 2 and one_line_error(err) and "holds no power.json" in err
    for bad in ("[1, 2]", '{"trials": [{}]}', "\udcff"):  # not a curve; trials without fields; not UTF-8
        (tmp_path / "other" / "ridge" / "power.json").write_text(bad, errors="surrogateescape")
        code, _, err = run(capsys, "bypass-power", *ARGS, "--out", str(tmp_path / "other"))
        assert code == 2 and one_line_error(err) and "ridge" in err, (bad, err)


def test_a_case_written_under_other_defaults_is_refused(capsys, tmp_path, whole):
    kept = tmp_path / "kept"
    _copy(whole[0], kept, ("ridge",))
    curve = json.loads((kept / "ridge" / "power.json").read_text())
    curve["defaults"]["follow"]["sites"] = [0.5]  # as if written by a follow search of other rules
    (kept / "ridge" / "power.json").write_text(json.dumps(curve))
    code, _, err = run(capsys, "bypass-power", *ARGS, "--out", str(kept))
    assert code == 2 and one_line_error(err) and "default settings (another version of the code)" in err, err


def test_a_collected_folder_the_suite_did_not_write_is_refused_and_its_own_is_written_whole(capsys, tmp_path, whole):
    out, _, _ = whole
    mine = tmp_path / "mine"
    _copy(out, mine, ("ridge", "bent"))
    assert run(capsys, "bypass-power", *ARGS, "--out", str(mine))[0] == 0  # its own collection
    (mine / "collected" / "stale.png").write_bytes(b"old")  # a figure an earlier collection left
    assert run(capsys, "bypass-power", *ARGS, "--out", str(mine))[0] == 0
    assert not (mine / "collected" / "stale.png").exists() and (mine / "collected" / "cases.csv").exists()
    theirs = tmp_path / "theirs"
    _copy(out, theirs, ("ridge", "bent", "collected"))  # a collection of whole's folders, not of these
    (theirs / "collected" / "cases.json").write_text('{"rows": [], "from": ["elsewhere"]}')
    code, _, err = run(capsys, "bypass-power", *ARGS, "--out", str(theirs))
    assert code == 2 and one_line_error(err) and "is not this suite's collection" in err
    assert (theirs / "collected" / "cases.json").read_text() == '{"rows": [], "from": ["elsewhere"]}'


@pytest.mark.parametrize(("argv", "fragment"), [
    (["--suite", "widened", "--kinds", "ridge", "--out", "x"], "--suite sets each case's --kinds"),
    (["--suite", "widened", "--family", "bend=0.3", "--starts", "5", "--out", "x"], "--family, --starts"),
    (["--suite", "widened"], "pass --out DIR"),
    (["--suite", "narrow", "--out", "x"], "--suite 'narrow': expected one of widened"),
    (["--suite", "widened", "--seeds", "1000", "--budgets", "1000000", "--out", "x"], "above the"),
    (["--suite", "widened", "--first-seed", str(2**63 - 5), "--seeds", "10", "--out", "x"], "past the largest seed"),
])
def test_bad_suite_flags_are_one_line_and_write_nothing(capsys, tmp_path, monkeypatch, argv, fragment):
    monkeypatch.chdir(tmp_path)
    code, _, err = run(capsys, "bypass-power", *argv)
    assert code == 2 and one_line_error(err) and fragment in err, err
    assert not (tmp_path / "x").exists()


def test_the_dry_run_plans_the_cases_not_held_and_writes_nothing(capsys, tmp_path, tiny):
    out = tmp_path / "suite"
    code, text, err = run(capsys, "bypass-power", *ARGS, "--out", str(out), "--dry-run")
    assert code == 0 and text == "" and "plan: about" in err and not out.exists()


def test_the_widened_suite_holds_issue_29s_cases():
    names = [c.name for c in WIDENED]
    assert names[:6] == ["defaults", "bend020", "bend030", "bend045", "bend060", "bend100"] and len(set(names)) == 12
    from analyses.bypass.power_cases import family_label

    families = [family_label(SuiteSettings().power_settings(c).family | {"starts": c.starts}) for c in WIDENED]
    assert len(set(families)) == 12  # the collection pools by family: two cases of one family would merge
    chaotic = [c for c in WIDENED if c.family.get("white") == 0.5]
    assert all((c.starts, c.measure_starts) == (5, 15) and "split" in c.kinds for c in chaotic)
    assert {c.family.get("n_morphology") for c in chaotic} == {None, 8}
    tube = next(c for c in WIDENED if c.name == "tube8")
    assert tube.family == {"n_morphology": 8, "detour_loci": 8} and tube.kinds == ("ridge", "split")
    s = SuiteSettings()
    assert s.detectors == ("follow",) and s.budgets[-1] == 20000 and s.power_settings(tube).kinds == tube.kinds
