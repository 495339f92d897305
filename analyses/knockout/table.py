"""The events table: one row a knocked-out child, as ``landscape knockout --out`` and the report write it.

Per-edit effects and interaction terms are in the JSON only; the table keeps one row of numbers an
event, floats exactly (by ``repr``), so it reads back to the same decompositions.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from analyses.knockout.study import KnockoutEvent
from analyses.output.tables import write_csv

TABLE_COLUMNS = ("store", "run_set", "run", "generation", "individual", "origin", "parent1", "parent2",
                 "parent_fitness", "child_fitness", "gain", "morphology_undone_fitness", "control_undone_fitness",
                 "morphology_part", "control_part", "interaction", "label", "paper_morphology_contribution",
                 "paper_control_contribution", "morphology_edits", "control_edits", "evaluations")


def write_events_csv(path: Path, events: Sequence[KnockoutEvent]) -> None:
    """Writes the events as CSV (floats exactly, by ``repr``)."""
    rows = (e.to_dict() for e in events)
    write_csv(path, TABLE_COLUMNS, [[d[c] for c in TABLE_COLUMNS] for d in rows])
