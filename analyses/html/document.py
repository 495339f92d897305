"""What a page is made of: a study as sections of prose, tables, figures, code and verdicts, with its provenance.

The page builder (:mod:`analyses.html.page`) takes only these, never Markdown or files: a study's
renderer can hand it its results directly, and :mod:`analyses.html.folder` builds the same from a
report folder (its README through :mod:`analyses.html.markdown`, its summary JSON through
:mod:`analyses.html.provenance`). Everything is frozen, so a document can be built once and
rendered twice (alone, and inside an index).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Union


@dataclass(frozen=True)
class Prose:
    """A paragraph. ``text`` is inline Markdown: `` `code` ``, ``**strong**``, ``*emphasis*``, ``[links](href)``."""

    text: str


@dataclass(frozen=True)
class Item:
    """One list item (inline Markdown) and the items nested under it."""

    text: str
    children: tuple[Item, ...] = ()


@dataclass(frozen=True)
class Items:
    """A bulleted (or numbered) list."""

    items: tuple[Item, ...]
    ordered: bool = False


@dataclass(frozen=True)
class Table:
    """A table: the page makes it sortable by any column.

    Attributes:
        columns: The header cells.
        rows: The body rows, each as many cells as ``columns`` (short rows are padded).
        caption: Shown above the table when given.
        markdown: Whether the cells are inline Markdown (a README's tables) or plain text (results, CSV).
        total_rows: How many rows the data holds when ``rows`` shows only the first of them.
    """

    columns: tuple[str, ...]
    rows: tuple[tuple[str, ...], ...]
    caption: str = ""
    markdown: bool = False
    total_rows: int | None = None


@dataclass(frozen=True)
class Figure:
    """An image embedded in the page; ``data`` is None when the source names a file it does not hold."""

    name: str
    alt: str
    data: bytes | None
    mime: str = "image/png"


@dataclass(frozen=True)
class Code:
    """A block of code or a command, shown verbatim."""

    text: str
    language: str = ""


@dataclass(frozen=True)
class Effect:
    """An effect size with its interval (for example A12, or a median difference, and its bootstrap interval)."""

    name: str
    value: float
    low: float | None = None
    high: float | None = None
    level: float = 0.95


@dataclass(frozen=True)
class Verdict:
    """A claim tested, what the test found, and how much it could have seen.

    Attributes:
        claim: What was tested, in words.
        outcome: The verdict (for example "no evidence", "supported").
        effect: The effect size and its interval, when measured.
        p_value: The test's p, when there is one.
        test: The test's name.
        detectable: The smallest effect (in the effect's units) the study could have detected.
    """

    claim: str
    outcome: str
    effect: Effect | None = None
    p_value: float | None = None
    test: str = ""
    detectable: float | None = None


@dataclass(frozen=True)
class Attachment:
    """A file the page carries for download (a CSV, the summary JSON), shown as a table when ``table`` is given."""

    name: str
    data: bytes
    mime: str
    table: Table | None = None


Block = Union[Prose, Items, Table, Figure, Code, Verdict, Attachment]  # noqa: UP007 (a runtime alias)
"""Anything a section holds, in reading order."""


@dataclass(frozen=True)
class Section:
    """A titled part of a study: its blocks, then its subsections."""

    title: str
    blocks: tuple[Block, ...] = ()
    sections: tuple[Section, ...] = ()


@dataclass(frozen=True)
class Fact:
    """One entry of a study's provenance; ``blocks`` empty means the folder does not hold it, ``note`` says why."""

    name: str
    blocks: tuple[Block, ...] = ()
    note: str = ""

    @property
    def present(self) -> bool:
        """Whether the study holds this fact."""
        return bool(self.blocks)


@dataclass(frozen=True)
class Study:
    """One study: what the page of a report folder shows.

    Attributes:
        title: The study's title.
        intro: What comes before its first section.
        sections: Its sections in reading order.
        provenance: Commands, versions, physics, seeds, budgets, cost: present or said absent.
        files: The folder's other files (CSVs as tables), for download.
        source: Where it came from (the folder's path), shown under the title.
        answers: What it answers, in a sentence (for an index).
        physics: The physics it was made under, in words; empty when its source does not say.
        simulated: False when none of its runs is a simulation (it has no physics to state).
        anchor: Its id inside an index page (its sections' and files' ids start with it); empty alone.
        links: Link targets the page rewrites, as (target, ``#id``) pairs: a file it embeds, a study it holds.
    """

    title: str
    intro: tuple[Block, ...] = ()
    sections: tuple[Section, ...] = ()
    provenance: tuple[Fact, ...] = ()
    files: tuple[Attachment, ...] = ()
    source: str = ""
    answers: str = ""
    physics: tuple[str, ...] = ()
    simulated: bool = True
    anchor: str = ""
    links: tuple[tuple[str, str], ...] = ()

    def blocks(self) -> list[Block]:
        """Every block of its intro and sections, in reading order (not its provenance or files)."""
        return every_block(self.intro, self.sections)


@dataclass(frozen=True)
class Index:
    """A folder of studies (and of folders of studies): what each answers and under which physics, each embedded.

    ``intro`` and ``sections`` are the folder's own README, when it has one; ``anchor`` and ``links``
    as for :class:`Study`.
    """

    title: str
    entries: tuple[Study | Index, ...]
    intro: tuple[Block, ...] = ()
    sections: tuple[Section, ...] = ()
    source: str = ""
    anchor: str = ""
    links: tuple[tuple[str, str], ...] = ()


def walk_sections(sections: tuple[Section, ...]) -> list[Section]:
    """Every section and subsection, depth first in reading order."""
    out: list[Section] = []
    for s in sections:
        out.append(s)
        out.extend(walk_sections(s.sections))
    return out


def every_block(intro: tuple[Block, ...], sections: tuple[Section, ...]) -> list[Block]:
    """The intro's blocks, then each section's and subsection's, in reading order."""
    return list(intro) + [b for s in walk_sections(sections) for b in s.blocks]
