"""Every logged individual simulated again: committed archives replay to the bit, a changed log is caught."""

import json
import sqlite3
from pathlib import Path

from analyses.cli.main import main
from evolve import SerialExecutor
from evolve.replay import replay_stores
from tests.evolve.helpers import GA, SYNTHETIC, evolve_store

_ROOT = Path(__file__).resolve().parents[2]
_ARCHIVE = _ROOT / "reports" / "replication" / "archive" / "set4-seed4010.lineage"


def test_the_archive_a_plain_blas_kernel_broke_replays_to_the_bit():
    # set 4 seed 4010: its final best and two others replayed differently under the Haswell kernel
    # while the path called BLAS (issue 30); every one of its 128 logged individuals must come back
    result = replay_stores([_ARCHIVE])
    assert result.individuals == 128 and result.identical == 128 and not result.mismatches


def test_a_changed_fitness_is_reported_and_the_command_exits_1(tmp_path, capsys):
    path = tmp_path / "s.db"
    evolve_store(path, SerialExecutor(SYNTHETIC), problem=SYNTHETIC, ga=GA)
    assert main(["replay", str(path), "--all", "--json"]) == 0
    first = json.loads(capsys.readouterr().out)
    assert first["identical"] == first["individuals"] > 0 and first["mismatches"] == []
    con = sqlite3.connect(path)
    with con:
        (victim,) = con.execute("SELECT id FROM individuals ORDER BY id DESC LIMIT 1").fetchone()
        con.execute("UPDATE individuals SET fitness = fitness + 1e-9 WHERE id = ?", (victim,))
    con.close()
    assert main(["replay", str(path), "--all", "--json"]) == 1
    second = json.loads(capsys.readouterr().out)
    assert [m["individual"] for m in second["mismatches"]] == [victim]
    assert second["mismatches"][0]["what"] == ["fitness"]
