"""One self-contained HTML page for a study or a folder of studies (issue 22, items 3 and 6).

Modules: :mod:`~analyses.html.document` (what a page is made of: sections of prose, tables,
figures, code and verdicts, and the provenance), :mod:`~analyses.html.markdown` and
:mod:`~analyses.html.inline` (a README read into it), :mod:`~analyses.html.provenance` (commands,
versions, physics, seeds, budgets and cost from a summary JSON), :mod:`~analyses.html.folder` (a
report folder, or a folder of them, read into a document), :mod:`~analyses.html.page` (the page,
and writing it whole or not at all), :mod:`~analyses.html.assets` (its inline style and script).
"""

from analyses.output.lazy import lazy_exports

_WHERE = {
    "Attachment": "document",
    "Code": "document",
    "Effect": "document",
    "Fact": "document",
    "Figure": "document",
    "Index": "document",
    "Item": "document",
    "Items": "document",
    "Markdown": "markdown",
    "Prose": "document",
    "Section": "document",
    "Study": "document",
    "Table": "document",
    "Verdict": "document",
    "build_page": "page",
    "check_writable": "page",
    "inline_html": "inline",
    "provenance": "provenance",
    "read_folder": "folder",
    "read_markdown": "markdown",
    "read_study": "folder",
    "write_page": "page",
}

__getattr__, __dir__ = lazy_exports(__name__, _WHERE)
__all__ = sorted(_WHERE)
