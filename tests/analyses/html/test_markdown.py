from analyses.html.document import Code, Figure, Items, Prose, Table, walk_sections
from analyses.html.markdown import read_markdown
from tests.analyses.html.helpers import README


def _load(src):
    return Figure(src, src, None if src.startswith("missing") else b"png")


def test_headings_nest_into_sections_under_the_title():
    md = read_markdown(README, _load)
    assert md.title == "A synthetic study"
    assert [s.title for s in md.sections] == ["Results", "Cost"]
    assert [s.title for s in md.sections[0].sections] == ["A subsection"]
    assert [type(b) for b in md.intro] == [Prose, Code, Prose, Figure]


def test_code_is_verbatim_and_tables_keep_escaped_pipes():
    md = read_markdown(README, _load)
    code = md.intro[1]
    assert code.language == "sh" and code.text == "landscape walks --problem bypass --out here | grep -v '<b>'"
    table = md.sections[0].blocks[0]
    assert isinstance(table, Table) and table.markdown
    assert table.columns == ("group", "fitness (ul)", "verdict")
    assert table.rows == (("a", "10.5", "*shown*"), ("b", "2", "`none`"), ("c", "33.25", "no | maybe"))


def test_lists_nest_by_indentation():
    items = read_markdown(README, _load).sections[0].blocks[1]
    assert isinstance(items, Items) and not items.ordered
    assert [i.text for i in items.items] == ["first point, with a [link to the table](walks.csv)", "second point"]
    assert [c.text for c in items.items[0].children] == ["a nested point"]


def test_images_become_figures_even_inside_a_paragraph():
    md = read_markdown("# T\n\nText before ![a plot](p.png) and after.\n\n![gone](missing.png)\n", _load)
    assert [type(b) for b in md.intro] == [Prose, Figure, Figure]
    assert md.intro[0].text == "Text before  and after."
    assert md.intro[1].alt == "a plot" and md.intro[1].data == b"png"
    assert md.intro[2].data is None


def test_a_readme_without_a_title_and_with_skipped_levels():
    md = read_markdown("intro\n\n### deep\n\nx\n\n## up\n\n1. one\n2. two\n", _load)
    assert md.title == "" and md.intro == (Prose("intro"),)
    assert [s.title for s in walk_sections(md.sections)] == ["deep", "up"]
    ordered = md.sections[1].blocks[0]
    assert ordered.ordered and [i.text for i in ordered.items] == ["one", "two"]
