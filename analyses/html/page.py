"""A study (or an index of studies) as one self-contained HTML page, and writing it without half-written files.

The page takes only :mod:`analyses.html.document` values, so a study's renderer can hand it
results as well as the folder reader can hand it a README. Everything the page shows is inside
it: figures as base64 data URIs, files as downloads, the style and the sort script inline, and a
Content-Security-Policy that lets it load nothing else. The same document gives the same bytes.
"""

from __future__ import annotations

import base64
import html
import os
import tempfile
from collections.abc import Callable
from dataclasses import replace
from importlib import metadata
from pathlib import Path

from analyses.html.assets import CSP, SCRIPT, STYLE
from analyses.html.document import (
    Attachment,
    Block,
    Code,
    Fact,
    Figure,
    Index,
    Item,
    Items,
    Prose,
    Section,
    Study,
    Table,
    Verdict,
    walk_sections,
)
from analyses.html.inline import inline_html, plain_text, slug
from landscape.errors import InputError

Link = Callable[[str], str]


class _Ids:
    """The page's ids, each given once (two sections of one title get ``-2``, ``-3``...)."""

    def __init__(self) -> None:
        self.used: set[str] = set()

    def take(self, base: str) -> str:
        name, n = base, 2
        while name in self.used:
            name, n = f"{base}-{n}", n + 1
        self.used.add(name)
        return name


def _e(text: str) -> str:
    return html.escape(text, quote=True)


def _data_uri(mime: str, data: bytes) -> str:
    return f"data:{mime};base64,{base64.b64encode(data).decode('ascii')}"


def _heading(level: int, text: str, link: Link, id_: str = "") -> str:
    tag = f"h{min(level, 6)}"
    attr = f' id="{_e(id_)}"' if id_ else ""
    return f"<{tag}{attr}>{inline_html(text, link)}</{tag}>"


def _number(x: float) -> str:
    return f"{x:.3g}"


def _table(t: Table, link: Link) -> str:
    cell = (lambda c: inline_html(c, link)) if t.markdown else (lambda c: _e(c))
    width = len(t.columns)
    head = "".join(f'<th scope="col">{cell(c)}</th>' for c in t.columns)
    rows = "".join("<tr>" + "".join(f"<td>{cell(c)}</td>" for c in (*r[:width], *([""] * (width - len(r)))))
                   + "</tr>" for r in t.rows)
    caption = f'<p class="caption">{cell(t.caption)}</p>' if t.caption else ""
    more = (f'<p class="muted">The first {len(t.rows)} of {t.total_rows} rows; the file holds them all.</p>'
            if t.total_rows is not None else "")
    return (f'<div class="table">{caption}<table class="sortable"><thead><tr>{head}</tr></thead>'
            f"<tbody>{rows}</tbody></table>{more}</div>")


def _figure(f: Figure, link: Link) -> str:
    if f.data is None:
        return (f'<figure class="missing"><p class="warning">Not embedded: <code>{_e(f.name)}</code> '
                f"({_e(f.alt)}) is named here but the folder does not hold it.</p></figure>")
    caption = inline_html(f.alt, link) if f.alt and f.alt != f.name else ""
    sep = " &mdash; " if caption else ""
    return (f'<figure><img src="{_data_uri(f.mime, f.data)}" alt="{_e(plain_text(f.alt) or f.name)}">'
            f"<figcaption>{caption}{sep}<code>{_e(f.name)}</code></figcaption></figure>")


def _items(items: tuple[Item, ...], ordered: bool, link: Link) -> str:
    tag = "ol" if ordered else "ul"
    inner = "".join(f"<li>{inline_html(i.text, link)}{_items(i.children, False, link) if i.children else ''}</li>"
                    for i in items)
    return f"<{tag}>{inner}</{tag}>"


