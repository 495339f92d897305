"""A study stopped and moved to a fresh machine ends identical to one run straight through."""

import shutil
import sqlite3
from pathlib import Path

import pytest

from analyses.evolution.compare import final_bests
from analyses.evolution.report import run_costs
from evolve import SerialExecutor, Where
from evolve.archive import archive_digest, archive_run, final_population, is_archive
from evolve.lineage import Lineage
from evolve.study import archive_path, planned_runs, run_study, store_path
from evolve.study_file import read_study
from evolve.study_status import study_status
from landscape.errors import InputError
from tests.evolve.helpers import dump, tiny_study

STUDY = tiny_study('"1-2"') + """
[sets.b]
problem = {factory = "bypass", args = {n_control = 4}}
seeds = [11, 12]

[sets.bt]
transplant = "b"
seeds = "21-22"

[stages]
first = 1
"""


def _study(folder: Path, text: str = STUDY) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "study.toml").write_text(text)
    return folder / "study.toml"


def _digests(study_path: Path) -> dict[str, str]:
    study = read_study(study_path)
    return {p.name: archive_digest(p) for p in sorted(study.archive.glob("*.lineage"))}


def test_runs_go_in_rounds_and_stages_take_the_first_seeds(tmp_path):
    study = read_study(_study(tmp_path))
    assert [r.name for r in planned_runs(study)] == ["seta-seed1", "setb-seed11", "setbt-seed21", "seta-seed2",
                                                     "setb-seed12", "setbt-seed22"]
    assert [r.name for r in planned_runs(study, stage=1)] == ["seta-seed1", "setb-seed11", "setbt-seed21"]


def test_a_study_stopped_and_moved_to_a_fresh_clone_ends_identical(tmp_path):
    straight = _study(tmp_path / "straight")
    run_study(read_study(straight), SerialExecutor)
    # Stopped after two runs, with the third half evolved; then only the file and archives move on.
    first = _study(tmp_path / "first")
    study = read_study(first)
    assert len(run_study(study, SerialExecutor, max_runs=2)) == 2

    class _StopError(Exception):
        pass

    def stop(run, stats):
        if stats.generation == 2:
            raise _StopError

    with pytest.raises(_StopError):
        run_study(study, SerialExecutor, on_generation=stop)
    assert store_path(study, planned_runs(study)[2]).exists()
    moved = tmp_path / "moved"
    moved.mkdir()
    shutil.copy(first, moved / "study.toml")
    shutil.copytree(study.archive, moved / "archive")
    assert study_status(read_study(moved / "study.toml")).sets[0].archived == 1
    run_study(read_study(moved / "study.toml"), Where(workers=2).start)
    assert _digests(moved / "study.toml") == _digests(straight)
    assert len(_digests(straight)) == 6
    # The half-evolved store, resumed where it was, ends the same too.
    run_study(study, SerialExecutor)
    assert _digests(first) == _digests(straight)


def test_an_archive_is_a_store_with_what_the_report_needs(tmp_path):
    path = _study(tmp_path)
    study = read_study(path)
    run_study(study, SerialExecutor, max_runs=2)
    run = planned_runs(study)[1]
    store, archive = store_path(study, run), archive_path(study, run)
    with sqlite3.connect(archive) as con:
        assert is_archive(con)
    with Lineage(store) as full, Lineage(archive) as small:
        assert small.runs()[["seed", "status", "generations_completed"]].equals(
            full.runs()[["seed", "status", "generations_completed"]])
        stats = small.generation_stats(0)
        assert stats["best"].tolist() == full.generation_stats(0)["best"].tolist()
        assert stats["born"].sum() == len(full.individuals(0))
        for g in range(5):
            assert small.best(0, g).genome.tobytes() == full.best(0, g).genome.tobytes()
        genomes, fitness = full.population(0, 4)
        kept_fitness, bodies = final_population(archive)
        morph = full.rebuild(0).layout.morphology_loci
        assert kept_fitness.tolist() == fitness.tolist() and bodies.tobytes() == genomes[:, morph].tobytes()
        assert [i.id for i in small.ancestry(small.best(0).id)] == [i.id for i in full.ancestry(full.best(0).id)]
        assert len(small.individuals(0)) < len(full.individuals(0))
        assert small.is_archive and not full.is_archive
        (a,), (b,) = run_costs(small), run_costs(full)
        assert (a.evaluations, a.steps, a.late_mean_steps) == (b.evaluations, b.steps, b.late_mean_steps)
        assert final_bests(small)[0].walker_evaluations == final_bests(full)[0].walker_evaluations
    with pytest.raises(InputError, match="already exists"):
        archive_run(store, archive)


