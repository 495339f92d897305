"""``landscape report``: the page of a study folder and of a folder of them, and one line for every bad input."""

import os
import sys

import pytest

from tests.analyses.helpers import one_line_error, run
from tests.analyses.html.helpers import make_study


def test_a_study_folder_gives_one_page_and_one_line(capsys, tmp_path):
    make_study(tmp_path / "s")
    code, out, err = run(capsys, "report", str(tmp_path / "s"), "--out", str(tmp_path / "p.html"))
    assert code == 0 and err == ""
    assert out.startswith(f"{tmp_path / 'p.html'}: ") and "1 study, 5 sections, 2 figures embedded" in out
    page = (tmp_path / "p.html").read_text()
    assert page.count("<img ") == 2 and "A synthetic study" in page


def test_the_page_goes_beside_the_caller_by_default(capsys, tmp_path, monkeypatch):
    make_study(tmp_path / "study-x")
    (tmp_path / "index" / "nested").mkdir(parents=True)
    make_study(tmp_path / "index" / "nested" / "deep")
    monkeypatch.chdir(tmp_path)
    assert run(capsys, "report", "study-x")[0] == 0
    code, out, _ = run(capsys, "report", "index")
    assert code == 0 and "1 study" in out
    assert (tmp_path / "study-x.html").is_file() and (tmp_path / "index.html").is_file()


def _no_study(tmp_path):
    (tmp_path / "empty").mkdir()
    (tmp_path / "empty" / "notes.txt").write_text("x")
    return [str(tmp_path / "empty")]


@pytest.mark.parametrize("args, words", [
    (_no_study, "holds no study"),
    (lambda p: [str(p / "nowhere")], "does not exist"),
    (lambda p: [str(p / "s" / "README.md")], "is a file, not a report folder"),
    (lambda p: [str(p / "s"), "--out", str(p / "s" / "README.md")], "must end in .html"),
    (lambda p: [str(p / "s"), "--out", str(p / "no" / "where.html")], "does not exist"),
    (lambda p: [str(p / "s"), "--out", str(p / "s" / "walks.csv" / "p.html")], "is a file, not a folder"),
    (lambda p: [str(p / "s"), "--out", str(p / "s")], "must end in .html"),
    (lambda p: [str(p / "s"), "--out", "/proc/landscape-report.html"], "cannot write"),
])
def test_bad_input_is_one_line_exit_2_and_nothing_written(capsys, tmp_path, args, words):
    argv = args(tmp_path)
    if "/proc/" in str(argv) and not sys.platform.startswith("linux"):
        pytest.skip("/proc is Linux's")
    make_study(tmp_path / "s")
    before = sorted(str(p.relative_to(tmp_path)) for p in tmp_path.rglob("*"))
    stamps = {p: p.stat().st_mtime_ns for p in tmp_path.rglob("*") if p.is_file()}
    code, out, err = run(capsys, "report", *argv)
    assert code == 2 and out == "" and one_line_error(err) and words in err, err
    assert err.startswith("landscape report: error: ")
    assert sorted(str(p.relative_to(tmp_path)) for p in tmp_path.rglob("*")) == before
    assert all(p.stat().st_mtime_ns == t for p, t in stamps.items())
    assert not os.path.exists("/proc/landscape-report.html")
