"""``landscape import``: a lineage file into a store every reader takes; bad rows one line, nothing written."""

import json
import sqlite3

import numpy as np
import pytest

from analyses.cli.main import main
from evolve.importer import import_lineage
from evolve.lineage import Lineage
from landscape import FunctionProblem, GenomeLayout, Locus
from landscape.errors import InputError
from landscape.registry import rebuild
from tests.analyses.helpers import one_line_error

PROBLEM = {"factory": "bypass", "args": {"n_control": 3, "n_morphology": 1}}


def _problem():
    return rebuild(PROBLEM)


def _lineage() -> list[dict]:
    """Two generations of a run: 4 initial, a mutant, a crossover child, a crossover-then-mutation child."""
    rng = np.random.default_rng(0)
    g = [list(rng.uniform(-1, 1, 4)) for _ in range(4)]
    mutant = list(g[0])
    mutant[1] = 0.5
    cross = g[0][:2] + g[1][2:]  # one point at 2
    both = g[2][:1] + g[3][1:]
    both[2] = -0.25  # then mutated at locus 2 (a body locus)
    p = _problem()
    rows = [{"id": i, "generation": 0, "genome": g[i], "fitness": p.evaluate(g[i]).fitness, "populations": [0]}
            for i in range(4)]
    rows += [
        {"id": 4, "generation": 1, "parents": [0], "operators": ["mutation"], "genome": mutant, "populations": [1]},
        {"id": 5, "generation": 1, "parents": [0, 1], "operators": ["crossover"], "genome": cross,
         "crossover_points": [2], "populations": [1]},
        {"id": 6, "generation": 1, "parents": [2, 3], "operators": ["crossover", "mutation"], "genome": both,
         "crossover_points": [1], "populations": [1]},
        {"id": 7, "generation": 1, "parents": [2, 3], "operators": ["crossover", "mutation"],
         "genome": g[3][:2] + g[2][2:3] + [0.75], "mutated_loci": [3], "populations": [1]},
    ]
    for r in rows[4:]:
        r["fitness"] = p.evaluate(r["genome"]).fitness
    return rows


def _write(path, rows):
    path.write_text("".join(json.dumps(r) + "\n" for r in rows))
    return path


def test_an_imported_lineage_is_a_store_every_reader_takes(tmp_path):
    src = _write(tmp_path / "lineage.jsonl", _lineage())
    done = import_lineage(src, _problem(), tmp_path / "x.db")
    assert done.individuals == 8 and done.runs == {"0": 1} and done.crossover_then_mutation == 2
    with Lineage(tmp_path / "x.db") as lin:
        assert lin.ga(0) == {} and lin.versions(0) == {} and lin.runs()["seed"].tolist() == [-1]
        assert [lin.individual(i).origin for i in (4, 5, 6)] == ["mutation", "crossover", "crossover"]
        assert lin.individual(4).mutations == ((1, "control", _lineage()[0]["genome"][1], 0.5),)
        assert lin.individual(5).crossover_point == 2 and lin.individual(5).mutations == ()
        # crossover then mutation: its product known from its points, its mutation logged with the product's gene
        assert lin.individual(6).mutations == ((2, "morphology", _lineage()[3]["genome"][2], -0.25),)
        assert lin.individual(7).mutations == ()  # no points: the product, hence the old gene, is not known
        assert lin.best(0).id == max(range(4, 8), key=lambda i: _lineage()[i]["fitness"])
    con = sqlite3.connect(tmp_path / "x.db")
    source = json.loads(con.execute("SELECT value FROM meta WHERE key = 'imported_from'").fetchone()[0])
    ops = dict(con.execute("SELECT individual, operators FROM imported").fetchall())
    con.close()
    assert source["file"] == "lineage.jsonl" and source["rows"] == 8 and len(source["sha256"]) == 64
    assert json.loads(ops[6]) == ["crossover", "mutation"] and json.loads(ops[0]) == []


def test_a_csv_lineage_imports_as_its_json_lines_twin(tmp_path):
    rows = _lineage()
    lines = ["id,generation,parents,operators,genome,fitness,populations,crossover_points"]
    for r in rows:
        cells = [r["id"], r["generation"], " ".join(map(str, r.get("parents", []))), " ".join(r.get("operators", [])),
                 " ".join(repr(float(x)) for x in r["genome"]), repr(r["fitness"]),
                 " ".join(map(str, r["populations"])), " ".join(map(str, r.get("crossover_points", [])))]
        lines.append(",".join(map(str, cells)))
    (tmp_path / "l.csv").write_text("\n".join(lines) + "\n")
    import_lineage(tmp_path / "l.csv", _problem(), tmp_path / "c.db")
    import_lineage(_write(tmp_path / "l.jsonl", rows), _problem(), tmp_path / "j.db")
    with Lineage(tmp_path / "c.db") as c, Lineage(tmp_path / "j.db") as j:
        for i in range(8):
            a, b = c.individual(i), j.individual(i)
            assert np.array_equal(a.genome, b.genome) and a.fitness == b.fitness and a.parent1 == b.parent1