def _verdict(v: Verdict, link: Link) -> str:
    rows = []
    if v.effect is not None:
        e = v.effect
        interval = (f"[{_number(e.low)}, {_number(e.high)}] ({e.level:.0%} interval)"
                    if e.low is not None and e.high is not None else "no interval given")
        rows.append(("effect size", f"{_e(e.name)} = {_number(e.value)} {interval}"))
    else:
        rows.append(("effect size", "not measured"))
    if v.p_value is not None:
        rows.append(("p", _number(v.p_value) + (f" ({_e(v.test)})" if v.test else "")))
    elif v.test:
        rows.append(("test", _e(v.test)))
    rows.append(("smallest detectable effect", _number(v.detectable) if v.detectable is not None else "not stated"))
    dl = "".join(f"<dt>{k}</dt><dd>{val}</dd>" for k, val in rows)
    return (f'<div class="verdict"><p class="claim">{inline_html(v.claim, link)}</p>'
            f'<p class="outcome">{inline_html(v.outcome, link)}</p><dl>{dl}</dl></div>')


def _attachment(a: Attachment, prefix: str, ids: _Ids, link: Link) -> str:
    id_ = ids.take(f"{prefix}file-{slug(a.name)}")
    line = (f'<a download="{_e(a.name)}" href="{_data_uri(a.mime, a.data)}">{_e(a.name)}</a> '
            f'<span class="muted">({len(a.data) / 1e3:.1f} kB, download)</span>')
    if a.table is None:
        return f'<div class="file" id="{id_}"><p>{line}</p></div>'
    n = a.table.total_rows if a.table.total_rows is not None else len(a.table.rows)
    return (f'<div class="file" id="{id_}"><details><summary>{line}: a table of {n} rows, shown on a click'
            f"</summary>{_table(a.table, link)}</details></div>")


def _block(b: Block, prefix: str, ids: _Ids, link: Link) -> str:
    if isinstance(b, Prose):
        return f"<p>{inline_html(b.text, link)}</p>"
    if isinstance(b, Items):
        return _items(b.items, b.ordered, link)
    if isinstance(b, Table):
        return _table(b, link)
    if isinstance(b, Figure):
        return _figure(b, link)
    if isinstance(b, Code):
        lang = f' class="language-{_e(b.language)}"' if b.language else ""
        return f"<pre><code{lang}>{html.escape(b.text, quote=False)}</code></pre>"
    if isinstance(b, Verdict):
        return _verdict(b, link)
    return _attachment(b, prefix, ids, link)


def _blocks(blocks: tuple[Block, ...], prefix: str, ids: _Ids, link: Link) -> str:
    return "".join(_block(b, prefix, ids, link) for b in blocks)


def _section(s: Section, level: int, prefix: str, ids: _Ids, link: Link, id_: str = "") -> str:
    id_ = id_ or ids.take(prefix + slug(s.title))
    inner = "".join(_section(c, level + 1, prefix, ids, link) for c in s.sections)
    return (f'<section id="{id_}">{_heading(level, s.title, link)}{_blocks(s.blocks, prefix, ids, link)}'
            f"{inner}</section>")


def _provenance(facts: tuple[Fact, ...], level: int, prefix: str, ids: _Ids, link: Link, id_: str) -> str:
    present = [f for f in facts if f.present]
    absent = [f for f in facts if not f.present]
    out = [f'<section id="{id_}" class="provenance">', _heading(level, "Provenance", link),
           "<p>What the folder records about how it was made. Present: "
           + (_e(", ".join(f.name for f in present)) or "nothing") + ". Absent: "
           + (_e(", ".join(f.name for f in absent)) or "nothing") + ".</p>"]
    for f in present:
        note = f'<p class="warning">{_e(f.note)}</p>' if f.note else ""
        out.append(f'<div class="fact" id="{ids.take(prefix + "provenance-" + slug(f.name))}">'
                   f"{_heading(level + 1, f.name, link)}{note}{_blocks(f.blocks, prefix, ids, link)}</div>")
    if absent:
        out.append(f'<div class="fact" id="{ids.take(prefix + "provenance-absent")}">'
                   + _heading(level + 1, "Absent", link) + '<ul class="absent">'
                   + "".join(f"<li><strong>{_e(f.name)}</strong>: <span>{_e(f.note)}</span></li>" for f in absent)
                   + "</ul></div>")
    return "".join(out) + "</section>"


