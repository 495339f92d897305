"""A report page reads only regular files inside its folder, links never followed, sizes bounded."""

import os

import pytest

from analyses.html import folder as folder_module
from analyses.html.document import Figure
from analyses.html.folder import read_folder
from landscape.errors import InputError


def _study(path, readme="# T\n\ntext\n"):
    path.mkdir(parents=True)
    (path / "README.md").write_text(readme)
    return path


def test_links_are_listed_not_followed_and_figures_stay_inside(tmp_path):
    outside = tmp_path / "secret.csv"
    outside.write_text("user,password\nroot,x\n")
    st = _study(tmp_path / "st", "# T\n\n![f](../secret.png)\n\n![g](sub/../../secret.png)\n")
    (tmp_path / "secret.png").write_bytes(b"\x89PNG secret")
    os.symlink(outside, st / "passwd.csv")
    os.symlink(".", st / "loop")
    os.symlink(tmp_path, st / "up")
    doc = read_folder(st)
    assert [a.name for a in doc.files] == []
    figures = [b for b in doc.blocks() if isinstance(b, Figure)]
    assert len(figures) == 2 and all(f.data is None for f in figures)
    skipped = next(f for f in doc.provenance if f.name == "Files not embedded")
    assert "passwd.csv (a link" in str(skipped) and "root,x" not in str(doc)


def test_a_loop_of_links_does_not_make_an_index(tmp_path):
    top = tmp_path / "top"
    top.mkdir()
    os.symlink(top, top / "loop")
    with pytest.raises(InputError, match="holds no study"):
        read_folder(top)


def test_a_huge_readme_is_refused_in_one_line(tmp_path, monkeypatch):
    monkeypatch.setattr(folder_module, "MAX_TEXT_BYTES", 1000)
    st = _study(tmp_path / "st", "# big\n" + "word " * 1000)
    with pytest.raises(InputError, match=r"README\.md is 0\.0 MB, above the 0\.001 MB a page renders") as info:
        read_folder(st)
    assert "\n" not in str(info.value)


def test_the_page_embeds_at_most_its_budget(tmp_path, monkeypatch):
    monkeypatch.setattr(folder_module, "MAX_PAGE_BYTES", 250)
    st = _study(tmp_path / "st")
    for i in range(5):
        (st / f"t{i}.csv").write_text("a,b\n" + "1,2\n" * 20)  # 84 bytes each: 2 fit, 3 do not
    doc = read_folder(st)
    assert len(doc.files) == 2
    skipped = str(next(f for f in doc.provenance if f.name == "Files not embedded"))
    assert all(f"t{i}.csv" in skipped for i in (2, 3, 4))


def test_an_index_is_read_at_most_max_depth_folders_deep(tmp_path, monkeypatch):
    monkeypatch.setattr(folder_module, "MAX_DEPTH", 2)
    deep = tmp_path / "top" / "a" / "b" / "c"
    _study(deep)
    with pytest.raises(InputError, match="holds no study"):
        read_folder(tmp_path / "top")
    assert read_folder(tmp_path / "top" / "a") is not None
