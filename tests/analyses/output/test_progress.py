"""The progress bar survives a terminal that reports no size."""

import itertools
import os

from analyses.output import progress


def test_a_sizeless_terminal_gets_a_visible_bar(monkeypatch):
    monkeypatch.setattr(progress.shutil, "get_terminal_size", lambda fallback: os.terminal_size((0, 0)))
    assert progress.bar_size() == (100, 20)
    monkeypatch.setattr(progress.shutil, "get_terminal_size", lambda fallback: os.terminal_size((132, 50)))
    assert progress.bar_size() == (132, 50)


def test_off_a_terminal_long_work_prints_plain_lines_with_rate_and_eta(capsys, monkeypatch):
    monkeypatch.setenv(progress.PROGRESS_ENV, "0")  # a line at every update
    bar = progress.progress_bar(4, "walks", "walk")  # pytest's stderr is not a terminal
    assert isinstance(bar, progress.PlainProgress)
    with bar:
        bar.set_postfix_str("run 1 gen 3")
        for _ in range(4):
            bar.update(1)
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 5 and lines[0].startswith("walks: 1/4 walks (25 %), ") and "walk/s" in lines[0]
    assert "ETA" in lines[0] and lines[0].endswith("; run 1 gen 3") and lines[-1].startswith("walks: done, 4 walks in")


def test_work_that_ends_before_the_interval_prints_nothing(capsys, monkeypatch):
    monkeypatch.setenv(progress.PROGRESS_ENV, "3600")
    with progress.progress_bar(None, "knockout", "genome") as bar:
        bar.total = 10
        bar.update(3)
        bar.refresh()
    assert capsys.readouterr().err == ""
    assert progress.duration_text(3725) == "1 h 02 min" and progress.duration_text(125) == "2 min 05 s"


def test_an_open_ended_bar_drops_its_total_once_passed(monkeypatch, capsys):
    from analyses.output.progress import PlainProgress, open_ended

    bar = PlainProgress(10, "lon", "eval", every=0.0)
    tick = open_ended(bar, "lon (basin segments)")
    tick(6)
    tick(4)
    assert bar.total == 10 and "10/10 evals (100 %)" in capsys.readouterr().err
    tick(3)  # past the total: what the command could not foresee
    err = capsys.readouterr().err
    assert bar.total is None and bar.n == 13 and err.startswith("lon (basin segments): 13 evals") and "%" not in err


def test_units_done_before_count_towards_the_total_but_not_the_rate(monkeypatch, capsys):
    from analyses.output.progress import PlainProgress

    clock = itertools.chain([0.0, 100.0, 100.0], itertools.repeat(100.0))  # made at 0; a unit done at 100 s
    monkeypatch.setattr("analyses.output.progress.time.monotonic", lambda: next(clock))
    bar = PlainProgress(30, "test-bypass", "pair", every=0.0, initial=5)  # 5 read from a journal
    bar.update(1)
    err = capsys.readouterr().err
    assert "6/30 pairs (20 %), 0.01 pair/s" in err and "ETA 40 min 00 s" in err, err  # 24 left at 1 per 100 s
    bar.close()  # with the clock still patched: closing reads it once more
