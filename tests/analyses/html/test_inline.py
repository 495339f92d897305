from analyses.html.inline import inline_html, plain_text, slug


def test_spans_render_and_html_is_escaped():
    out = inline_html("**a** *b* `x<y` <script>alert(1)</script> & [t](u.md)")
    assert out == ('<strong>a</strong> <em>b</em> <code>x&lt;y</code> &lt;script&gt;alert(1)&lt;/script&gt; &amp; '
                   '<a href="u.md">t</a>')


def test_underscores_and_lone_asterisks_stay_as_written():
    assert inline_html("global_funnel_proportion and 5 * 3 * 2, pgs-100 *") == \
        "global_funnel_proportion and 5 * 3 * 2, pgs-100 *"


def test_nothing_inside_code_is_markdown_and_a_label_may_hold_code():
    assert inline_html("`**not bold**`") == "<code>**not bold**</code>"
    assert inline_html("[`walking/`](walking/README.md)") == '<a href="walking/README.md"><code>walking/</code></a>'


def test_links_are_rewritten_and_scripts_made_inert():
    assert inline_html("[a](x.csv)", {"x.csv": "#file-x-csv"}.get) == '<a href="#file-x-csv">a</a>'
    assert 'href="#"' in inline_html("[a](javascript:alert)")
    assert 'href="https://example.org/a"' in inline_html("[a](https://example.org/a)")


def test_escapes_and_plain_text():
    assert inline_html(r"\*not em\*") == "*not em*"
    assert plain_text("**Run** [`set 1`](a) *x*") == "Run set 1 x"
    assert slug("Single start: run set 1 (biped-set1)") == "single-start-run-set-1-biped-set1"
    assert slug("***") == "part"
    assert slug("The widened family's runs (`w/`)") == "the-widened-familys-runs-w"  # GitHub's form
