"""Inline Markdown to HTML: the spans our reports use, everything else escaped.

The subset: `` `code` ``, ``**strong**``, ``*emphasis*`` (asterisks only: our prose names metrics
like ``global_funnel_proportion``, whose underscores must stay underscores), ``[text](href)``, and
a backslash before a Markdown character. Inline images are taken out by the block reader
(:mod:`analyses.html.markdown`) and embedded as figures, so here ``![alt](src)`` shows its alt text.
"""

from __future__ import annotations

import html
import re
from collections.abc import Callable

_CODE = re.compile(r"(`+)(.+?)\1", re.DOTALL)
_IMAGE = re.compile(r"!\[([^\]]*)\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
_LINK = re.compile(r"\[([^\]]+)\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
_STRONG = re.compile(r"\*\*(?=\S)(.+?)(?<=\S)\*\*")
_EM = re.compile(r"(?<![\w*])\*(?=[^\s*])(.+?)(?<=[^\s*])\*(?![\w*])")
_ESCAPED = re.compile(r"\\([\\`*_\[\]()#+\-.!|{}<>])")
_SAFE_SCHEMES = ("http://", "https://", "mailto:", "#")


def _safe_href(href: str) -> str:
    """A link target with no script in it: ``javascript:`` and other schemes become inert."""
    if ":" in href.split("/")[0] and not href.startswith(_SAFE_SCHEMES):
        return "#"
    return href


def inline_html(text: str, link: Callable[[str], str] | None = None) -> str:
    """The HTML of one paragraph's, list item's or cell's inline Markdown.

    Args:
        text: The Markdown (lines may be joined by newlines; they become spaces).
        link: Maps a link's target to the page's (a study's README to its anchor in an index);
            unchanged when None.
    """
    resolve = link or (lambda href: href)
    text = text.replace("\x00", "")
    held: list[str] = []

    def hold(rendered: str) -> str:
        held.append(rendered)
        return f"\x00{len(held) - 1}\x00"

    # code first (nothing inside it is Markdown), then backslash escapes, images, links (whose labels may hold code)
    text = _CODE.sub(lambda m: hold(f"<code>{html.escape(m.group(2).strip(), quote=False)}</code>"), text)
    text = _ESCAPED.sub(lambda m: hold(html.escape(m.group(1), quote=False)), text)
    text = _IMAGE.sub(lambda m: f"[image: {m.group(1) or m.group(2)}]", text)
    text = _LINK.sub(lambda m: hold(_anchor(m.group(1), _safe_href(resolve(m.group(2))))), text)
    text = _emphasis(html.escape(text, quote=False))
    while "\x00" in text:  # a link's label may hold code, so restore until none is left
        text = re.sub("\x00(\\d+)\x00", lambda m: held[int(m.group(1))], text)
    return text.replace("\n", " ")


def _emphasis(text: str) -> str:
    text = _STRONG.sub(r"<strong>\1</strong>", text)
    return _EM.sub(r"<em>\1</em>", text)


def _anchor(label: str, href: str) -> str:
    return f'<a href="{html.escape(href)}">{_emphasis(html.escape(label, quote=False))}</a>'


def plain_text(text: str) -> str:
    """The words of inline Markdown without its marks (for ids, titles and the index)."""
    text = _IMAGE.sub(lambda m: m.group(1), text)
    text = _LINK.sub(lambda m: m.group(1), text)
    text = _CODE.sub(lambda m: m.group(2), text)
    text = _STRONG.sub(r"\1", text)
    text = _EM.sub(r"\1", text)
    return _ESCAPED.sub(r"\1", text).replace("\n", " ").strip()


def slug(text: str) -> str:
    """An id from a title or a file name: lower-case words and digits joined by hyphens.

    Apostrophes are dropped, not turned into hyphens, so that a README's link to a heading such
    as "The family's runs" (``#the-familys-runs``, GitHub's form) lands on our page too.
    """
    words = re.sub(r"['\u2019]", "", plain_text(text).lower())
    return re.sub(r"[^a-z0-9]+", "-", words).strip("-") or "part"