def _linker(links: tuple[tuple[str, str], ...], outer: Link | None = None) -> Link:
    table = dict(links)
    return lambda href: table.get(href, outer(href) if outer else href)


def _physics_line(physics: tuple[str, ...]) -> str:
    if not physics:
        return '<p class="physics unknown"><strong>Physics:</strong> not stated in the folder.</p>'
    return "".join(f'<p class="physics"><strong>Physics:</strong> {_e(p)}.</p>' for p in physics)


def _toc(entries: list[tuple[str, str]]) -> str:
    return ('<nav class="toc"><strong>Contents</strong><ul>'
            + "".join(f'<li><a href="#{_e(i)}">{_e(t)}</a></li>' for i, t in entries) + "</ul></nav>")


def _study(st: Study, level: int, ids: _Ids) -> str:
    prefix = f"{st.anchor}-" if st.anchor else ""
    # a README's link to its own section ("#the-claims") lands on that section's id, which an index prefixes
    link = _linker(st.links, lambda href: f"#{prefix}{href[1:]}" if prefix and href[:1] == "#" and href[1:] else href)
    article_id = ids.take(st.anchor or "study")
    body = [_blocks(st.intro, prefix, ids, link)]
    toc = []
    for s in st.sections:
        id_ = ids.take(prefix + slug(s.title))
        toc.append((id_, plain_text(s.title)))
        body.append(_section(s, level + 1, prefix, ids, link, id_))
    prov_id = ids.take(prefix + "provenance")
    toc.append((prov_id, "Provenance"))
    body.append(_provenance(st.provenance, level + 1, prefix, ids, link, prov_id))
    if st.files:
        files_id = ids.take(prefix + "files")
        toc.append((files_id, "Files"))
        body.append(f'<section id="{files_id}">{_heading(level + 1, "Files", link)}'
                    + "".join(_attachment(a, prefix, ids, link) for a in st.files) + "</section>")
    source = f'<p class="source">From <code>{_e(st.source)}</code></p>' if st.source else ""
    return (f'<article class="study" id="{article_id}">{_heading(level, st.title, link)}{source}'
            f"{_physics_line(st.physics) if st.simulated else ''}{_toc(toc)}{''.join(body)}</article>")


def _counts(entry: Study | Index) -> str:
    if isinstance(entry, Index):
        return f"{len(entry.entries)} entries"
    blocks = entry.blocks()
    figures = sum(isinstance(b, Figure) for b in blocks)
    tables = sum(isinstance(b, Table) for b in blocks)
    sections = len(walk_sections(entry.sections))
    return f"{sections} sections, {figures} figures, {tables} tables, {len(entry.files)} files"


def _index(ix: Index, level: int, ids: _Ids) -> str:
    prefix = f"{ix.anchor}-" if ix.anchor else ""
    link = _linker(ix.links)
    article_id = ids.take(ix.anchor or "index")
    studies_id = ids.take(prefix + "studies")
    # every entry needs an anchor for the table's links; a document built by hand may leave them empty
    entries = [e if e.anchor else replace(e, anchor=f"{ix.anchor or 'study'}-{slug(e.title)}-{i + 1}")
               for i, e in enumerate(ix.entries)]
    ix = replace(ix, entries=tuple(entries))
    rows = []
    for e in ix.entries:
        name = Path(e.source).name or e.source
        if isinstance(e, Index):
            what, physics = f"a folder of {len(e.entries)}: see its own table below", "see its studies"
        else:
            what = e.answers or "its README does not say beyond its title"
            physics = ("; ".join(e.physics) if e.physics else "not stated in the folder" if e.simulated
                       else "none (not a simulation)")
        rows.append(f'<tr><td><a href="#{_e(e.anchor)}"><strong>{_e(e.title)}</strong></a><br>'
                    f"<code>{_e(name)}/</code></td><td>{_e(what)}</td><td>{_e(physics)}</td>"
                    f"<td>{_counts(e)}</td></tr>")
    table = ('<div class="table"><table class="sortable studies"><thead><tr><th scope="col">study</th>'
             '<th scope="col">what it answers</th><th scope="col">physics</th><th scope="col">holds</th>'
             f"</tr></thead><tbody>{''.join(rows)}</tbody></table></div>")
    parts = [f'<section id="{studies_id}">{_heading(level + 1, "Studies", link)}'
             f'<p>{len(ix.entries)} entries, in the order the folder\'s README lists them; each is embedded '
             f"below.</p>{table}</section>"]
    toc = [(studies_id, "Studies")] + [(e.anchor, e.title) for e in ix.entries]
    parts += [_index(e, level + 1, ids) if isinstance(e, Index) else _study(e, level + 1, ids) for e in ix.entries]
    if ix.intro or ix.sections:
        about_id = ids.take(prefix + "readme")
        toc.append((about_id, "The folder's README"))
        parts.append(f'<section id="{about_id}">{_heading(level + 1, "The folder" + chr(39) + "s README", link)}'
                     + _blocks(ix.intro, prefix, ids, link)
                     + "".join(_section(s, level + 2, prefix, ids, link) for s in ix.sections) + "</section>")
    source = f'<p class="source">From <code>{_e(ix.source)}</code></p>' if ix.source else ""
    return (f'<article class="index" id="{article_id}">{_heading(level, ix.title, link)}{source}{_toc(toc)}'
            f"{''.join(parts)}</article>")


