"""A README's Markdown read into the page's structure: a title, intro blocks, and nested sections.

Written here rather than taken from the ``markdown`` package because the page builder takes
sections of blocks (:mod:`analyses.html.document`), not HTML: a table must stay a table to be
sortable, an image a figure to be embedded, a heading a section to be found. The subset is what
our reports use: ATX headings (``#`` to ``######``), paragraphs, bulleted and numbered lists
(nested by indentation), pipe tables, fenced code, images on their own or within a paragraph
(taken out and embedded after it), and the inline spans of :mod:`analyses.html.inline`.
Anything else (HTML, setext headings, block quotes) is shown as text, never interpreted.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass

from analyses.html.document import Block, Code, Figure, Item, Items, Prose, Section, Table, every_block
from analyses.html.inline import plain_text

_HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")
_FENCE = re.compile(r"^\s{0,3}(`{3,}|~{3,})\s*([\w+-]*)")
_BULLET = re.compile(r"^(\s*)([-*+]|\d{1,9}[.)])\s+(.*)$")
_RULE = re.compile(r"^\s*\|?\s*:?-+:?\s*(\|\s*:?-+:?\s*)*\|?\s*$")
_IMAGE = re.compile(r"!\[([^\]]*)\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")

Loader = Callable[[str], Figure]
"""Gives the figure a README names (its alt text aside): ``loader(src)``."""


@dataclass(frozen=True)
class Markdown:
    """A README read: its first ``#`` heading, what precedes its first section, and its sections."""

    title: str
    intro: tuple[Block, ...]
    sections: tuple[Section, ...]

    def blocks(self) -> list[Block]:
        """Every block, the intro's and each section's, in reading order."""
        return every_block(self.intro, self.sections)


def read_markdown(text: str, figure: Loader) -> Markdown:
    """Reads a README into a title, intro blocks and nested sections (``##`` under ``#``, ``###`` under ``##``...).

    Args:
        text: The Markdown.
        figure: Gives the figure of an image's source (its data None when the folder lacks it).
    """
    title = ""
    intro: list[Block] = []
    # the open sections, outermost first: (level, title, blocks, subsections)
    stack: list[tuple[int, str, list[Block], list[Section]]] = []
    top: list[Section] = []

    def close_to(level: int) -> None:
        while stack and stack[-1][0] >= level:
            _, t, blocks, subs = stack.pop()
            done = Section(t, tuple(blocks), tuple(subs))
            (stack[-1][3] if stack else top).append(done)

    for kind, payload in _blocks(text.splitlines(), figure):
        if kind == "heading":
            level, heading = payload
            if level == 1 and not title and not stack and not top:
                title = heading
                continue
            close_to(level)
            stack.append((level, heading, [], []))
        else:
            (stack[-1][2] if stack else intro).append(payload)
    close_to(0)
    return Markdown(plain_text(title), tuple(intro), tuple(top))


def _blocks(lines: list[str], figure: Loader) -> list[tuple[str, object]]:
    """The README's blocks in order, headings as ``("heading", (level, text))``, the rest as ``("block", Block)``."""
    out: list[tuple[str, object]] = []
    i, n = 0, len(lines)
    paragraph: list[str] = []

    def flush() -> None:
        if paragraph:
            out.extend(("block", b) for b in _paragraph(paragraph, figure))
            paragraph.clear()

    while i < n:
        line = lines[i]
        if not line.strip():
            flush()
            i += 1
            continue
        if m := _FENCE.match(line):
            flush()
            fence, language, body = m.group(1), m.group(2), []
            i += 1
            while i < n and not lines[i].strip().startswith(fence):
                body.append(lines[i])
                i += 1
            out.append(("block", Code("\n".join(body), language)))
            i += 1
            continue
        if m := _HEADING.match(line):
            flush()
            out.append(("heading", (len(m.group(1)), m.group(2))))
            i += 1
            continue
        if line.lstrip().startswith("|") and i + 1 < n and _RULE.match(lines[i + 1]) and "-" in lines[i + 1]:
            flush()
            rows = [line]
            i += 2
            while i < n and lines[i].lstrip().startswith("|"):
                rows.append(lines[i])
                i += 1
            out.append(("block", _table(rows)))
            continue
        if (m := _BULLET.match(line)) and (not paragraph or not m.group(2)[0].isdigit()):
            flush()
            end = _list_end(lines, i)
            out.append(("block", _list(lines[i:end])))
            i = end
            continue
        paragraph.append(line.strip())
        i += 1
    flush()
    return out


def _paragraph(lines: list[str], figure: Loader) -> list[Block]:
    """A paragraph, with its images taken out and embedded after it (alone on their lines, they are all it is)."""
    text = "\n".join(lines)
    figures = [_figure(m, figure) for m in _IMAGE.finditer(text)]
    rest = _IMAGE.sub("", text).strip()
    return ([Prose(rest)] if rest else []) + figures


def _figure(m: re.Match[str], figure: Loader) -> Figure:
    found = figure(m.group(2))
    return Figure(found.name, m.group(1) or found.alt, found.data, found.mime)


def _cells(row: str) -> tuple[str, ...]:
    r"""A pipe table row's cells (``\|`` is a pipe inside a cell)."""
    row = row.strip()
    row = row[1:] if row.startswith("|") else row
    row = row[:-1] if row.endswith("|") and not row.endswith("\\|") else row
    return tuple(c.strip().replace("\\|", "|") for c in re.split(r"(?<!\\)\|", row))


def _table(rows: list[str]) -> Table:
    columns = _cells(rows[0])
    body = tuple(_pad(_cells(r), len(columns)) for r in rows[1:])
    return Table(columns, body, markdown=True)


def _pad(cells: tuple[str, ...], width: int) -> tuple[str, ...]:
    return cells[:width] + ("",) * (width - len(cells))


def _indent(line: str) -> int:
    return len(line) - len(line.lstrip())


def _list_end(lines: list[str], start: int) -> int:
    """The line after a list: it runs until a blank line not followed by more of it, or a line that starts a block."""
    i, n = start + 1, len(lines)
    while i < n:
        line = lines[i]
        if not line.strip():
            if i + 1 < n and (_BULLET.match(lines[i + 1]) or _indent(lines[i + 1]) >= 2):
                i += 1
                continue
            return i
        if _HEADING.match(line) or _FENCE.match(line) or line.lstrip().startswith("|"):
            return i
        i += 1
    return n


def _list(lines: list[str]) -> Items:
    """A list block's lines as nested items: a marker indented deeper than its parent's opens a sub-list."""
    entries: list[tuple[int, str]] = []  # (indent, text) of each item; continuation lines join the last one
    ordered = False
    for line in lines:
        if not line.strip():
            continue
        if m := _BULLET.match(line):
            if not entries:
                ordered = m.group(2)[0].isdigit()
            entries.append((len(m.group(1)), m.group(3).strip()))
        elif entries:
            indent, text = entries[-1]
            entries[-1] = (indent, f"{text}\n{line.strip()}")
    items, _ = _nest(entries, 0, entries[0][0] if entries else 0)
    return Items(tuple(items), ordered)


def _nest(entries: list[tuple[int, str]], i: int, indent: int) -> tuple[list[Item], int]:
    """The items at ``indent`` from entry ``i`` on, each with the deeper ones after it as children."""
    items: list[Item] = []
    while i < len(entries) and entries[i][0] >= indent:
        text = entries[i][1]
        i += 1
        children: list[Item] = []
        if i < len(entries) and entries[i][0] > indent:
            children, i = _nest(entries, i, entries[i][0])
        items.append(Item(text, tuple(children)))
    return items, i
