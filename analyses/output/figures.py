"""Saving a matplotlib figure: PNG or SVG by the path's suffix, one clear error if it cannot."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.figure import Figure


def save_figure(fig: Figure, out: str | Path) -> Path:
    """Writes the figure (creating its directory) and closes it.

    Raises:
        ValueError: If the file cannot be written; the message says why.
    """
    path = Path(out)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(path, dpi=130)
    except OSError as exc:
        raise ValueError(f"cannot write the figure {path}: {exc.strerror}") from None
    finally:
        plt.close(fig)
    return path