def build_page(doc: Study | Index) -> str:
    """The whole page of a study or an index, as one HTML string with nothing outside it."""
    ids = _Ids()
    body = _index(doc, 1, ids) if isinstance(doc, Index) else _study(doc, 1, ids)
    try:
        version = metadata.version("landscape")
    except metadata.PackageNotFoundError:
        version = "unknown"
    return ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            f'<meta http-equiv="Content-Security-Policy" content="{CSP}">'
            '<meta name="viewport" content="width=device-width, initial-scale=1">'
            f'<link rel="icon" href="data:,"><title>{_e(plain_text(doc.title))}</title><style>{STYLE}</style>'
            f"</head><body><main>{body}<footer>Made by <code>landscape report</code> (landscape {_e(version)}) "
            f"from <code>{_e(doc.source)}</code>: one file, nothing fetched.</footer></main>"
            f"<script>{SCRIPT}</script></body></html>\n")


def check_writable(out: str | Path) -> Path:
    """The page's path, once it is known that a page can be written there.

    Raises:
        InputError: If the name is not ``.html``, names a folder, or its folder is missing or not writable.
    """
    p = Path(out)
    if p.suffix.lower() not in (".html", ".htm"):
        raise InputError(f"--out {p} must end in .html (a page, never a README or a store)")
    if p.is_dir():
        raise InputError(f"--out {p} is a folder; pass a file name such as {p / 'report.html'}")
    parent = p.parent if str(p.parent) else Path(".")
    if parent.exists() and not parent.is_dir():
        raise InputError(f"cannot write {p}: {parent} is a file, not a folder; pass another --out")
    if not parent.is_dir():
        raise InputError(f"cannot write {p}: its folder {parent} does not exist; create it or pass another --out")
    if not os.access(parent, os.W_OK | os.X_OK) or (p.exists() and not os.access(p, os.W_OK)):
        raise InputError(f"cannot write {p}: permission denied; pass another --out")
    return p


def write_page(out: str | Path, page: str) -> Path:
    """Writes the page whole or not at all (a temporary file beside it, renamed over it).

    Raises:
        InputError: If it cannot be written; nothing is left behind.
    """
    p = check_writable(out)
    parent = p.parent if str(p.parent) else Path(".")
    tmp = None
    try:
        with tempfile.NamedTemporaryFile("w", encoding="utf-8", dir=parent, prefix=f".{p.name}.", suffix=".tmp",
                                         delete=False) as f:
            tmp = Path(f.name)
            f.write(page)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # as a plain open() would have made it, not the temporary file's 0600
        os.replace(tmp, p)
    except OSError as exc:
        if tmp is not None:
            tmp.unlink(missing_ok=True)
        raise InputError(f"cannot write {p}: {exc.strerror}; pass another --out") from None
    return p
