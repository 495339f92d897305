"""The basin identity on two funnels in 60 dimensions: runs that end in one funnel share it, and the count is 2."""

from analyses.lon.sample import LonSettings
from analyses.lon.validation import funnel_case, table
from analyses.walks.steps import ReplaceStep

SMALL = LonSettings(climb=ReplaceStep(1), kick=ReplaceStep(6), budget=1000, patience=30)  # the GA's moves


def test_two_funnels_are_two_and_one_is_one():
    two = funnel_case(2, 0, runs=8, settings=SMALL)
    assert two.reached == 2  # the runs of seed 0 ended in both planted funnels
    # rounded, (nearly) every run is a funnel of its own; by basin, the planted two
    assert two.rounded >= 7 and two.basin == 2 and two.agreement == 1.0
    one = funnel_case(1, 0, runs=8, settings=SMALL)
    assert one.rounded >= 7 and (one.reached, one.basin, one.agreement) == (1, 1, 1.0)
    assert one.segment_points > 0 and one.evaluations == 8 * 1000
    rows = table([two, one])
    assert len(rows) == 4 and rows[2].startswith("| 2 | 8 | 1 | 2 |") and "1 of 1" in rows[3]
