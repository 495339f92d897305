"""One way to write a report folder: README.md, JSON, CSV tables and figures, side by side.

Every analysis that publishes writes through :class:`ReportFolder`, so every report is laid out
alike and fails alike: one clear line if the folder cannot be written, and nothing else changed.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

from analyses.output.provenance import with_provenance
from analyses.output.tables import write_csv
from landscape.errors import InputError


class ReportFolder:
    """A report's directory (created if missing).

    Args:
        path: The directory.

    Raises:
        InputError: If it cannot be created (it is a file, or its parent is not writable).
    """

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        try:
            self.path.mkdir(parents=True, exist_ok=True)
        except (OSError, FileExistsError) as exc:
            raise InputError(f"cannot write the report into {self.path}: {exc.strerror}; pass another --out") from None

    def file(self, name: str) -> Path:
        """The path of a file in the report (a figure's, for :func:`analyses.output.figures.save_figure`)."""
        return self.path / name

    def write_json(self, name: str, data: Any) -> Path:
        """Writes indented JSON (no NaN: a report's numbers are all defined) and a final newline.

        A ``summary.json`` also gets the provenance it does not state itself
        (:func:`analyses.output.provenance.with_provenance`: command, machine, versions, stores, GA).
        """
        p = self.file(name)
        if name == "summary.json":
            data = with_provenance(data)
        p.write_text(json.dumps(data, indent=2, allow_nan=False) + "\n")
        return p

    def write_csv(self, name: str, columns: Sequence[str], rows: Iterable[Sequence[Any]]) -> Path:
        """Writes a CSV table with exact floats."""
        return write_csv(self.file(name), columns, rows)

    def write_readme(self, lines: Sequence[str]) -> Path:
        """Writes README.md from its lines, ending in one newline."""
        text = "\n".join(lines)
        p = self.file("README.md")
        p.write_text(text if text.endswith("\n") else text + "\n")
        return p
