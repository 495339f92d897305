"""``landscape report``: one self-contained HTML page for a report folder, or an index of a folder of them."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from analyses.html.document import Figure, Index, Study, Table, walk_sections
from analyses.html.folder import read_folder
from analyses.html.page import build_page, check_writable, write_page


def _studies(doc: Study | Index) -> list[Study]:
    if isinstance(doc, Study):
        return [doc]
    return [s for e in doc.entries for s in _studies(e)]


def _summary(doc: Study | Index) -> str:
    studies = _studies(doc)
    blocks = [b for st in studies for b in st.blocks()]
    figures = [b for b in blocks if isinstance(b, Figure)]
    missing = sum(f.data is None for f in figures)
    tables = sum(isinstance(b, Table) for b in blocks) + sum(a.table is not None for st in studies for a in st.files)
    absent = sorted({f.name for st in studies for f in st.provenance if not f.present})
    text = (f"{len(studies)} stud{'y' if len(studies) == 1 else 'ies'}, "
            f"{sum(len(walk_sections(st.sections)) for st in studies)} sections, {len(figures)} figures embedded"
            + (f" ({missing} named but missing)" if missing else "") + f", {tables} tables")
    return text + (f"; absent from the provenance: {', '.join(absent)}" if absent else "")


def run(args: argparse.Namespace) -> int:
    """Reads the folder, builds the page and writes it whole (nothing is written when anything is wrong)."""
    folder = Path(args.folder)
    out = Path(args.out) if args.out else Path(f"{folder.resolve().name or 'report'}.html")
    check_writable(out)  # before the work, so a bad --out costs nothing
    doc = read_folder(folder)
    page = build_page(doc)
    write_page(out, page)
    print(f"{out}: {len(page.encode('utf-8')) / 1e6:.2f} MB, {_summary(doc)}")
    return 0


def add_command(sub: Any) -> None:
    """Registers ``landscape report``."""
    p = sub.add_parser("report",
                       description="Write one HTML page for a report folder: its README rendered, every figure "
                                   "embedded, tables sortable by a click on a header, CSVs as tables and downloads, "
                                   "and the provenance the folder records (commands, stores, versions, physics, GA, "
                                   "seeds, settings, cost), saying what is absent. On a folder of report folders "
                                   "(reports/) the page is an index: what each study answers and under which "
                                   "physics, each embedded. The page loads nothing from outside itself.")
    p.add_argument("folder", metavar="FOLDER", help="a report folder (README.md, summary.json, figures, CSVs), "
                                                    "or a folder of them")
    p.add_argument("--out", metavar="PAGE.html", help="the page to write (default: FOLDER's name .html, here)")
    p.set_defaults(func=run)
