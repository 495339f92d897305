"""tradeoff.png: every setting's number inside its panel and clear of the others, even where points coincide."""

from types import SimpleNamespace

import matplotlib

matplotlib.use("Agg")
from matplotlib.text import Annotation

from analyses.bench.tradeoff import plot_tradeoff


def _result(name, ratio, deviation, diff, *, base=False):
    tracking = (SimpleNamespace(drive="kick", deviation=deviation),
                SimpleNamespace(drive="walk", deviation=deviation / 2))
    return SimpleNamespace(name=name, base=base, ratio=ratio, tracking=tracking,
                           agreement=(SimpleNamespace(group="evolved", median_abs_diff=diff),))


def test_coinciding_settings_get_numbers_that_do_not_overlap(tmp_path, monkeypatch):
    import analyses.bench.tradeoff as tradeoff

    kept = {}
    monkeypatch.setattr(tradeoff, "save_figure", lambda fig, out: kept.setdefault("fig", fig) and out)
    results = [_result("reference", 0.2, 0.0, 0.0), _result("pgs-100", 1.0, 4.0, 8.0, base=True),
               _result("pgs-50", 1.7, 9.5, 5.7), _result("pgs-50 r1e-5", 1.7, 9.5, 5.7),  # one point, two names
               _result("dantzig", 2.6, 7.0, 6.9), _result("dantzig cfm", 2.65, 7.1, 6.8)]
    plot_tradeoff(SimpleNamespace(results=tuple(results)), tmp_path / "t.png")
    fig = kept["fig"]
    renderer = fig.canvas.get_renderer()
    for ax in fig.axes:
        frame = ax.get_window_extent(renderer)
        boxes = [t.get_window_extent(renderer) for t in ax.texts if isinstance(t, Annotation)]
        assert len(boxes) == 5
        assert all(frame.x0 <= b.x0 and b.x1 <= frame.x1 and frame.y0 <= b.y0 and b.y1 <= frame.y1 for b in boxes)
        assert not any(boxes[i].overlaps(boxes[j]) for i in range(5) for j in range(i + 1, 5))


def test_the_panels_draw_on_given_axes_and_number_their_points_once_placed():
    import matplotlib.pyplot as plt

    from analyses.bench.tradeoff import draw_tradeoff

    results = [_result("reference", 0.2, 0.0, 0.0), _result("pgs-100", 1.0, 4.0, 8.0, base=True),
               _result("pgs-50", 1.7, 9.5, 5.7), _result("chaos", 0.2, 0.0, 0.08)]
    results[-1].tracking = ()  # the chaos row: the floor on the right, no point
    fig, (extra, left, right) = plt.subplots(1, 3)
    numbered = draw_tradeoff(SimpleNamespace(results=tuple(results)), left, right)
    assert numbered.names == ("pgs-100 (base)", "pgs-50")
    assert [len(ax.collections) for ax in (extra, left, right)] == [0, 2, 2]
    assert len(right.lines) == 1 and right.lines[0].get_ydata()[0] == 0.08 and not left.lines
    assert left.get_xscale() == right.get_yscale() == "log" and not any(ax.texts for ax in fig.axes)
    fig.tight_layout()
    numbered.place()
    assert [sorted(t.get_text() for t in ax.texts) for ax in (extra, left, right)] == [[], ["1", "2"], ["1", "2"]]
    plt.close(fig)
