"""A report folder read into a page's document: a study (README, figures, CSVs, summary JSON) or an index of them.

A folder is an index when a folder below it holds a study (``reports/``, and an archive folder
inside it); otherwise it is a study when it holds a README.md or a summary.json. Anything else
is refused with one line. Nothing here writes.

Only regular files and folders inside the folder are read: a symbolic link is never followed (a
``passwd.csv -> /etc/passwd`` or a ``loop -> .`` is listed as skipped, said so on the page), a
figure's path may not leave the folder, folders are read :data:`MAX_DEPTH` deep at most, and sizes
are bounded (:data:`MAX_TEXT_BYTES` for a README or summary, :data:`MAX_FILE_BYTES` a file embedded,
:data:`MAX_PAGE_BYTES` in all), so a page stays one a browser opens.
"""

from __future__ import annotations

import csv
import io
import json
import mimetypes
import os
import re
import stat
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
from analyses.html.provenance import physics_texts, provenance, simulated
from landscape.errors import InputError

IMAGE_TYPES = {".png": "image/png", ".jpg": "image/jpeg", ".jpeg": "image/jpeg", ".gif": "image/gif",
               ".svg": "image/svg+xml", ".webp": "image/webp"}
"""The figures a page embeds, by suffix."""

MAX_CSV_ROWS = 500
"""Rows of a CSV shown in the page; the download holds them all."""

MAX_FILE_BYTES = 2_000_000
"""Files larger than this are listed, not embedded (a page stays one that a browser opens at once)."""

MAX_TEXT_BYTES = 2_000_000
"""The largest README.md or summary.json a page renders (a longer one is refused: shorten it)."""

MAX_PAGE_BYTES = 50_000_000
"""The most file bytes one page embeds in all; files beyond it are listed, not embedded."""

MAX_DEPTH = 8
"""How many folders deep an index is read (reports/ is 2)."""

_STUDY_FILES = ("README.md", "summary.json")


class _Budget:
    """What a page may still embed, in bytes, over every study of it."""

    def __init__(self) -> None:
        self.left = MAX_PAGE_BYTES

    def take(self, size: int) -> bool:
        if size > MAX_FILE_BYTES or size > self.left:
            return False
        self.left -= size
        return True


def is_regular(path: Path) -> bool:
    """Whether ``path`` is a regular file itself (not a link to one, not a device or a pipe)."""
    try:
        return stat.S_ISREG(os.lstat(path).st_mode)
    except (OSError, ValueError):
        return False


def _is_folder(path: Path) -> bool:
    try:
        return stat.S_ISDIR(os.lstat(path).st_mode)
    except (OSError, ValueError):
        return False


def _inside(folder: Path, src: str) -> Path | None:
    """The regular file ``src`` names inside ``folder``, through no link and not above it; else ``None``."""
    parts = Path(src).parts
    if not parts or Path(src).is_absolute() or ".." in parts:
        return None
    target = folder
    for part in parts[:-1]:
        target = target / part
        if not _is_folder(target):
            return None
    target = target / parts[-1]
    return target if is_regular(target) else None


def holds_study(path: Path, depth: int = 0) -> bool:
    """Whether a folder is a study or holds one somewhere below it (links not followed, :data:`MAX_DEPTH` deep)."""
    if any(is_regular(path / name) for name in _STUDY_FILES):
        return True
    return depth < MAX_DEPTH and any(holds_study(d, depth + 1) for d in _subfolders(path))


def _subfolders(path: Path) -> list[Path]:
    try:
        return sorted(d for d in path.iterdir() if _is_folder(d) and not d.name.startswith((".", "_")))
    except OSError:
        return []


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
    budget = _Budget()
    if any(holds_study(d, 1) for d in _subfolders(p)):
        return _read_index(p, p.name or p.resolve().name, budget=budget)
    if not holds_study(p):
        raise InputError(f"{p} holds no study: no README.md or summary.json in it or in any folder below it "
                         "(links are not followed); pass a report folder such as reports/replication")
    return read_study(p, budget=budget)


def _read_bounded(path: Path) -> bytes:
    """A README or summary, refused above :data:`MAX_TEXT_BYTES` (a page renders it whole)."""
    try:
        size = path.stat().st_size
        if size > MAX_TEXT_BYTES:
            raise InputError(f"{path} is {size / 1e6:.1f} MB, above the {MAX_TEXT_BYTES / 1e6:g} MB a page renders; "
                             "shorten it, or move the bulk into a file beside it")
        return path.read_bytes()[:MAX_TEXT_BYTES]
    except OSError as exc:
        raise InputError(f"cannot read {path}: {exc.strerror}") from None


def _read_text(path: Path) -> str:
    try:
        return _read_bounded(path).decode("utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read {path}: {getattr(exc, 'strerror', None) or exc}") from None


