import os
import re

import pytest

from analyses.html.document import Effect, Fact, Figure, Index, Prose, Section, Study, Table, Verdict
from analyses.html.folder import read_folder
from analyses.html.page import build_page, write_page
from landscape.errors import InputError
from tests.analyses.html.helpers import make_study, png


def _ids(page):
    return re.findall(r'\sid="([^"]+)"', page)


def test_a_study_built_from_results_shows_each_verdict_with_its_effect_and_interval():
    study = Study("Results, not Markdown", sections=(
        Section("Bypass", (Prose("Paired by start."), Verdict("the body lowers barriers", "no evidence",
                                                               Effect("A12", 0.412, 0.223, 0.634), 0.89,
                                                               "one-sided Wilcoxon", 0.3))),
        Section("Bypass", (Verdict("a second claim", "supported"),)),
    ), provenance=(Fact("Seeds", (Prose("7"),)), Fact("Package versions", note="none recorded")))
    page = build_page(study)
    assert "A12 = 0.412 [0.223, 0.634] (95% interval)" in page
    assert "0.89 (one-sided Wilcoxon)" in page and "<dd>0.3</dd>" in page
    assert "effect size</dt><dd>not measured" in page and "smallest detectable effect</dt><dd>not stated" in page
    ids = _ids(page)
    assert len(ids) == len(set(ids)) and {"bypass", "bypass-2", "provenance"} <= set(ids)
    assert "<strong>Package versions</strong>: <span>none recorded</span>" in page
    assert "Physics:</strong> not stated in the folder" in page


def test_the_page_loads_nothing_from_outside_itself(tmp_path):
    make_study(tmp_path / "s")
    page = build_page(read_folder(tmp_path / "s"))
    assert "Content-Security-Policy" in page and "default-src 'none'" in page
    srcs = re.findall(r'\ssrc="([^"]*)"', page)
    assert len(srcs) == 2 and all(s.startswith("data:image/png;base64,") for s in srcs)
    hrefs = re.findall(r'\shref="([^"]*)"', page)
    assert all(h.startswith(("#", "data:")) for h in hrefs), hrefs
    assert 'href="#file-walks-csv"' in page  # the README's link to its CSV goes to the embedded table
    assert "&lt;b&gt;" in page and "<b>" not in page  # code shown, not interpreted
    assert build_page(read_folder(tmp_path / "s")) == page  # the same folder, the same bytes


def test_an_index_gives_every_entry_an_anchor_its_table_links_to():
    entries = (Study("One", physics=("p1",)), Study("One"), Index("Older", (Study("Three"),)))
    page = build_page(Index("All", entries))
    for target in re.findall(r'<td><a href="#([^"]+)">', page):
        assert f'id="{target}"' in page
    assert len(re.findall(r'<td><a href="#', page)) == 4  # three in the top table, one in the nested one
    assert "not stated in the folder" in page and "<td>p1</td>" in page


def test_a_readme_link_to_its_own_section_lands_inside_an_index():
    study = Study("S", intro=(Prose("See [the claims](#the-claims)."),), sections=(Section("The claims", ()),))
    alone = build_page(study)
    assert 'href="#the-claims"' in alone and 'id="the-claims"' in alone
    page = build_page(Index("All", (study, study)))  # the same study twice: each link stays in its own article
    targets = re.findall(r'<a href="#([^"]+)">the claims</a>', page)
    assert len(targets) == 2 and len(set(targets)) == 2 and all(f'id="{t}"' in page for t in targets)


def test_a_missing_figure_is_said_on_the_page():
    page = build_page(Study("T", intro=(Figure("gone.png", "a plot", None), Figure("ok.png", "b", png(3, 3)))))
    assert "<code>gone.png</code> (a plot) is named here but the folder does not hold it" in page
    assert page.count("<img ") == 1


def test_a_table_marks_its_rows_cut_and_plain_cells_are_not_markdown():
    page = build_page(Study("T", intro=(Table(("a",), (("*x*",),), total_rows=900),)))
    assert "<td>*x*</td>" in page and "The first 1 of 900 rows" in page


@pytest.mark.parametrize("out, words", [
    ("page.txt", "must end in .html"),
    ("missing/page.html", "does not exist"),
    ("dir.html", "is a folder"),
])
def test_a_page_that_cannot_be_written_is_refused_and_nothing_is_left(tmp_path, out, words):
    (tmp_path / "dir.html").mkdir()
    before = sorted(os.listdir(tmp_path))
    with pytest.raises(InputError, match=words):
        write_page(tmp_path / out, "<html></html>")
    assert sorted(os.listdir(tmp_path)) == before


@pytest.mark.skipif(os.geteuid() == 0, reason="root may write anywhere")
def test_an_unwritable_folder_is_refused(tmp_path):
    (tmp_path / "ro").mkdir(mode=0o500)
    with pytest.raises(InputError, match="permission denied"):
        write_page(tmp_path / "ro" / "p.html", "x")


def test_a_page_replaces_an_old_one_whole(tmp_path):
    p = tmp_path / "p.html"
    p.write_text("old")
    write_page(p, "new page")
    assert p.read_text() == "new page" and sorted(os.listdir(tmp_path)) == ["p.html"]
