"""Outputs are checked before any work: the same file twice, a file in the way, a film beyond its bound."""

import argparse
import os
import sqlite3

import pytest

from analyses.cli import replay
from analyses.cli.args import check_output
from analyses.cli.main import build_parser, command_flags, remedy
from landscape.errors import InputError
from tests.analyses.helpers import one_line_error
from tests.analyses.helpers import run as _run


def run(capsys, *argv):
    """As the shell sees it: a usage error's SystemExit is its exit status."""
    try:
        return _run(capsys, *argv)
    except SystemExit as exc:
        out, err = capsys.readouterr()
        return exc.code, out, err


def _film_args(**given):
    return argparse.Namespace(**({"animation": "x.gif", "trajectory": None, "db": "s.db", "every": None,
                                  "size": None} | given))


def test_replay_refuses_the_same_file_for_the_film_and_the_path(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(InputError, match="--animation and --trajectory name the same file"):
        replay.check_outputs(_film_args(trajectory="./x.gif"))
    (tmp_path / "s.db").write_bytes(b"")
    with pytest.raises(InputError, match=r"--trajectory s\.db is the store being replayed"):
        replay.check_outputs(_film_args(animation=None, trajectory="s.db"))
    replay.check_outputs(_film_args(trajectory="x.csv"))


def test_a_film_beyond_its_frames_bound_is_refused_with_the_bound():
    physics = {"max_steps": 2000, "time_step": 1 / 240}
    with pytest.raises(InputError, match=r"2,002 frames of 2,000 steps, about 12\.5 GB of frames, above the "
                                         r"500 MB allowed; pass a larger --every \(at least 26\)"):
        replay.check_film(replay.film_settings(_film_args(every=1, size=(1920, 1080))), physics)
    with pytest.raises(InputError, match=r"above the 655\.35 s a GIF frame can; pass at most --every 157,284"):
        replay.check_film(replay.film_settings(_film_args(every=10**6)), physics)
    replay.check_film(replay.film_settings(_film_args()), physics)  # the default: 168 frames of 320x240, 39 MB
    replay.check_film(replay.film_settings(_film_args(every=26, size=(1920, 1080))), physics)


def test_replay_every_is_bounded_when_parsed(capsys):
    code, _, err = run(capsys, "replay", "x.db", "--individual", "1", "--every", str(10**9))
    assert code == 2 and one_line_error(err) and "above the 1,000,000 allowed" in err


@pytest.mark.parametrize(("argv", "message"), [
    (["bypass-power", "--seeds", str(10**9)], "1,000,000,000 seeds is above the 1,000 allowed"),
    (["bypass-power", "--seeds", str(10**6)], "1,000,000 seeds is above the 1,000 allowed"),
    (["bypass-power", "--seeds", "1000", "--budgets", "2000000"], "evaluations, above the 1,000,000,000 allowed"),
])
def test_bypass_power_is_bounded_in_one_line_before_work(capsys, tmp_path, monkeypatch, argv, message):
    monkeypatch.chdir(tmp_path)
    code, out, err = run(capsys, *argv)
    assert code == 2 and one_line_error(err) and message in err and not out and not os.listdir(tmp_path)


def test_an_output_under_a_file_is_refused_naming_its_flag(tmp_path):
    (tmp_path / "afile").write_text("x")
    for directory in (True, False):
        with pytest.raises(InputError, match=r"\(--csv\): .*afile is a file|afile does not exist"):
            check_output(tmp_path / "afile" / "w.csv", directory=directory, flag="--csv")
    with pytest.raises(InputError, match="it is a file; pass another --out"):
        check_output(tmp_path / "afile", directory=True)


def test_a_remedy_names_only_flags_the_command_has():
    parser = build_parser()
    half = "x.db holds no data; pass --force to make it again"
    assert "--force" not in remedy(half, command_flags(parser, ["runs", "x.db"]))
    assert "--force" in remedy(half, command_flags(parser, ["evolve", "--db", "x.db"]))
    busy = "x.db is being written by process 7; wait for it to finish or stop it, then pass --resume"
    assert "--resume" not in remedy(busy, command_flags(parser, ["study", "run", "s.toml"]))
    assert "--db" not in remedy("x is not ours; pass another --db", command_flags(parser, ["study", "run", "s.toml"]))


def test_report_evolution_refuses_an_archive_without_its_statistics(capsys, tmp_path):
    from evolve.archive import archive_run

    db, archive = tmp_path / "s.db", tmp_path / "s.lineage"
    assert run(capsys, "evolve", "--problem", "bypass:n_control=3", "--population", "8", "--generations", "1",
               "--db", str(db), "--workers", "1")[0] == 0
    archive_run(db, archive)
    with sqlite3.connect(archive) as con:  # an archive of before digests, without its statistics
        con.execute("DROP TABLE generation_stats")
        con.execute("DELETE FROM meta WHERE key = 'archive_digest'")
    (tmp_path / "DIGESTS").unlink(missing_ok=True)
    code, _, err = run(capsys, "report-evolution", str(archive), "--out", str(tmp_path / "rep"))
    assert code == 2 and one_line_error(err) and "without its generation_stats table" in err, err
    assert not (tmp_path / "rep").exists()


@pytest.mark.parametrize(("field", "value", "message"), [
    ("archive", "afile", r"study\.archive: .*afile cannot be a folder: .*afile is a file"),
    ("archive", "afile/a", r"study\.archive: .*afile is a file"),
    ("work", "afile", r"study\.work: .*afile is a file"),
    ("work", "afile/w", r"study\.work: .*afile is a file"),
])
@pytest.mark.parametrize("verb", ["run", "status"])
def test_a_study_whose_folder_is_a_file_is_refused_before_any_run(capsys, tmp_path, field, value, message, verb):
    import re

    from analyses.cli.badinput_studies import BASE

    (tmp_path / "afile").write_text("x")
    study = tmp_path / "study.toml"
    study.write_text(BASE.replace(f'{field} = "{field}"', f'{field} = "{value}"'))
    code, out, err = run(capsys, "study", verb, str(study))
    assert code == 2 and one_line_error(err) and re.search(message, err) and not out, err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["afile", "study.toml"]


def test_study_run_says_which_users_module_its_runs_import(capsys, tmp_path, monkeypatch):
    from analyses.cli.badinput_studies import BASE
    from analyses.cli.study import say_imports
    from evolve.study_file import read_study

    (tmp_path / "sweep_probe_mod.py").write_text("raise SystemExit(3)\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    study = tmp_path / "study.toml"
    study.write_text(BASE.replace('problem = {factory = "bypass", args = {n_control = 3}}',
                                  'problem = {factory = "sweep_probe_mod:make"}'))
    say_imports(read_study(study))  # read, and said; never imported (it would exit)
    err = capsys.readouterr().err
    assert "set a's problem imports the user's module 'sweep_probe_mod' when its runs are built" in err
