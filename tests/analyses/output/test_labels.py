"""Labels placed beside points: inside the axes, clear of each other and of the other points."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from analyses.output.labels import place_labels


def test_labels_of_coinciding_and_crowded_points_do_not_overlap():
    fig, ax = plt.subplots(figsize=(4, 3))
    xy = [(1.0, 1.0), (1.0, 1.0), (1.05, 1.02), (1.1, 0.98), (2.0, 2.0), (0.0, 0.0)]  # two at one point, a crowd
    ax.scatter(*zip(*xy, strict=True))
    ax.set_xlim(-0.05, 2.05)
    ax.set_ylim(-0.05, 2.05)
    fig.tight_layout()
    texts = place_labels(ax, xy, [str(k) for k in range(1, 7)])
    renderer = fig.canvas.get_renderer()
    boxes = [t.get_window_extent(renderer) for t in texts]
    frame = ax.get_window_extent(renderer)
    assert all(frame.x0 <= b.x0 and b.x1 <= frame.x1 and frame.y0 <= b.y0 and b.y1 <= frame.y1 for b in boxes)
    assert not any(boxes[i].overlaps(boxes[j]) for i in range(6) for j in range(i + 1, 6))
    plt.close(fig)
