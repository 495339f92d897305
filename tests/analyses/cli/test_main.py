"""The command line: outputs, and one clear line for every bad input."""

import csv
import json
import subprocess
import sys

import numpy as np
import pytest

from analyses.cli.main import main
from tests.analyses.helpers import one_line_error, run


def test_evaluate_random_json(capsys):
    code, out, _ = run(capsys, "evaluate", "--run-set", "2", "--random", "3", "--steps", "150", "--json")
    assert code == 0
    data = json.loads(out)
    assert data["genome_length"] == 63 and data["steps"] <= 150
    assert {"fitness", "steps", "halt", "gait", "config"} <= set(data)
    assert data["config"]["max_steps"] == 150


def test_evaluate_takes_physics_overrides(capsys):
    from landscape import SimConfig, make_problem

    code, out, _ = run(capsys, "evaluate", "--run-set", "1", "--random", "3", "--steps", "300",
                       "--physics", "starts=3", "--physics", "servo_force=40", "--json")
    data = json.loads(out)
    problem = make_problem(1, SimConfig(max_steps=300, starts=3, servo_force=40.0))
    expected = problem.evaluate(problem.layout.random(np.random.default_rng(3)))
    assert code == 0 and data["config"]["starts"] == 3 and data["fitness"] == expected.fitness
    code, _, err = run(capsys, "evaluate", "--run-set", "1", "--random", "3", "--physics", "starts=0")
    assert code == 2 and one_line_error(err) and "starts" in err


def test_evaluate_text_and_json_files_agree(capsys, tmp_path):
    g = np.random.default_rng(1).uniform(-1, 1, 60)
    text = tmp_path / "g.txt"
    text.write_text("# a genome\n" + "\n".join(repr(float(x)) for x in g))
    js = tmp_path / "g.json"
    js.write_text(json.dumps({"genome": g.tolist()}))
    results = []
    for f in (text, js):
        code, out, _ = run(capsys, "evaluate", "--run-set", "1", "--genome", str(f), "--steps", "120", "--json")
        assert code == 0
        results.append(json.loads(out)["fitness"])
    assert results[0] == results[1]


def test_evaluate_writes_the_trajectory(capsys, tmp_path):
    out_csv = tmp_path / "path.csv"
    code, out, _ = run(capsys, "evaluate", "--run-set", "1", "--random", "0", "--steps", "80",
                       "--trajectory", str(out_csv), "--json")
    assert code == 0
    rows = list(csv.reader(out_csv.open()))
    assert rows[0] == ["step", "east_ul", "north_ul", "up_ul"]
    assert len(rows) - 1 == json.loads(out)["steps"] + 1
    assert float(rows[-1][2]) - float(rows[1][2]) == pytest.approx(json.loads(out)["fitness"])


@pytest.mark.parametrize(
    ("content", "fragment"),
    [
        ("0.1 0.2", "has 2 genes; this layout expects 60"),
        ("[" + ",".join(["0"] * 59) + ",NaN]", "non-finite"),
        (" ".join(["0"] * 59 + ["nan"]), "non-finite"),
        (" ".join(["0"] * 59 + ["3"]), "must lie in [-1, 1]"),
        ("0.1 zero 0.3", "is not a number"),
        ("{\"weights\": []}", "without a 'genome' list"),
        ("[1, 2,", "not valid JSON"),
        ("", "is empty"),
    ],
)
def test_evaluate_bad_genome_files(capsys, tmp_path, content, fragment):
    f = tmp_path / "bad.txt"
    f.write_text(content)
    code, _, err = run(capsys, "evaluate", "--run-set", "1", "--genome", str(f))
    assert code == 2 and one_line_error(err) and fragment in err


def test_missing_genome_file_and_unknown_run_set(capsys, tmp_path):
    code, _, err = run(capsys, "evaluate", "--run-set", "1", "--genome", str(tmp_path / "nope.txt"))
    assert code == 2 and one_line_error(err) and "does not exist" in err
    with pytest.raises(SystemExit) as exit_:
        main(["evaluate", "--run-set", "7", "--random", "1"])
    assert exit_.value.code == 2
    err = capsys.readouterr().err
    assert one_line_error(err) and "unknown run set '7'" in err


def test_unwritable_trajectory_is_one_line(capsys, tmp_path):
    code, _, err = run(capsys, "evaluate", "--run-set", "1", "--random", "0", "--steps", "10",
                       "--trajectory", str(tmp_path / "no" / "such" / "dir.csv"))
    assert code == 2 and one_line_error(err) and "cannot write trajectory" in err


def test_bench_counts_the_steps_it_times(capsys):
    # no timing is asserted (a loaded machine decides those); the work measured must be exact
    code, out, _ = run(capsys, "bench", "--part", "simulation", "--genomes", "2", "--repeats", "1", "--steps", "60",
                       "--seed", "3", "--json")
    assert code == 0
    data = json.loads(out)["simulation"]
    assert {"loop_steps_per_s", "raw_steps_per_s", "ratio", "overhead_us", "evaluations_per_s"} <= set(data)
    from landscape import SimConfig, make_problem

    problem = make_problem(2, SimConfig(max_steps=60))
    rng = np.random.default_rng(3)
    assert data["steps"] == sum(problem.evaluate(problem.layout.random(rng)).steps for _ in range(2))
    assert data["genomes"] == 2 and data["repeats"] == 1 and data["ratio"] > 0


def test_bench_ga_counts_and_identity(capsys):
    code, out, _ = run(capsys, "bench", "--part", "ga", "--population", "8", "--generations", "2", "--steps", "60",
                       "--executors", "pool", "--ga-repeats", "2", "--json")
    assert code == 0
    data = json.loads(out)["ga"]
    assert [e["executor"] for e in data["executors"]] == ["serial", "pool"]
    assert data["evaluations"] == 8 + 2 * 4 and 0 < data["steps"] <= 60 * data["evaluations"]
    for e in data["executors"]:
        assert e["identical"] is True
        assert 0 < e["bookkeeping_share"] < 1 and e["evaluation_s"] < e["wall_s"]
    assert data["executors"][0]["speedup"] == 1.0


def test_bench_rejects_unknown_executor(capsys):
    with pytest.raises(SystemExit) as exit_:
        main(["bench", "--part", "ga", "--executors", "pool,mpi"])
    err = capsys.readouterr().err
    assert exit_.value.code == 2 and one_line_error(err) and "mpi" in err


def test_agents_main_job(capsys):
    code, out, _ = run(capsys, "agents", "--samples", "2", "--steps", "60", "--json")
    assert code == 0
    rows = json.loads(out)
    assert [r["run_set"] for r in rows] == [1, 2, 3, 4]
    assert [r["genome_length"] for r in rows] == [60, 63, 60, 68]
    assert rows[0]["com_height_ratio"] == pytest.approx(0.541, abs=5e-4)
    assert all(sum(r["halts"].values()) == 2 for r in rows)


def test_console_script_help_and_no_traceback():
    out = subprocess.run([sys.executable, "-m", "analyses.cli", "--help"], capture_output=True, text=True)
    assert out.returncode == 0 and "evaluate" in out.stdout and "bench" in out.stdout
    bad = subprocess.run([sys.executable, "-m", "analyses.cli", "evaluate", "--run-set", "1"],
                         capture_output=True, text=True)
    assert bad.returncode == 2 and one_line_error(bad.stderr)