def test_the_transplant_takes_the_donor_final_best_body(tmp_path):
    study = read_study(_study(tmp_path))
    run_study(study, SerialExecutor, max_runs=3)
    donor, transplant = (archive_path(study, r) for r in planned_runs(study)[1:3])
    with Lineage(donor) as d, Lineage(transplant) as t:
        body = d.best(0).genome[d.rebuild(0).layout.morphology_loci]
        problem = t.problem(0)
        assert problem["factory"] == "subspace" and problem["args"]["label"] == "morphology-held"
        assert list(problem["args"]["values"]) == body.tolist()
        assert len(t.best(0).genome) == len(d.best(0).genome) - 1


def test_a_protocol_that_contradicts_an_archive_is_refused_and_nothing_is_touched(tmp_path):
    path = _study(tmp_path)
    run_study(read_study(path), SerialExecutor, max_runs=1)
    before = {p: p.read_bytes() for p in (tmp_path / "archive").iterdir()}
    path.write_text(STUDY.replace("population = 12", "population = 14"))
    with pytest.raises(InputError, match=r"contradicts study.toml: protocol\.(crossover_pairs|elites|mutants|"
                                         r"population)"):
        run_study(read_study(path), SerialExecutor)
    assert {p: p.read_bytes() for p in (tmp_path / "archive").iterdir()} == before
    path.write_text(STUDY.replace('seeds = "1-2"', 'seeds = "2-3"'))
    with pytest.raises(InputError, match=r"seta-seed1\.lineage is a run the study file does not name"):
        run_study(read_study(path), SerialExecutor)
    assert {p: p.read_bytes() for p in (tmp_path / "archive").iterdir()} == before


@pytest.mark.parametrize(("change", "message"), [
    (("run_set", "problem = {factory = \"rugged\", args = {n_control = 8, k = 3}}", "run_set = 7"),
     r"sets\.a\.run_set: unknown run set 7; expected 1, 2, 3 or 4"),
    (("seed", "seeds = [11, 12]", "seeds = [11, 2]"), r"sets\.b\.seeds: seed 2 is given twice \(also in sets\.a\)"),
    (("twice", "seeds = [11, 12]", "seeds = [11, 11]"), r"seed 11 is given twice \(also in the same set\)"),
    (("toml", "[stages]", "[stages"), r"not valid TOML: .*line"),
    (("key", "population = 12", "populaton = 12"), r"protocol\.populaton: unknown key"),
    (("problem", "args = {n_control = 8, k = 3}", "args = {n = 8}"), r"sets\.a\.problem: "),
    (("transplant", 'transplant = "b"', 'transplant = "z"'), r"sets\.bt\.transplant: 'z' names no set"),
    (("physics", "[stages]", "[physics]\nservo_force = -1\n[stages]"), r"study.toml: physics: servo_force"),
    (("range", 'seeds = "1-2"', 'seeds = "2-1"'), r"sets\.a\.seeds: range '2-1' runs backwards"),
    (("huge", "population = 12", "population = 1000000000"), r"protocol\.population: .* the most a study runs"),
])
def test_bad_study_files_get_one_line_naming_the_field(tmp_path, change, message):
    _, old, new = change
    assert old in STUDY
    with pytest.raises(InputError, match=message) as info:
        read_study(_study(tmp_path, STUDY.replace(old, new, 1)))
    assert "\n" not in str(info.value)
    assert not (tmp_path / "work").exists() and not (tmp_path / "archive").exists()


