import json
import sqlite3

import numpy as np
import pytest

from evolve import GAConfig, SerialExecutor
from evolve.operators import mutate, one_point_crossover, tournament
from evolve.records import blob_to_genome
from landscape import SimConfig, make_problem
from tests.evolve.helpers import BIPED, GA, SYNTHETIC, count_evaluations, dump, evolve_store


def test_paper_defaults_and_scaled_proportions():
    ga = GAConfig()
    assert (ga.population, ga.generations, ga.elites, ga.crossover_pairs, ga.mutants, ga.tournament) == (
        300, 299, 150, 38, 74, 3)
    assert ga.evaluations == 45_150  # the full protocol: 300 generations, the initial one included
    small = GAConfig.scaled(100)
    assert (small.elites, small.crossover_pairs, small.mutants) == (50, 13, 24)
    with pytest.raises(ValueError, match="must equal the population"):
        GAConfig(population=300, mutants=70)


def test_operators():
    rng = np.random.default_rng(0)
    fit = np.array([0.0, 5.0, 1.0])
    wins = [tournament(rng, fit, 3) for _ in range(200)]
    assert np.bincount(wins, minlength=3)[1] > 100  # the fittest wins most tournaments
    a, b = np.zeros(10), np.ones(10)
    c1, c2, point = one_point_crossover(rng, a, b)
    assert 1 <= point <= 9 and (c1[:point] == 0).all() and (c1[point:] == 1).all() and (c2 + c1 == 1).all()
    counts = []
    for _ in range(2000):
        child, muts = mutate(rng, np.zeros(60), 5.0)
        counts.append(len(muts))
        assert all(child[m.locus] == m.new and m.old == 0.0 for m in muts)
        assert np.count_nonzero(child) == len(muts)
    assert min(counts) >= 1 and abs(np.mean(counts) - 5.0) < 0.2


def test_every_genome_rebuilds_from_its_parents_and_log(tmp_path):
    path = tmp_path / "s.db"
    evolve_store(path, SerialExecutor(SYNTHETIC), problem=SYNTHETIC, runs=2)
    con = sqlite3.connect(path)
    genomes = {i: blob_to_genome(g) for i, g in con.execute("SELECT id, genome FROM individuals")}
    muts = {}
    for ind, locus, kind, old, new in con.execute("SELECT * FROM mutations"):
        muts.setdefault(ind, []).append((locus, kind, old, new))
    layout = SYNTHETIC.layout
    checked = 0
    for i, origin, p1, p2, point in con.execute(
            "SELECT id, origin, parent1, parent2, crossover_point FROM individuals WHERE origin != 'initial'"):
        if origin == "crossover":
            rebuilt = np.concatenate([genomes[p1][:point], genomes[p2][point:]])
            assert i not in muts
        else:
            rebuilt = genomes[p1].copy()
            for locus, kind, old, new in muts[i]:
                assert rebuilt[locus] == old and kind == layout.kinds[locus]
                rebuilt[locus] = new
        assert np.array_equal(rebuilt, genomes[i])
        checked += 1
    assert checked == 2 * GA.generations * (GA.population - GA.elites)


def test_logged_evaluations_replay(tmp_path):
    path = tmp_path / "s.db"
    evolve_store(path, SerialExecutor(BIPED))
    problem = make_problem(2, SimConfig(max_steps=120))  # another instance: the log replays from scratch
    con = sqlite3.connect(path)
    rows = con.execute("SELECT genome, fitness, steps, halt, gait FROM individuals ORDER BY id DESC LIMIT 6")
    for blob, fitness, steps, halt, gait in rows:
        e = problem.evaluate(blob_to_genome(blob))
        assert (e.fitness, e.steps, e.halt) == (fitness, steps, halt)
        assert json.loads(gait) == e.gait.__dict__


def test_populations_keep_elites_and_rank_by_fitness(tmp_path):
    path = tmp_path / "s.db"
    evolve_store(path, SerialExecutor(SYNTHETIC), problem=SYNTHETIC)
    d = dump(path)
    con = sqlite3.connect(path)
    for g in range(GA.generations + 1):
        fit = [f for (f,) in con.execute(
            "SELECT i.fitness FROM populations p JOIN individuals i ON i.id = p.individual "
            "WHERE p.run = 0 AND p.generation = ? ORDER BY p.rank", (g,))]
        assert len(fit) == GA.population and fit == sorted(fit, reverse=True)
    best = [con.execute("SELECT MAX(i.fitness) FROM populations p JOIN individuals i ON i.id = p.individual "
                        "WHERE p.generation = ?", (g,)).fetchone()[0] for g in range(GA.generations + 1)]
    assert best == sorted(best)  # elitism: the best never gets worse
    assert d["runs"][0][5:] == ("completed", GA.generations)


