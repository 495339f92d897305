"""docs/import.md run as written: a DEAP run exported to the schema, imported, and knocked out."""

import json
import sqlite3
from pathlib import Path

import pytest

from tests.docs_runner import run_guide

GUIDE = Path(__file__).resolve().parents[2] / "docs" / "import.md"


def test_the_deap_example_imports_and_knocks_out_as_written(tmp_path):
    pytest.importorskip("deap", reason="the example runs DEAP (pip install deap; it is in the test extra)")
    done = dict((line, out) for line, out, _ in run_guide(GUIDE, tmp_path))
    rows = [json.loads(x) for x in (tmp_path / "deap-lineage.jsonl").read_text().splitlines()]
    both = [r for r in rows if r["operators"] == ["crossover", "mutation"]]
    assert both and all(len(r["parents"]) == 2 for r in both) and any(r["mutated_loci"] for r in both)
    imported = done["landscape import deap-lineage.jsonl --problem ridge:make --db deap.db"]
    assert f"imported {len(rows)} individuals of 1 run" in imported and f"{len(both)} children of crossover" in imported
    con = sqlite3.connect(tmp_path / "deap.db")
    assert con.execute("SELECT COUNT(*) FROM individuals").fetchone()[0] == len(rows)
    (source,) = con.execute("SELECT value FROM meta WHERE key = 'imported_from'").fetchone()
    assert json.loads(source)["rows"] == len(rows)
    con.close()
    assert "best (m)" in done["landscape runs deap.db"] and "upright" not in done["landscape runs deap.db"]
    summary = json.loads((tmp_path / "deap-knockouts" / "summary.json").read_text())
    assert summary["summary"][0]["events"] >= 1 and "paper_fig5" not in summary
    assert (tmp_path / "deap-knockouts.html").stat().st_size > 0