def _figure_loader(folder: Path, budget: _Budget) -> Any:
    def load(src: str) -> Figure:
        target = None if "://" in src else _inside(folder, src)
        mime = IMAGE_TYPES.get(Path(src).suffix.lower())
        if target is None or mime is None or not budget.take(target.stat().st_size):
            return Figure(src, src, None, mime or "image/png")  # named but not embedded: the page says so
        return Figure(src, src, target.read_bytes(), mime)
    return load


def _readme(folder: Path, budget: _Budget) -> Markdown | None:
    path = folder / "README.md"
    if not is_regular(path):
        return None
    return read_markdown(_read_text(path), _figure_loader(folder, budget))


def _summary(folder: Path) -> tuple[dict[str, Any] | None, Attachment | None, str]:
    path = folder / "summary.json"
    if not is_regular(path):
        return None, None, ""
    data = _read_bounded(path)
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


def _files(folder: Path, referenced: set[str], budget: _Budget) -> tuple[list[Attachment], list[Figure], list[str]]:
    """The folder's other files: attachments (CSVs with their tables), unreferenced figures, files not embedded."""
    files, figures, large = [], [], []
    for f in sorted(p for p in folder.iterdir() if not p.name.startswith(".")):
        if _is_folder(f):
            continue
        if not is_regular(f):
            large.append(f"{f.name} (a link or special file: only regular files inside the folder are read)")
            continue
        if f.name in _STUDY_FILES or f.name in referenced or f.suffix.lower() in (".html", ".htm"):
            continue  # a page made from the folder is not part of it
        size = f.stat().st_size
        mime = IMAGE_TYPES.get(f.suffix.lower())
        if not budget.take(size):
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


def read_study(folder: str | Path, *, answers: str = "", anchor: str = "", budget: _Budget | None = None) -> Study:
    """One study folder as a document: README sections, figures, files, verdicts and provenance.

    Args:
        folder: The study's folder.
        answers: What it answers, when an index says so.
        anchor: Its id inside an index page; empty for a page of its own.
        budget: What the page may still embed (a page of its own: :data:`MAX_PAGE_BYTES`).
    """
    p = Path(folder)
    budget = _Budget() if budget is None else budget
    readme = _readme(p, budget)
    summary, summary_file, problem = _summary(p)
    files, figures, large = _files(p, _figure_names(readme), budget)
    sections = list(readme.sections) if readme else []
    if (v := _verdicts(summary)) is not None:
        sections.append(v)
    if figures:
        sections.append(Section("Other figures", (Prose("Figures in the folder that its README does not show."),
                                                  *figures)))
    facts = list(provenance(summary, readme, summary_file, problem))
    if large:
        facts.append(Fact("Files not embedded", (Prose("Too large to embed (over "
                                                       f"{MAX_FILE_BYTES / 1e6:g} MB each, {MAX_PAGE_BYTES / 1e6:g} MB "
                                                       "a page) or not regular files; open them from the folder: "
                                                       + ", ".join(large) + "."),)))
    prefix = f"{anchor}-" if anchor else ""
    links = tuple((f.name, f"#{prefix}file-{slug(f.name)}") for f in files)
    return Study(title=readme.title if readme and readme.title else p.name, intro=readme.intro if readme else (),
                 sections=tuple(sections), provenance=tuple(facts), files=tuple(files), source=str(p),
                 answers=answers, physics=physics_texts(summary, readme), simulated=simulated(summary), anchor=anchor,
                 links=links)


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


def _read_index(folder: Path, title: str, anchor: str = "", *, budget: _Budget, depth: int = 0) -> Index:
    readme = _readme(folder, budget)
    answers = _answers(readme)
    subs = [d for d in _subfolders(folder) if holds_study(d, depth + 1)] if depth < MAX_DEPTH else []
    order = list(answers)  # the README's own order first (current studies at the top), then the rest by name
    subs.sort(key=lambda d: (order.index(d.name) if d.name in order else len(order), d.name))
    entries: list[Study | Index] = []
    links: list[tuple[str, str]] = []
    for d in subs:
        sub_anchor = f"{anchor or 'study'}-{slug(d.name)}"
        if depth + 1 < MAX_DEPTH and any(holds_study(s, depth + 2) for s in _subfolders(d)):
            entries.append(_read_index(d, d.name, sub_anchor, budget=budget, depth=depth + 1))
        else:
            entries.append(read_study(d, answers=answers.get(d.name, ""), anchor=sub_anchor, budget=budget))
        links += [(f"{d.name}/README.md", f"#{sub_anchor}"), (f"{d.name}/", f"#{sub_anchor}"),
                  (d.name, f"#{sub_anchor}")]
    return Index(title=readme.title if readme and readme.title else title, entries=tuple(entries),
                 intro=readme.intro if readme else (), sections=readme.sections if readme else (),
                 source=str(folder), anchor=anchor, links=tuple(links))

