"""The progress bar survives a terminal that reports no size."""

import os

from analyses import progress


def test_a_sizeless_terminal_gets_a_visible_bar(monkeypatch):
    monkeypatch.setattr(progress.shutil, "get_terminal_size", lambda fallback: os.terminal_size((0, 0)))
    bar = progress.progress_bar(10, "x", "it")
    try:
        assert bar.ncols == 100 and bar.nrows == 20
    finally:
        bar.close()
    monkeypatch.setattr(progress.shutil, "get_terminal_size", lambda fallback: os.terminal_size((132, 50)))
    bar = progress.progress_bar(10, "x", "it")
    try:
        assert bar.ncols == 132 and bar.nrows == 50
    finally:
        bar.close()
