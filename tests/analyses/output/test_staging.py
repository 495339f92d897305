"""Output appears whole or not at all: a report's folder and a file are moved into place only when complete."""

import pytest

from analyses.output.staging import staged_file, staged_folder


def test_a_folder_that_fails_halfway_leaves_nothing(tmp_path):
    target = tmp_path / "deep" / "report"
    with pytest.raises(RuntimeError), staged_folder(target) as out:
        (out / "README.md").write_text("half")
        raise RuntimeError("refused after the walks")
    assert list(tmp_path.iterdir()) == []


def test_a_finished_folder_moves_into_place_and_into_an_existing_one(tmp_path):
    with staged_folder(tmp_path / "r") as out:
        (out / "a.txt").write_text("1")
        assert not (tmp_path / "r").exists()  # nothing there until it is complete
    assert (tmp_path / "r" / "a.txt").read_text() == "1"
    (tmp_path / "r" / "keep.txt").write_text("mine")
    with staged_folder(tmp_path / "r") as out:
        (out / "a.txt").write_text("2")
        (out / "sub").mkdir()
        (out / "sub" / "b.txt").write_text("3")
    assert {p.name for p in (tmp_path / "r").iterdir()} == {"a.txt", "keep.txt", "sub"}
    assert (tmp_path / "r" / "a.txt").read_text() == "2" and [p.name for p in tmp_path.iterdir()] == ["r"]


def test_a_file_keeps_its_suffix_while_written_and_appears_only_at_the_end(tmp_path):
    with pytest.raises(KeyboardInterrupt), staged_file(tmp_path / "f5.png") as temp:
        assert temp.suffix == ".png" and temp.parent == tmp_path
        temp.write_bytes(b"half")
        raise KeyboardInterrupt
    assert list(tmp_path.iterdir()) == []
    with staged_file(tmp_path / "f5.png") as temp:
        temp.write_bytes(b"whole")
    assert [p.name for p in tmp_path.iterdir()] == ["f5.png"]


def test_a_staged_report_and_file_are_readable_by_everyone(tmp_path):
    import os
    import stat

    from analyses.output.staging import staged_file, staged_folder

    old = os.umask(0o022)
    try:
        with staged_folder(tmp_path / "rep") as d:
            (d / "README.md").write_text("x")
            (d / "sub").mkdir()
            (d / "sub" / "t.csv").write_text("1")
        with staged_file(tmp_path / "f.png") as f:
            f.write_bytes(b"png")
    finally:
        os.umask(old)
    mode = lambda p: stat.S_IMODE(os.stat(p).st_mode)  # noqa: E731
    assert mode(tmp_path / "rep") == 0o755 and mode(tmp_path / "rep" / "sub") == 0o755
    assert mode(tmp_path / "rep" / "README.md") == 0o644 and mode(tmp_path / "rep" / "sub" / "t.csv") == 0o644
    assert mode(tmp_path / "f.png") == 0o644
