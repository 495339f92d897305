"""Every report's summary.json states its command, machine, versions and the stores it read."""

import json

from analyses.cli.main import main
from analyses.output.provenance import package_versions, provenance, read_stores, running, with_provenance


def test_a_report_written_by_a_command_states_how_it_was_made(tmp_path, capsys):
    db = tmp_path / "s.db"
    assert main(["evolve", "--problem", "rugged:n_control=8,n_morphology=2", "--runs", "2", "--population", "6",
                 "--generations", "2", "--seed", "7", "--db", str(db)]) == 0
    out = tmp_path / "rep"
    argv = ["knockout", str(db), "--improvements", "--report", str(out), "--cache", str(tmp_path / "c.db")]
    assert main(argv) == 0
    capsys.readouterr()
    summary = json.loads((out / "summary.json").read_text())
    assert summary["command"] == "landscape " + " ".join(argv)
    assert summary["stores"] == [str(db)] and summary["store_runs"][0]["runs"][1]["seed"] == 7
    assert summary["versions"]["numpy"] == package_versions()["numpy"] and "cores" in summary["machine"]
    assert summary["ga"]["population"] == 6
    page = tmp_path / "p.html"
    assert main(["report", str(out), "--out", str(page)]) == 0
    said = capsys.readouterr().out
    assert "absent from the provenance" not in said or not any(
        f in said.split("absent from the provenance:")[1] for f in ("Machine", "Package versions", "Stores", "GA"))


def test_a_summary_keeps_what_it_states_and_nothing_leaks_between_commands(tmp_path):
    with running(["walks", "--problem", "rugged"]):
        read_stores(["a.db", "a.db"])
        assert with_provenance({"machine": "mine", "x": 1})["machine"] == "mine"
        got = with_provenance({"x": 1})
        assert next(iter(got)) == "x" and got["command"] == "landscape walks --problem rugged"
        assert got["stores"] == ["a.db"] and got["store_runs"][0]["runs"].startswith("could not be read")
    assert "command" not in provenance() and "stores" not in provenance()
    assert with_provenance([1, 2]) == [1, 2]
