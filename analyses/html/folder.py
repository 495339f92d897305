"""A report folder read into a page's document: a study (README, figures, CSVs, summary JSON) or an index of them.

A folder is an index when a folder below it holds a study (``reports/``, and an archive folder
inside it); otherwise it is a study when it holds a README.md or a summary.json. Anything else
is refused with one line. Nothing here writes.
"""

from __future__ import annotations

import csv
import io
import json
import mimetypes
import re
from pathlib import Path
from typing import Any

from analyses.html.document import (
    Attachment,
    Effect,
    Fact,
    Figure,
    Index,
    Prose,
    Section,
    Study,
    Table,
    Verdict,
)
from analyses.html.inline import plain_text, slug
from analyses.html.markdown import Markdown, read_markdown
from analyses.html.provenance import physics_texts, provenance
from landscape.errors import InputError

IMAGE_TYPES = {".png": "image/png", ".jpg": "image/jpeg", ".jpeg": "image/jpeg", ".gif": "image/gif",
               ".svg": "image/svg+xml", ".webp": "image/webp"}
"""The figures a page embeds, by suffix."""

MAX_CSV_ROWS = 500
"""Rows of a CSV shown in the page; the download holds them all."""

MAX_FILE_BYTES = 2_000_000
"""Files larger than this are listed, not embedded (a page stays one that a browser opens at once)."""

_STUDY_FILES = ("README.md", "summary.json")


def holds_study(path: Path) -> bool:
    """Whether a folder is a study or holds one somewhere below it."""
    if any((path / name).is_file() for name in _STUDY_FILES):
        return True
    return any(holds_study(d) for d in _subfolders(path))


def _subfolders(path: Path) -> list[Path]:
    return sorted(d for d in path.iterdir() if d.is_dir() and not d.name.startswith((".", "_")))


def read_folder(path: str | Path) -> Study | Index:
    """The study a folder holds, or the index of the studies below it.

    Raises:
        InputError: If the path is missing, not a folder, or holds no study.
    """
    p = Path(path)
    if not p.exists():
        raise InputError(f"{p} does not exist; pass a report folder (one with a README.md or summary.json, "
                         "or a folder of them such as reports/)")
    if not p.is_dir():
        raise InputError(f"{p} is a file, not a report folder; pass the folder that holds it")
    if any(holds_study(d) for d in _subfolders(p)):
        return _read_index(p, p.name or p.resolve().name)
    if not holds_study(p):
        raise InputError(f"{p} holds no study: no README.md or summary.json in it or in any folder below it; "
                         "pass a report folder such as reports/replication")
    return read_study(p)


def _read_text(path: Path) -> str:
    try:
        return path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read {path}: {getattr(exc, 'strerror', None) or exc}") from None


def _figure_loader(folder: Path) -> Any:
    def load(src: str) -> Figure:
        target = folder / src
        mime = IMAGE_TYPES.get(target.suffix.lower())
        if "://" in src or mime is None or not target.is_file():
            return Figure(src, src, None, mime or "image/png")
        return Figure(src, src, target.read_bytes(), mime)
    return load


def _readme(folder: Path) -> Markdown | None:
    path = folder / "README.md"
    if not path.is_file():
        return None
    return read_markdown(_read_text(path), _figure_loader(folder))


