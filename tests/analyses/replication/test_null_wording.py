"""The matched null's headline says what its numbers show: helpful or harmful, and more or less than chance."""

import numpy as np

from analyses.knockout.matched_null import NullEvent
from analyses.knockout.run_level import run_level_test
from analyses.replication.selected_null import _reading


def _events(real, null, runs=8):
    """Per run, one body-only event whose real body part is ``real`` (plus a run's jitter) and its null ``null``."""
    rng = np.random.default_rng(1)
    out = []
    for r in range(runs):
        j = rng.normal(0, 0.1)
        out.append(NullEvent(run=f"run{r}", kind="body", gain=1.0, threshold_gain=0.5,
                             real={"body": real + j, "paper": real + j, "control": 0.0},
                             null={m: tuple(null + rng.normal(0, 0.1, 20)) if m != "control" else (0.0,) * 20
                                   for m in ("body", "paper", "control")}, tries=100))
    return out


def test_body_edits_below_zero_but_above_the_null_are_called_less_harmful_not_better():
    t = run_level_test(_events(-1.0, -3.0), "body", "all", name="set 2")
    assert t.median_real < 0 and t.test.r_rb.estimate > 0
    text = _reading(t, None, verdict=True)
    assert text.startswith("**shown**: the body edits are less harmful to the parent than those of random children")
    assert "interim" in _reading(t, None, verdict=False) and "**" not in _reading(t, None, verdict=False)


def test_helpful_harmful_and_no_difference_are_worded_apart():
    assert "more helpful than" in _reading(run_level_test(_events(2.0, 1.0), "body", "all", name="s"), None,
                                            verdict=True)
    assert "more harmful than" in _reading(run_level_test(_events(-3.0, -1.0), "body", "all", name="s"), None,
                                            verdict=True)
    same = _reading(run_level_test(_events(1.0, 1.0), "body", "all", name="s"), None, verdict=True)
    assert same.startswith("**not shown** that the body edits differ")
    few = run_level_test(_events(1.0, 0.0, runs=1), "body", "all", name="s")
    assert _reading(few, None, verdict=True) == "too few runs (1) to test"
