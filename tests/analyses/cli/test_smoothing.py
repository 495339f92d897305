"""``landscape smoothing``: the spread against K on a store's final bests, and its bad input."""

import json

import pytest

from analyses.cli.main import main
from tests.analyses.helpers import one_line_error, run


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    path = tmp_path_factory.mktemp("smoothing") / "set2.db"
    assert main(["evolve", "--run-set", "2", "--runs", "2", "--population", "6", "--generations", "1",
                 "--physics", "max_steps=80", "--db", str(path)]) == 0
    return path


def test_the_spread_of_each_k(capsys, store):
    code, out, _ = run(capsys, "smoothing", str(store), "--starts", "1,3", "--neighbours", "3", "--json")
    data = json.loads(out)
    assert code == 0 and [lv["k"] for lv in data["levels"]] == [1, 3] and len(data["per_genome"]) == 4
    assert data["levels"][1]["simulations"] == 3 * data["levels"][0]["simulations"] == 3 * 2 * 4
    code, out, _ = run(capsys, "smoothing", str(store), "--starts", "1,3", "--neighbours", "3")
    assert code == 0 and "suggested K" in out


def test_bad_input_is_one_line(capsys, store, tmp_path):
    flat = tmp_path / "flat.db"
    assert main(["evolve", "--problem", "rugged", "--population", "4", "--generations", "1", "--db", str(flat)]) == 0
    capsys.readouterr()
    code, _, err = run(capsys, "smoothing", str(flat))
    assert code == 2 and one_line_error(err) and "has no starts" in err
    with pytest.raises(SystemExit):
        main(["smoothing", str(store), "--starts", "0,3"])
