"""Which final bests the report films: each set's fittest, its fittest real walker, its median run."""

from types import SimpleNamespace

from analyses.replication.gaits import film_choices, gait_lines


def _run(label, seed, fitness, walker=False):
    return SimpleNamespace(label=label, seed=seed, fitness=fitness, walker=walker)


def test_the_fittest_the_fittest_walker_and_the_median_run_are_filmed_once_each():
    runs = [_run("1", 1, 40.0), _run("1", 2, 63.0), _run("1", 3, 30.0, walker=True), _run("1", 4, 35.0),
            _run("1", 5, 20.0, walker=True),  # set 1: the fittest falls; two walkers, the fitter filmed
            _run("2", 6, 90.0, walker=True), _run("2", 7, 10.0), _run("2", 8, 50.0),  # set 2: the fittest walks
            _run("3", 9, 5.0)]  # set 3: one run, fittest and median at once
    chosen = [(label, role, r.seed) for label, role, r in film_choices(runs)]
    assert chosen == [("1", "fittest", 2), ("1", "walker", 3), ("1", "median", 4),  # 20, 30, 35, 40, 63: the third
                      ("2", "fittest", 6), ("2", "median", 8), ("3", "fittest", 9)]


def test_an_even_set_films_its_lower_median_and_a_tie_keeps_the_studys_order():
    runs = [_run("4", 1, 10.0), _run("4", 2, 30.0), _run("4", 3, 20.0), _run("4", 4, 20.0)]
    assert [(role, r.seed) for _, role, r in film_choices(runs)] == [("fittest", 2), ("median", 3)]


def test_each_sets_films_stand_on_one_line_and_say_when_none_walks():
    def gait(label, role, walker):
        return SimpleNamespace(label=label, role=role, seed=1, file=f"gait-set{label}-{role}.gif", fitness=1.0,
                               filmed=1.0, steps=10, halt="fallen", walker=walker, frames=2, bytes=10, seconds=1.0)

    text = "\n".join(gait_lines([gait("1", "fittest", False), gait("1", "walker", True), gait("1", "median", False),
                                 gait("3", "fittest", False), gait("3", "median", False),
                                 gait("4", "fittest", True)]))
    assert ("Set 1: ![set 1, fittest final best](gait-set1-fittest.gif) ![set 1, fittest real walker]"
            "(gait-set1-walker.gif) ![set 1, median run](gait-set1-median.gif)") in text
    assert "Set 3 (no final best of this set is a real walker): " in text
    assert "Set 4 (its fittest final best is a real walker): " in text
    assert "| 1 | fittest real walker | 1 |" in text