def _summary(folder: Path) -> tuple[dict[str, Any] | None, Attachment | None, str]:
    path = folder / "summary.json"
    if not path.is_file():
        return None, None, ""
    data = path.read_bytes()
    file = Attachment("summary.json", data, "application/json")
    try:
        summary = json.loads(data.decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        return None, file, f"summary.json could not be read ({exc}); the facts below come from the README alone"
    if not isinstance(summary, dict):
        return None, file, "summary.json is not a JSON object; the facts below come from the README alone"
    return summary, file, ""


def csv_table(name: str, data: bytes) -> Table | None:
    """A CSV file's first rows as a plain table; None when it is not UTF-8 CSV."""
    try:
        rows = list(csv.reader(io.StringIO(data.decode("utf-8"))))
    except (UnicodeDecodeError, csv.Error):
        return None
    if not rows:
        return None
    body = rows[1:]
    return Table(tuple(rows[0]), tuple(tuple(r) for r in body[:MAX_CSV_ROWS]), caption=name,
                 total_rows=len(body) if len(body) > MAX_CSV_ROWS else None)


def _files(folder: Path, referenced: set[str]) -> tuple[list[Attachment], list[Figure], list[str]]:
    """The folder's other files: attachments (CSVs with their tables), unreferenced figures, files too large."""
    files, figures, large = [], [], []
    for f in sorted(p for p in folder.iterdir() if p.is_file() and not p.name.startswith(".")):
        if f.name in _STUDY_FILES or f.name in referenced or f.suffix.lower() in (".html", ".htm"):
            continue  # a page made from the folder is not part of it
        size = f.stat().st_size
        mime = IMAGE_TYPES.get(f.suffix.lower())
        if size > MAX_FILE_BYTES:
            large.append(f"{f.name} ({size / 1e6:.1f} MB)")
        elif mime is not None:
            figures.append(Figure(f.name, f.name, f.read_bytes(), mime))
        else:
            data = f.read_bytes()
            kind = "text/csv" if f.suffix.lower() == ".csv" else mimetypes.guess_type(f.name)[0]
            table = csv_table(f.name, data) if kind == "text/csv" else None
            files.append(Attachment(f.name, data, kind or "application/octet-stream", table))
    return files, figures, large


def _verdicts(summary: dict[str, Any] | None) -> Section | None:
    """A 'Verdicts' section from a summary's ``verdicts`` list (claim, outcome, effect {name, value, low, high})."""
    raw = (summary or {}).get("verdicts")
    if not isinstance(raw, list) or not raw:
        return None
    verdicts = []
    for v in raw:
        if not isinstance(v, dict) or "claim" not in v:
            continue
        e = v.get("effect")
        effect = Effect(str(e.get("name", "effect")), float(e["value"]), e.get("low"), e.get("high"),
                        float(e.get("level", 0.95))) if isinstance(e, dict) and "value" in e else None
        verdicts.append(Verdict(str(v["claim"]), str(v.get("outcome", "")), effect, v.get("p"),
                                str(v.get("test", "")), v.get("detectable")))
    return Section("Verdicts", tuple(verdicts)) if verdicts else None


def _figure_names(readme: Markdown | None) -> set[str]:
    return {b.name for b in (readme.blocks() if readme else []) if isinstance(b, Figure) and b.data is not None}


def read_study(folder: str | Path, *, answers: str = "", anchor: str = "") -> Study:
    """One study folder as a document: README sections, figures, files, verdicts and provenance.

    Args:
        folder: The study's folder.
        answers: What it answers, when an index says so.
        anchor: Its id inside an index page; empty for a page of its own.
    """
    p = Path(folder)
    readme = _readme(p)
    summary, summary_file, problem = _summary(p)
    files, figures, large = _files(p, _figure_names(readme))
    sections = list(readme.sections) if readme else []
    if (v := _verdicts(summary)) is not None:
        sections.append(v)
    if figures:
        sections.append(Section("Other figures", (Prose("Figures in the folder that its README does not show."),
                                                  *figures)))
    facts = list(provenance(summary, readme, summary_file, problem))
    if large:
        facts.append(Fact("Files not embedded", (Prose("Too large to embed; open them from the folder: "
                                                       + ", ".join(large) + "."),)))
    prefix = f"{anchor}-" if anchor else ""
    links = tuple((f.name, f"#{prefix}file-{slug(f.name)}") for f in files)
    return Study(title=readme.title if readme and readme.title else p.name, intro=readme.intro if readme else (),
                 sections=tuple(sections), provenance=tuple(facts), files=tuple(files), source=str(p),
                 answers=answers, physics=physics_texts(summary, readme), anchor=anchor, links=links)


def _answers(readme: Markdown | None) -> dict[str, str]:
    """What an index's README says each linked folder shows: the 'what ...' column of its tables, by folder name."""
    out: dict[str, str] = {}
    for t in (b for b in (readme.blocks() if readme else []) if isinstance(b, Table)):
        what = next((i for i, c in enumerate(t.columns) if c.lower().startswith("what")), None)
        if what is None:
            continue
        for row in t.rows:
            for cell in row:
                for m in re.finditer(r"\]\(([^)\s]+)\)", cell):
                    if "://" not in m.group(1):
                        out.setdefault(m.group(1).split("/")[0], plain_text(row[what]))
    return out


def _read_index(folder: Path, title: str, anchor: str = "") -> Index:
    readme = _readme(folder)
    answers = _answers(readme)
    subs = [d for d in _subfolders(folder) if holds_study(d)]
    order = list(answers)  # the README's own order first (current studies at the top), then the rest by name
    subs.sort(key=lambda d: (order.index(d.name) if d.name in order else len(order), d.name))
    entries: list[Study | Index] = []
    links: list[tuple[str, str]] = []
    for d in subs:
        sub_anchor = f"{anchor or 'study'}-{slug(d.name)}"
        if any(holds_study(s) for s in _subfolders(d)):
            entries.append(_read_index(d, d.name, sub_anchor))
        else:
            entries.append(read_study(d, answers=answers.get(d.name, ""), anchor=sub_anchor))
        links += [(f"{d.name}/README.md", f"#{sub_anchor}"), (f"{d.name}/", f"#{sub_anchor}"),
                  (d.name, f"#{sub_anchor}")]
    return Index(title=readme.title if readme and readme.title else title, entries=tuple(entries),
                 intro=readme.intro if readme else (), sections=readme.sections if readme else (),
                 source=str(folder), anchor=anchor, links=tuple(links))

