"""CSV tables: exact floats, numpy scalars written as plain numbers."""

import csv

import numpy as np

from analyses.output.tables import write_csv


def test_numpy_scalars_are_plain_numbers_and_floats_round_trip(tmp_path):
    x = 0.1 + 0.2
    p = write_csv(tmp_path / "t.csv", ["a", "b", "c", "d"], [[np.float64(x), x, np.int64(3), "s"]])
    row = list(csv.reader(p.open()))[1]
    assert row == [repr(x), repr(x), "3", "s"] and float(row[0]) == x
