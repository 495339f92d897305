"""Node identity by basin: worked by hand on a line of four optima, the same bits on workers, bad settings."""

import numpy as np
import pytest

from analyses.lon.basin import BasinSettings, barrier, basin_identity, neighbour_pairs
from analyses.lon.identity import node_name, trace_of
from analyses.lon.metrics import lon_metrics
from analyses.lon.sample import LonRun, LonSample, LonSettings, sample_lon
from analyses.walks.steps import GaussianStep
from evolve.executors import Where
from landscape import funnel_problem, register_function
from landscape.errors import InputError
from landscape.function_problem import FunctionProblem
from landscape.genome import GenomeLayout, Locus


@register_function
def basin_line(g):
    """Fitness 1 except a deep trough |x| < 0.3 (0.5) and a shallow dip 0.48 < |x| < 0.52 (0.98)."""
    x = abs(float(g[0]))
    return 0.5 if x < 0.3 else 0.98 if 0.48 < x < 0.52 else 1.0


LINE = FunctionProblem(basin_line, GenomeLayout((Locus("x", "control", -1, 1), Locus("y", "control", -1, 1))),
                       name="line")
AT = [-0.6, -0.4, 0.4, 0.6]  # optima: two pairs 0.2 apart across the shallow dips, the trough between the pairs


def _sample():
    runs = (LonRun(np.array([[AT[0], 0.0], [AT[1], 0.0]]), np.array([1.0, 1.0]), ((0, 1, True),), 10),
            LonRun(np.array([[AT[2], 0.0], [AT[3], 0.0]]), np.array([1.0, 1.0]), ((0, 1, True),), 10))
    return LonSample(LonSettings(runs=2, budget=10), "line", runs)


def test_the_barrier_of_a_segment():
    assert barrier((1.0, 0.8), np.array([0.9, 0.5, 0.95])) == pytest.approx(0.3)  # below the lower end, 0.8
    assert barrier((1.0, 0.8), np.array([0.9, 0.85])) == 0.0  # never below 0.8
    assert barrier((1.0, 0.8), np.array([0.9, 1.3]), maximize=False) == pytest.approx(0.3)  # above the worse, 1.0


def test_pairs_are_each_optimums_nearest():
    line = np.array([[0.0], [0.1], [0.3], [1.0], [1.05]])
    assert neighbour_pairs(line, 1) == [(0, 1), (1, 2), (3, 4)]  # 2's nearest is 1; 3 and 4 each other's
    assert len(neighbour_pairs(line, 2)) <= 2 * len(line) and (2, 3) in neighbour_pairs(line, 2)
    assert neighbour_pairs(line[:1], 3) == [] and len(neighbour_pairs(line, 10)) == 10  # k past m: every pair


@pytest.mark.parametrize(("tolerance", "neighbours", "basins", "pairs"), [
    (0.01, 3, 4, 6),  # the shallow dip (2 % of 1.0) is a barrier: nothing joins
    (0.05, 3, 2, 6),  # within 5 %: each pair across a shallow dip joins, the trough (50 %) does not
    (0.6, 3, 1, 6),  # a tolerance past the trough joins all
    (0.6, 1, 2, 2),  # ... but only the pairs tested: -0.4's one nearest is -0.6, not 0.4
])
def test_the_basins_of_four_optima_worked_by_hand(tolerance, neighbours, basins, pairs):
    b = basin_identity(LINE, _sample(), BasinSettings(tolerance=tolerance, neighbours=neighbours, points=9),
                       precision=3)
    assert (b.nodes, b.basins, b.pairs, b.evaluations) == (4, basins, pairs, 9 * pairs)
    # the segment from -0.6 to -0.4 has its 5th of 9 points at -0.5, in the dip; -0.4 to 0.4 its 2nd at -0.24
    names = b.names(_sample())
    assert (names[0][0] == names[0][1]) == (basins <= 2) and (names[0][0] == names[1][0]) == (basins == 1)
    # a basin is named by its fittest optimum (all tie here: the first seen)
    assert names[0][0] == node_name(np.array([AT[0], 0.0]), 3)


def test_basin_nodes_make_the_network():
    s = _sample()
    two = lon_metrics(trace_of(s, basin_identity(LINE, s, BasinSettings(tolerance=0.05), precision=3)))
    assert (two.optima, two.edges, two.funnels) == (2, 0, 2)  # each run's move is inside its basin
    assert lon_metrics(trace_of(s, 3)).optima == 4


def test_the_same_bits_on_workers_and_the_cost_counted():
    p = funnel_problem(n_control=6, funnels=2, amplitude=0.3)
    s = sample_lon(p, LonSettings(runs=4, budget=600, climb=GaussianStep(0.02), kick=GaussianStep(0.2)))
    serial = basin_identity(p, s, precision=3)
    pool = basin_identity(p, s, precision=3, where=Where(workers=2))
    assert serial == pool and serial.basin == pool.basin
    assert serial.evaluations == serial.pairs * serial.settings.points and 0 < serial.simulated <= serial.evaluations
    assert serial.pairs <= serial.nodes * serial.settings.neighbours  # linear in the optima


@pytest.mark.parametrize("bad", [{"tolerance": -0.1}, {"tolerance": 1.5}, {"tolerance": float("nan")},
                                 {"tolerance": True}, {"neighbours": 0}, {"neighbours": 101}, {"points": 0},
                                 {"points": 2.5}])
def test_bad_settings_are_refused(bad):
    with pytest.raises(InputError, match="basin"):
        BasinSettings(**bad)


def test_a_sample_of_another_problem_is_refused():
    with pytest.raises(InputError, match="cannot be grouped into basins"):
        basin_identity(funnel_problem(n_control=2), _sample(), precision=3)
