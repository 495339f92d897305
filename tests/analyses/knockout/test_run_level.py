"""The matched null at run level: single draws cycle through what each event kept, so each holds every event."""

import numpy as np

from analyses.knockout.matched_null import NullEvent
from analyses.knockout.run_level import run_level_test, run_means


def _event(run, null, real=1.0):
    null = tuple(float(x) for x in null)
    return NullEvent(run=run, kind="body", gain=real, threshold_gain=0.0,
                     real={"body": real, "paper": real, "control": 0.0},
                     null={"body": null, "paper": null, "control": (0.0,) * len(null)}, tries=10)


def test_an_event_that_kept_few_children_is_in_every_single_draw():
    events = [_event("r0", [0.1]), _event("r1", [0.2, 0.3, 0.4]), _event("r2", [0.0, 0.5, 0.6]),
              _event("r3", [0.3, 0.1])]
    runs, _, null = run_means(events, "body", "body", draw=2)
    assert runs == ["r0", "r1", "r2", "r3"]  # r0 kept 1 and r3 kept 2: both still in draw 2
    assert np.allclose(null, [0.1, 0.4, 0.6, 0.3])  # r0's only child; r3's first again (2 mod 2)
    t = run_level_test(events, "body", "body", name="set 2")
    assert len(t.draw_r_rb) == len(t.draw_p) == 3  # as many draws as the most children an event kept
