import pytest

from analyses.html.document import Figure, Index, Study, Verdict, walk_sections
from analyses.html.folder import read_folder
from landscape.errors import InputError
from tests.analyses.html.helpers import make_study, png


def test_a_study_folder_reads_into_sections_figures_files_and_verdicts(tmp_path):
    make_study(tmp_path / "s")
    st = read_folder(tmp_path / "s")
    assert isinstance(st, Study) and st.title == "A synthetic study"
    assert [s.title for s in st.sections] == ["Results", "Cost", "Verdicts", "Other figures"]
    figure = next(b for b in st.intro if isinstance(b, Figure))
    assert figure.data == (tmp_path / "s" / "plane.png").read_bytes()
    others = [b for b in st.sections[-1].blocks if isinstance(b, Figure)]
    assert [f.name for f in others] == ["extra.png"]  # in the folder, not shown by its README
    verdict = st.sections[2].blocks[0]
    assert isinstance(verdict, Verdict) and verdict.effect.name == "A12" and verdict.effect.low == 0.22
    (csv,) = st.files
    assert csv.name == "walks.csv" and csv.table.rows == (("0", "1.5"), ("1", "0.25"), ("2", "10"))
    assert ("walks.csv", "#file-walks-csv") in st.links
    assert st.physics == ("servo_force 60.0",)  # not the biped's full settings: shown as they are


def test_a_folder_of_folders_is_an_index_in_its_readme_order(tmp_path):
    make_study(tmp_path / "b-study")
    make_study(tmp_path / "a-study", summary=None)
    make_study(tmp_path / "archive" / "old")
    (tmp_path / "scratch").mkdir()  # holds no study: left out
    (tmp_path / "README.md").write_text(
        "# Our reports\n\n| report | what it shows |\n|---|---|\n| [`b-study/`](b-study/README.md) | the b answer |\n"
        "| [a](a-study/) | the a answer |\n")
    ix = read_folder(tmp_path)
    assert isinstance(ix, Index) and ix.title == "Our reports"
    assert [type(e).__name__ for e in ix.entries] == ["Study", "Study", "Index"]
    b, a, archive = ix.entries
    assert (b.answers, a.answers, b.anchor, a.anchor) == ("the b answer", "the a answer", "study-b-study",
                                                          "study-a-study")
    assert archive.entries[0].anchor == "study-archive-old"
    assert ("b-study/README.md", "#study-b-study") in ix.links
    assert a.physics == ("the bypass landscape, no simulation",)  # from its README when it has no summary


@pytest.mark.parametrize("make, words", [
    (lambda p: None, "does not exist"),
    (lambda p: p.write_text("x"), "is a file"),
    (lambda p: (p.mkdir(), (p / "sub").mkdir(), (p / "fig.png").write_bytes(png(2, 2))), "holds no study"),
])
def test_what_is_not_a_report_folder_is_refused_in_one_line(tmp_path, make, words):
    p = tmp_path / "thing"
    make(p)
    with pytest.raises(InputError, match=words):
        read_folder(p)


def test_a_broken_summary_is_said_not_hidden(tmp_path):
    make_study(tmp_path / "s", summary=None)
    (tmp_path / "s" / "summary.json").write_text("{not json")
    st = read_folder(tmp_path / "s")
    fact = next(f for f in st.provenance if f.name == "Summary JSON")
    assert fact.present and "could not be read" in fact.note
    assert [s.title for s in walk_sections(st.sections)] == ["Results", "A subsection", "Cost", "Other figures"]