def _break(rows, i, **change):
    rows = [dict(r) for r in rows]
    rows[i].update(change)
    return rows


BAD = {
    "unknown parent": (lambda r: _break(r, 4, parents=[99]), "row 5 (id 4): parents: 99 is no individual"),
    "wrong length": (lambda r: _break(r, 2, genome=[0.1, 0.2]), "row 3 (id 2): genome: 2 genes; the problem has 4"),
    "NaN fitness": (lambda r: _break(r, 3, fitness=float("nan")), "row 4 (id 3): fitness: nan is not a finite"),
    "cycle": (lambda r: _break(r, 0, parents=[4], operators=["mutation"], generation=2, populations=[2]),
              "(id 4): parents: 0 closes a cycle in the ancestry"),
    "duplicate id": (lambda r: _break(r, 5, id=4), "row 6 (id 4): id: a duplicate of row 5's"),
    "gene out of range": (lambda r: _break(r, 1, genome=[0.0, 2.0, 0.0, 0.0]), "row 2 (id 1): genome: gene 1"),
    "undeclared mutation": (lambda r: _break(r, 5, genome=[0.9, 0.9, 0.9, 0.9]), "(id 5): genome: gene 0 is not"),
    "unknown operator": (lambda r: _break(r, 4, operators=["inversion"]), "(id 4): operators: 'inversion'"),
    "parent born later": (lambda r: _break(r, 4, generation=0, populations=[0, 1]), "(id 4): generation: 0, not"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_a_bad_row_is_one_line_naming_the_row_and_field_and_no_store_is_written(tmp_path, capsys, case):
    breaker, message = BAD[case]
    src = _write(tmp_path / "bad.jsonl", breaker(_lineage()))
    code = main(["import", str(src), "--problem", "bypass:n_control=3,n_morphology=1", "--db", str(tmp_path / "x.db")])
    err = capsys.readouterr().err
    assert code == 2 and one_line_error(err) and message in err, err
    assert list(tmp_path.iterdir()) == [src]  # no store, no leftover beside it


def test_an_existing_store_is_not_replaced_without_force(tmp_path):
    src = _write(tmp_path / "l.jsonl", _lineage())
    import_lineage(src, _problem(), tmp_path / "x.db")
    with pytest.raises(InputError, match="already exists"):
        import_lineage(src, _problem(), tmp_path / "x.db")
    import_lineage(src, _problem(), tmp_path / "x.db", force=True)


def test_a_problem_that_cannot_be_rebuilt_is_refused_before_anything_is_read(tmp_path):
    layout = GenomeLayout(tuple(Locus(f"c{i}", "control", -1, 1) for i in range(4)))
    with pytest.raises(InputError, match="cannot be rebuilt"):
        import_lineage(tmp_path / "none.jsonl", FunctionProblem(lambda g: 0.0, layout, name="anon"), tmp_path / "x.db")


def test_the_cli_imports_and_knocks_out(tmp_path, capsys):
    src = _write(tmp_path / "l.jsonl", _lineage())
    db = str(tmp_path / "x.db")
    assert main(["import", str(src), "--problem", "bypass:n_control=3,n_morphology=1", "--db", db]) == 0
    assert "imported 8 individuals of 1 run" in capsys.readouterr().out
    assert main(["knockout", db, "--individual", "6", "--json"]) == 0
    event = json.loads(capsys.readouterr().out)
    assert event["origin"] == "crossover" and event["parent1"] == 2 and event["parent2"] == 3
    assert event["child_fitness"] == pytest.approx(_lineage()[6]["fitness"], abs=0)


def test_lineage_says_a_child_was_made_by_crossover_then_mutation(tmp_path, capsys):
    db = str(tmp_path / "x.db")
    import_lineage(_write(tmp_path / "l.jsonl", _lineage()), _problem(), db)
    assert main(["lineage", db, "--individual", "7"]) == 0
    out = capsys.readouterr().out
    assert "crossover 2 x 3 then mutation (1 locus: 3)" in out and "halt" not in out
    assert main(["lineage", db, "--individual", "5"]) == 0
    assert "crossover 0 x 1 at 2\n" in capsys.readouterr().out


def test_an_imported_store_is_read_by_walks_and_refused_by_the_evolution_report(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    import_lineage(_write(tmp_path / "l.jsonl", _lineage()), _problem(), "x.db")
    assert main(["walks", "--store", "x.db", "--final-bests", "--length", "3"]) == 0
    capsys.readouterr()
    assert main(["report-evolution", "x.db", "--out", "ev"]) == 2
    err = capsys.readouterr().err
    assert one_line_error(err) and "imported from l.jsonl" in err and not (tmp_path / "ev").exists()
