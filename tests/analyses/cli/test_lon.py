"""``landscape lon``: both spaces sampled and written; a trace read back gives the same metrics; bad input."""

import json

import networkx as nx
import pytest

from analyses.cli.main import main
from tests.analyses.helpers import one_line_error, run

SAMPLE = ["--problem", "bypass", "--runs", "4", "--budget", "500", "--climb", "gaussian:0.01", "--kick",
          "gaussian:0.1", "--precision", "1", "--precisions", "0,2", "--resamples", "20"]


def test_both_spaces_and_a_trace_read_back(capsys, tmp_path):
    out = tmp_path / "lon"
    code, text, _ = run(capsys, "lon", *SAMPLE, "--out", str(out), "--json")
    data = json.loads(text)
    assert code == 0 and [s["space"] for s in data["spaces"]] == ["full", "control"]
    assert all(s["evaluations"] == 4 * 500 for s in data["spaces"])
    assert [r["precision"] for r in data["spaces"][0]["sensitivity"]] == [0, 1, 2]
    for f in ("full-trace.csv", "full-lon.graphml", "control-cmlon.graphml", "control-cmlon.png"):
        assert (out / f).stat().st_size > 0, f
    lon = nx.read_graphml(out / "full-lon.graphml")
    assert lon.number_of_nodes() == data["spaces"][0]["metrics"]["optima"]["value"]
    # the trace written, read back: the same metrics as the sample gave
    code, text, _ = run(capsys, "lon", "--trace", str(out / "full-trace.csv"), "--json")
    again = json.loads(text)["metrics"]
    assert code == 0 and all(again[k] == m["value"] for k, m in data["spaces"][0]["metrics"].items()
                             if k != "resamples")


def test_the_same_bits_on_workers(capsys, tmp_path):
    run(capsys, "lon", *SAMPLE, "--out", str(tmp_path / "a"))
    run(capsys, "lon", *SAMPLE, "--out", str(tmp_path / "b"), "--workers", "2")
    assert (tmp_path / "a" / "full-trace.csv").read_bytes() == (tmp_path / "b" / "full-trace.csv").read_bytes()


def test_a_trace_of_another_tool(capsys, tmp_path):
    p = tmp_path / "r.txt"
    p.write_text("1 -12.5 a -13.0 b\n1 -13.0 b -14.0 c\n2 -12.5 a -14.0 c\n")
    code, text, _ = run(capsys, "lon", "--trace", str(p), "--minimize", "--out", str(tmp_path / "t"), "--json")
    m = json.loads(text)["metrics"]
    assert code == 0 and (m["optima"], m["funnels"], m["global_sinks"], m["success"]) == (3, 1, 1, 1.0)
    assert (tmp_path / "t" / "cmlon.png").exists()


@pytest.mark.parametrize(("argv", "fragment"), [
    (["--trace", "MALFORMED"], "expected 5 fields"),
    (["--trace", "NONE"], "cannot read"),
    (["--problem", "bypass", "--budget", "0"], "--budget 0"),
    (["--problem", "bypass", "--precision", "16"], "precision 16"),
    (["--problem", "bypass", "--space", "body"], "--store DB --body ID"),
    (["--problem", "bypass", "--space", "sideways"], "--space 'sideways'"),
    (["--problem", "rugged:n_morphology=0"], "no control-only space"),
    (["--problem", "bypass", "--minimize"], "--minimize applies to a --trace"),
])
def test_bad_input_is_one_line(capsys, tmp_path, argv, fragment):
    bad = tmp_path / "bad.txt"
    bad.write_text("1 2 a 3\n")
    argv = [str(bad) if a == "MALFORMED" else str(tmp_path / "none") if a == "NONE" else a for a in argv]
    code, _, err = run(capsys, "lon", *argv, "--out", str(tmp_path / "o"))
    assert code == 2 and one_line_error(err) and fragment in err, err
    assert not (tmp_path / "o").exists()


def test_an_unknown_run_set_is_refused_by_the_parser(capsys, tmp_path):
    with pytest.raises(SystemExit) as e:
        main(["lon", "--run-set", "7", "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err
    assert e.value.code == 2 and one_line_error(err) and "unknown run set '7'" in err, err
    assert not (tmp_path / "o").exists()
