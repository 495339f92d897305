"""The progress bar survives a terminal that reports no size."""

import os

from analyses.output import progress


def test_a_sizeless_terminal_gets_a_visible_bar(monkeypatch):
    monkeypatch.setattr(progress.shutil, "get_terminal_size", lambda fallback: os.terminal_size((0, 0)))
    assert progress.bar_size() == (100, 20)
    monkeypatch.setattr(progress.shutil, "get_terminal_size", lambda fallback: os.terminal_size((132, 50)))
    assert progress.bar_size() == (132, 50)
