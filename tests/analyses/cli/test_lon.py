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
    (["--problem", "bypass", "--identity", "sideways"], "node identity 'sideways'"),
    (["--problem", "bypass", "--identity", "basin", "--basin-tolerance", "2"], "basin tolerance of 2.0"),
    (["--problem", "bypass", "--identity", "basin", "--basin-neighbours", "500"], "basin neighbours 500"),
    (["--problem", "bypass", "--basin-points", "5"], "--basin-points applies to the basin identity"),
    (["--trace", "MALFORMED", "--identity", "basin"], "no basin identity"),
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


FUNNELS = ["--problem", "funnels:n_control=8,amplitude=0.3", "--space", "full", "--runs", "4", "--budget", "600",
           "--climb", "gaussian:0.02", "--kick", "gaussian:0.2", "--resamples", "20"]


def test_both_identities_side_by_side(capsys, tmp_path):
    out = tmp_path / "both"
    code, text, err = run(capsys, "lon", *FUNNELS, "--identity", "rounded,basin", "--basin-tolerance", "0.1",
                          "--out", str(out), "--json")
    data = json.loads(text)
    space = data["spaces"][0]
    assert code == 0 and list(space["identities"]) == ["rounded", "basin"] and "warning" not in err
    rounded, basin = (space["identities"][i] for i in ("rounded", "basin"))
    assert basin["optima"]["value"] <= rounded["optima"]["value"] and basin["funnels"]["value"] <= \
        rounded["funnels"]["value"]
    assert space["metrics"] == rounded and data["settings"]["basin"]["tolerance"] == 0.1
    cost = space["basins"]
    assert cost["evaluations"] == cost["pairs"] * 9 and cost["basins"] == basin["optima"]["value"]
    for f in ("full-basin-trace.csv", "full-basin-cmlon.graphml", "full-basin-cmlon.png", "full-basins.csv",
              "full-trace.csv"):
        assert (out / f).stat().st_size > 0, f
    # the basin trace read back gives the basin metrics
    code, text, _ = run(capsys, "lon", "--trace", str(out / "full-basin-trace.csv"), "--json")
    assert json.loads(text)["metrics"]["funnels"] == basin["funnels"]["value"]
    code, text, _ = run(capsys, "lon", *FUNNELS, "--identity", "rounded,basin", "--out", str(tmp_path / "t"))
    assert code == 0 and "full (basin)" in text and "segments tested" in text


def test_a_minimisation_trace_read_as_maximised_is_warned_of(capsys, tmp_path):
    p = tmp_path / "min.txt"
    p.write_text("1 5 a 4 b\n1 4 b 3 c\n2 5 a 5 d\n2 5 d 3 c\n")  # every move lowers fitness, or keeps it
    code, text, err = run(capsys, "lon", "--trace", str(p))
    lines = err.strip().splitlines()
    assert code == 0 and len(lines) == 1 and "warning" in lines[0] and "pass --minimize" in lines[0], err
    # maximised, no edge but a -> d is monotonic: the plateau {a, d}, b and c are each a funnel
    assert "3 non-neutral edges" in lines[0] and "funnels 3," in text
    code, text, err = run(capsys, "lon", "--trace", str(p), "--minimize", "--json")
    assert code == 0 and err == "" and json.loads(text)["metrics"]["funnels"] == 1


def test_a_budget_too_small_for_a_climb_is_warned_of_and_still_runs(capsys, tmp_path):
    from analyses.lon.pilot import pilot_climb
    from analyses.lon.sample import LonSettings
    from landscape import funnel_problem

    wide = ["--problem", "funnels:n_control=60", "--space", "full", "--runs", "2", "--resamples", "5"]
    climb = pilot_climb(funnel_problem(n_control=60), LonSettings(budget=5000)).climb  # run 0's first, by default
    code, text, err = run(capsys, "lon", *wide, "--budget", str(climb + 10), "--out", str(tmp_path / "a"), "--json")
    lines = [line for line in err.strip().splitlines() if ": plan: " not in line]  # the budget advisor's plan
    assert code == 0 and len(lines) == 1 and "warning" in lines[0] and "make no move" in lines[0], err
    assert json.loads(text)["warnings"] == [lines[0].split("warning: ", 1)[1]]
    code, _, err = run(capsys, "lon", *wide, "--budget", "2000", "--out", str(tmp_path / "b"))
    assert code == 0 and "warning" not in err
    # steps too small to end a climb: warned of, run, and refused at the end with its reason
    code, _, err = run(capsys, "lon", *wide, "--budget", "300", "--climb", "gaussian:0.01", "--out",
                       str(tmp_path / "c"))
    lines = [line for line in err.strip().splitlines() if ": plan: " not in line]
    assert code == 2 and "likely to reach none" in lines[0] and "full: no run reached a local optimum" in lines[1], err
    assert not (tmp_path / "c").exists()  # refused before any file: no folder left


@pytest.mark.parametrize(("argv", "fragment"), [
    (["lon", "--problem", "bypass", "--runs", "1000000000"], "above the 10,000 allowed"),
    (["lon", "--problem", "bypass", "--budget", "100000000000"], "above the 10,000,000 allowed"),
    (["lon", "--problem", "bypass", "--resamples", "10000000"], "above the 100,000 allowed"),
])
def test_every_count_has_a_bound_checked_before_any_work(capsys, tmp_path, argv, fragment):
    with pytest.raises(SystemExit) as e:
        main([*argv, "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert e.value.code == 2 and one_line_error(err) and fragment in err, err
    assert not (tmp_path / "out").exists()


def test_sampling_flags_are_refused_with_a_trace(capsys, tmp_path):
    trace = tmp_path / "t.txt"
    trace.write_text("1 2.0 a 3.0 b\n")
    code, _, err = run(capsys, "lon", "--trace", str(trace), "--runs", "5", "--patience", "9")
    assert code == 2 and one_line_error(err) and "--runs, --patience set how to sample" in err, err
