"""Traces: our CSV round-trips exactly; the R scripts' whitespace format is read; bad lines are refused."""

import pytest

from analyses.lon.metrics import lon_metrics
from analyses.lon.trace import Trace, read_trace
from landscape.errors import InputError

ROWS = [(0, 0.1 + 0.2, "n1", 2.5, "n2"), (0, 2.5, "n2", 7.25, "n3"), (3, -1.0, "n4", 7.25, "n3")]


def test_ours_round_trips_to_the_same_metrics(tmp_path):
    t = Trace.from_rows(ROWS)
    back = read_trace(t.write(tmp_path / "t.csv"))
    assert back.rows.equals(t.rows) and back.rows["fitness1"][0] == 0.1 + 0.2  # exact floats
    assert lon_metrics(back) == lon_metrics(t)


def test_the_r_scripts_format_is_read(tmp_path):
    # Ochoa's LON/STN scripts: whitespace-separated, no header (some files carry fit1/fit2 headers)
    p = tmp_path / "other.txt"
    p.write_text("1 -12.5 10110 -13.0 10111\n1\t-13.0\t10111\t-14.0\t00111\n\n2 -12.5 10110 -14.0 00111\n")
    t = read_trace(p)
    assert t.runs == [1, 2] and len(t) == 3 and t.rows["node2"].tolist() == ["10111", "00111", "00111"]
    assert lon_metrics(t, maximize=False).global_sinks == 1
    for header in ("run fit1 node1 fit2 node2", "Run Fitness1 Solution1 Fitness2 Solution2"):  # LON, STN scripts
        q = tmp_path / "headed.txt"
        q.write_text(f"{header}\n1 3 a 4 b\n")
        assert len(read_trace(q)) == 1


def test_named_columns_are_read_in_any_order(tmp_path):
    p = tmp_path / "reordered.csv"
    p.write_text("node1,fit1,run,node2,fit2\n0110,3.5,2,0111,4.0\n")
    assert read_trace(p).rows.iloc[0].tolist() == [2, 3.5, "0110", 4.0, "0111"]


@pytest.mark.parametrize(("text", "fragment"), [
    ("1 2 a 3\n", "line 1: expected 5 fields"),
    ("x 2 a 3 b\n", "run must be an integer"),
    ("1 x a y b\n1 2 a 3 b\n", "line 1: run must be an integer"),  # a bad first line is no header
    ("run fit1 node1 fit2 node2\n\n1 2 a 3 b\n1 2 a nan b\n", "line 4: a fitness is not finite"),
    ("\n\n", "no transition"),
])
def test_malformed_traces_are_refused(tmp_path, text, fragment):
    p = tmp_path / "bad.txt"
    p.write_text(text)
    with pytest.raises(InputError, match=fragment):
        read_trace(p)


def test_a_missing_file_is_refused(tmp_path):
    with pytest.raises(InputError, match="cannot read"):
        read_trace(tmp_path / "none.csv")
