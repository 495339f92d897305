"""A report records the archives it was made from, and ``--check`` refuses one that is not that set."""

import json

import pytest

from analyses.cli.main import main
from analyses.replication.manifest import archive_set, check_report, file_sha256, recorded_set
from analyses.replication.report import write_replication
from analyses.replication.study_result import replicate
from evolve import SerialExecutor
from evolve.study import run_study
from evolve.study_file import read_study
from landscape.errors import InputError
from tests.small_study import small_study

STUDY = small_study("""
[sets.1]
problem = {factory = "rugged", args = {n_control = 6, k = 3}}
seeds = "SEEDS"
[sets.2]
problem = {factory = "bypass", args = {n_control = 6}}
seeds = "11-12"
""", population=8, generations=2)


def _study(folder, seeds):
    (folder / "study.toml").write_text(STUDY.replace("SEEDS", seeds))
    study = read_study(folder / "study.toml")
    run_study(study, SerialExecutor)
    return study


def test_the_report_records_every_archive_and_check_refuses_a_stale_one(tmp_path, capsys):
    study = _study(tmp_path, "1-2")
    result = replicate(study, rescoring=False)
    write_replication(result, tmp_path)
    summary = json.loads((tmp_path / "summary.json").read_text())
    archives = sorted((tmp_path / "archive").glob("*.lineage"))
    assert [a["name"] for a in summary["archives"]] == [p.name for p in archives]
    assert [a["sha256"] for a in summary["archives"]] == [file_sha256(p) for p in archives]
    assert summary["archive_digest"] == archive_set(archives).digest
    assert summary["archive_digest"] in (tmp_path / "README.md").read_text()
    toml = str(tmp_path / "study.toml")
    assert main(["report-replication", toml, "--check"]) == 0
    assert "was made from the 4 archives" in capsys.readouterr().out

    study = _study(tmp_path, "1-3")  # the study goes on: a third set-1 run is archived
    before = (tmp_path / "README.md").read_bytes()
    assert main(["report-replication", toml, "--check"]) != 0
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "stale" in err and "omits set1-seed3.lineage" in err
    assert (tmp_path / "README.md").read_bytes() == before  # --check writes nothing
    assert main(["report-replication", toml, "--no-rescore"]) == 0
    out = capsys.readouterr().out
    assert "NOTE: the report it replaced was made from other archives: it omits set1-seed3.lineage" in out
    assert main(["report-replication", toml, "--check"]) == 0
    capsys.readouterr()

    record = json.loads((tmp_path / "summary.json").read_text())  # a recorded hash no longer the archive's
    record["archives"][0]["sha256"] = "0" * 64
    (tmp_path / "summary.json").write_text(json.dumps(record))
    with pytest.raises(InputError, match=r"holds other bytes for set1-seed1\.lineage"):
        check_report(tmp_path / "summary.json", archive_set([*archives, tmp_path / "archive/set1-seed3.lineage"]))
    del record["archives"]  # a report made before hashes were kept: names only
    (tmp_path / "summary.json").write_text(json.dumps(record))
    assert recorded_set(tmp_path / "summary.json").digest is None
    with pytest.raises(InputError, match="records no hashes"):
        check_report(tmp_path / "summary.json", archive_set(sorted((tmp_path / "archive").glob("*.lineage"))))


def test_check_without_a_report_is_refused_in_one_line(tmp_path, capsys):
    _study(tmp_path, "1-2")
    assert main(["report-replication", str(tmp_path / "study.toml"), "--check"]) != 0
    assert "there is no report to check" in capsys.readouterr().err
    assert not (tmp_path / "summary.json").exists()
