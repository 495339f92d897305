"""docs/your-own-problem.md run as written: a problem, a store, every analysis, a report."""

import json
from pathlib import Path

from tests.docs_runner import run_guide

GUIDE = Path(__file__).resolve().parents[3] / "docs" / "your-own-problem.md"


def test_the_guide_runs_as_written(tmp_path):
    done = run_guide(GUIDE, tmp_path)
    out = {line.split(" --")[0]: text for line, text, _ in done}
    assert len(done) == 13
    assert "ridge-20x2" in out["landscape runs ridge.db"] and "best (m)" in out["landscape runs ridge.db"]
    assert "crossover" in out["landscape lineage ridge.db"] or "mutation" in out["landscape lineage ridge.db"]
    summary = json.loads((tmp_path / "knockouts" / "summary.json").read_text())
    assert summary["summary"] and "paper_fig5" not in summary
    lon = json.loads((tmp_path / "lon" / "summary.json").read_text())
    assert lon["spaces"][0]["problem"] == "ridge-20x2"  # the store's problem, not the biped's
    for folder in ("projection", "stn", "landscape-report", "networks"):
        assert (tmp_path / folder / "README.md").is_file() or any((tmp_path / folder).iterdir()), folder
    assert (tmp_path / "landscape.html").stat().st_size > 0