def test_the_work_store_of_another_protocol_is_refused(tmp_path):
    path = _study(tmp_path)
    study = read_study(path)
    run = planned_runs(study)[0]
    run_study(study, SerialExecutor, max_runs=1)
    archive_path(study, run).unlink()
    before = dump(store_path(study, run))
    path.write_text(STUDY.replace("generations = 4", "generations = 5"))
    with pytest.raises(InputError, match=r"seta-seed1.db contradicts study.toml: protocol\.generations is 4 there"):
        run_study(read_study(path), SerialExecutor)
    assert dump(store_path(study, run)) == before


def test_a_study_on_a_dask_cluster_gives_the_same_archives(tmp_path):
    straight = _study(tmp_path / "serial")
    run_study(read_study(straight), SerialExecutor, max_runs=3)
    dask = _study(tmp_path / "dask")
    run_study(read_study(dask), Where(dask_workers=2).start, max_runs=3)
    assert _digests(dask) == _digests(straight) and len(_digests(straight)) == 3


def test_status_gives_stage_one_and_the_whole_study_apart(tmp_path, capsys):
    from analyses.cli.main import main

    path = _study(tmp_path)
    assert main(["study", "status", str(path)]) == 0
    out = capsys.readouterr().out
    assert "stage 1 not yet complete: 15 generations left" in out  # 3 first runs of 5 generations
    assert "every run: 30 generations left" in out
    assert main(["study", "run", str(path), "--stage", "1", "--workers", "1"]) == 0
    capsys.readouterr()
    assert main(["study", "status", str(path)]) == 0
    out = capsys.readouterr().out
    assert "stage 1 complete" in out and "every run: 15 generations left" in out
    assert main(["study", "status", str(path), "--stage", "1"]) == 0
    assert capsys.readouterr().out.strip().endswith("stage 1 complete")


def test_a_study_keeps_at_most_five_executors_open_the_least_recently_used_closed_first():
    from evolve.study import KEPT_EXECUTORS, _Executors

    class Fake:
        def __init__(self, name):
            self.name, self.closed = name, False

        def close(self):
            self.closed = True

    class P:
        def __init__(self, name):
            self.name = name

        def describe(self):
            return {"name": self.name}

    made = {}
    executors = _Executors(lambda p: made.setdefault(p.name, Fake(p.name)))
    for name in ["a", "b", "c", "d", "e", "a", "f", "g"]:  # a used again before f and g come
        executors.start(P(name))
    assert KEPT_EXECUTORS == 5 and sorted(n for n, f in made.items() if not f.closed) == ["a", "d", "e", "f", "g"]
    assert made["b"].closed and made["c"].closed  # the least recently used went first
    executors.close()
    assert all(f.closed for f in made.values())


def _reseal(con, path):
    """Gives an archive edited by a test the digests of its new content, as if it had been written so."""
    from evolve.archive_check import MANIFEST, content_digest, record_digest

    with con:
        con.execute("UPDATE meta SET value = ? WHERE key = 'archive_digest'", (content_digest(con),))
    con.close()
    record_digest(path, replace=True)
    assert (path.parent / MANIFEST).exists()


def test_the_time_left_goes_at_the_pace_of_the_runs_archived_last(tmp_path):
    from evolve.study_status import PACE_RUNS

    study = read_study(_study(tmp_path))
    run_study(study, SerialExecutor)
    archives = sorted(study.archive.glob("*.lineage"))
    assert len(archives) == 6 > PACE_RUNS
    per_run = study.ga.generations + 1
    # the oldest run shared its cores (100 s a generation); the others went at 1, 2, 3, 4 and 5
    for i, path in enumerate(archives):
        con = sqlite3.connect(path)
        with con:
            con.execute("UPDATE runs SET seconds = ?, updated = ?", (per_run * (100 if i == 0 else i),
                                                                     f"2026-01-0{i + 1}T00:00:00+00:00"))
        _reseal(con, path)
    status = study_status(study)
    assert status.paced_on == PACE_RUNS and status.seconds_per_generation == 3.0  # the median of 1-5, not 100
