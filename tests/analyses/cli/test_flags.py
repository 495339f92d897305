"""Flags: a resume that contradicts its store, non-finite and out-of-range values, messages that name the flag."""

import pytest

from tests.analyses.helpers import one_line_error, run


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    from analyses.cli.main import main

    path = tmp_path_factory.mktemp("flags") / "s.db"
    assert main(["evolve", "--run-set", "2", "--population", "24", "--generations", "1", "--steps", "40",
                 "--db", str(path)]) == 0
    return path


def _refused(capsys, *argv):
    try:
        code, _, err = run(capsys, *argv)
    except SystemExit as exc:  # argparse's own usage errors
        code, err = exc.code, capsys.readouterr().err
    assert code == 2 and one_line_error(err), err
    return err


def test_a_resume_that_contradicts_the_store_names_every_flag_and_changes_nothing(capsys, store):
    before = store.read_bytes()
    err = _refused(capsys, "evolve", "--db", str(store), "--resume", "--run-set", "3", "--population", "30",
                   "--steps", "100", "--seed", "99", "--physics", "servo_force=40")
    for part in ("--run-set 3 (the store has 2)", "--population 30 (the store has 24)",
                 "--steps 100 (the store has 40)", "--seed 99 (the store has 0)",
                 "--physics servo_force 40.0 (the store has 60.0)"):
        assert part in err
    err = _refused(capsys, "evolve", "--db", str(store), "--resume", "--generations", "0")
    assert "only raises" in err
    assert store.read_bytes() == before
    code, out, _ = run(capsys, "evolve", "--db", str(store), "--resume", "--run-set", "2", "--population", "24",
                       "--steps", "40")  # agreeing flags are fine
    assert code == 0 and "nothing to resume" in out


@pytest.mark.parametrize(("argv", "message"), [
    (["--mutations", "nan"], "not a finite number above 0"),
    (["--mutations", "inf"], "not a finite number above 0"),
    (["--mutations", "64"], "more than the 63 loci"),
    (["--population", "60", "--crossover-pairs", "20"], "room for at most 15"),
    (["--physics", "servo_force=nan"], "servo_force is nan; expected a finite number"),
    (["--seed", "-3"], "argument --seed"),
    (["--generations", "-1"], "argument --generations"),
])
def test_bad_values_are_refused_before_a_store_is_made(capsys, tmp_path, argv, message):
    err = _refused(capsys, "evolve", "--db", str(tmp_path / "x.db"), "--steps", "20", *argv)
    assert message in err and not list(tmp_path.iterdir())


def test_evaluate_messages_name_the_flag_and_print_plain_numbers(capsys, tmp_path):
    assert "argument --random" in _refused(capsys, "evaluate", "--run-set", "1", "--random", "-1")
    g = tmp_path / "g.txt"
    g.write_text(" ".join(["0"] * 59 + ["2.0"]))
    err = _refused(capsys, "evaluate", "--run-set", "1", "--genome", str(g))
    assert "is 2.0; every gene must lie in [-1, 1]" in err and "np.float64" not in err


def test_a_resume_compares_problems_whole_and_old_physics_as_they_read(capsys, tmp_path):
    import json
    import sqlite3

    from analyses.cli.main import main

    syn = tmp_path / "r.db"
    assert main(["evolve", "--problem", "rugged:n_control=3,n_morphology=1", "--population", "8", "--generations",
                 "1", "--db", str(syn)]) == 0
    capsys.readouterr()  # the evolution's plan (stderr) is not the refusal's
    err = _refused(capsys, "evolve", "--db", str(syn), "--resume", "--problem", "rugged:n_control=2,n_morphology=2")
    assert "--problem rugged:n_control=2,n_morphology=2 (the store has rugged:" in err  # same name, other problem
    code, out, _ = run(capsys, "evolve", "--db", str(syn), "--resume", "--problem",
                       "rugged:n_control=3,n_morphology=1")
    assert code == 0 and "nothing to resume" in out
    old = tmp_path / "old.db"
    assert main(["evolve", "--run-set", "1", "--population", "8", "--generations", "1", "--steps", "30",
                 "--physics", "spinning_friction=0", "--db", str(old)]) == 0
    con = sqlite3.connect(old)
    with con:  # as a store written before spinning friction and starts existed
        d = json.loads(con.execute("SELECT problem FROM runs").fetchone()[0])
        for key in ("spinning_friction", "starts"):
            del d["args"]["config"][key]
        con.execute("UPDATE runs SET problem = ?", (json.dumps(d),))
    con.close()
    code, out, _ = run(capsys, "evolve", "--db", str(old), "--resume", "--physics", "starts=1", "--physics",
                       "spinning_friction=0", "--steps", "30")
    assert code == 0 and "nothing to resume" in out


@pytest.mark.parametrize(("argv", "said"), [
    (("--part", "ga", "--neighbours", "3"), "--neighbours is a flag of --part chaos, not of --part ga"),
    (("--part", "chaos", "--store", "x.db", "--genomes", "3"), "--genomes is a flag of --part simulation"),
    (("--part", "simulation", "--kills", "2"), "--kills is a flag of --part crash"),
    (("--part", "crash", "--store", "x.db"), "--store is a flag of --part fidelity or slip or chaos"),
    (("--genomes", "3", "--passes", "1"), "--passes is a flag of --part fidelity, not of --part all"),
])
def test_a_bench_flag_of_another_part_is_refused_not_ignored(capsys, argv, said):
    code, out, err = run(capsys, "bench", *argv)
    assert code == 2 and one_line_error(err) and said in err and out == ""