def test_clones_take_the_run_s_evaluation_and_the_store_is_the_one_re_simulating_writes(tmp_path):
    from dataclasses import replace

    from evolve import Lineage, create_runs, evolve_run, open_store
    from landscape import make_problem

    problem = make_problem(2, SimConfig(max_steps=60))
    calls = count_evaluations(problem)
    ga = GAConfig.scaled(16, generations=6, tournament=4)  # strong selection: many crossovers of an elite with itself
    stores = {}
    for reuse in (True, False):
        path = tmp_path / f"{reuse}.db"
        con = open_store(path, mode="create")
        (run,) = create_runs(con, 1, seed=3, problem=problem.describe(), ga=replace(ga, reuse_clones=reuse))
        calls.clear()
        evolve_run(con, run, problem.layout, SerialExecutor(problem))
        con.close()
        stores[reuse] = (dump(path), len(calls), path)
    (reused, simulated_with, path), (resimulated, simulated_without, _) = stores[True], stores[False]
    for table in ("individuals", "populations", "mutations"):
        assert reused[table] == resimulated[table]  # every fitness, halt and gait as re-simulating gives
    assert simulated_without == 16 + 6 * 8 and simulated_with < simulated_without
    with Lineage(path) as lin:
        assert len(lin.simulated(0)) == simulated_with  # the store tells which individuals were simulated


class _MemorySink:
    """A sink that is a list: ids and ranks as a store gives them, no SQL."""

    def __init__(self, seed, ga):
        self.seed, self.ga, self.done, self.individuals, self.populations = seed, ga, -1, [], {}

    def start(self):
        return self.seed, self.ga.to_dict(), self.done

    def elites(self, generation, top):
        ranked = self.populations[generation][:top]
        return ([i for i, _ in ranked], np.array([self.individuals[i].genome for i, _ in ranked]),
                np.array([f for _, f in ranked]))

    def evaluated(self):
        return {}

    def write(self, generation, survivors, born, seconds, *, completed):
        ids = list(range(len(self.individuals), len(self.individuals) + len(born)))
        self.individuals += born
        members = list(survivors) + [(i, b.fitness) for i, b in zip(ids, born, strict=True)]
        self.populations[generation] = sorted(members, key=lambda m: (-m[1], m[0]))
        self.done = generation
        return 0.0


def test_the_ga_is_ask_and_tell_and_a_sink_of_lists_gets_the_stores_lineage(tmp_path):
    """The GA knows no store: driven into lists it breeds, to the bit, the lineage the store holds."""
    from dataclasses import replace

    from evolve import create_runs, evolve_into, evolve_run, open_store
    from landscape import rugged_problem

    problem = rugged_problem(8, 2, k=3)
    ga = replace(GAConfig.scaled(20, generations=5), reuse_clones=False)
    con = open_store(tmp_path / "s.db", mode="create")
    (run,) = create_runs(con, 1, seed=3, problem=problem.describe(), ga=ga)
    evolve_run(con, run, problem.layout, SerialExecutor(problem))
    con.close()
    sink = _MemorySink(3, ga)
    evolve_into(sink, run, problem.layout, SerialExecutor(problem))
    with sqlite3.connect(tmp_path / "s.db") as db:
        stored = db.execute("SELECT origin, parent1, parent2, genome, fitness FROM individuals ORDER BY id").fetchall()
        ranks = db.execute("SELECT generation, individual FROM populations ORDER BY generation, rank").fetchall()
    assert len(stored) == len(sink.individuals) == 20 + 5 * (20 - ga.elites)
    for (origin, p1, p2, genome, fitness), mine in zip(stored, sink.individuals, strict=True):
        assert (origin, p1, p2, fitness) == (mine.origin, mine.parent1, mine.parent2, mine.fitness)
        assert blob_to_genome(genome).tobytes() == np.asarray(mine.genome, dtype=np.float64).tobytes()
    assert ranks == [(g, i) for g, members in sink.populations.items() for i, _ in members]
