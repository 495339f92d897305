"""Saving a matplotlib figure: PNG or SVG by the path's suffix, one clear error if it cannot.

matplotlib is imported by the figure modules that draw, not here, so that importing
:mod:`analyses.output` (every command does) does not load it.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from landscape.errors import InputError

if TYPE_CHECKING:
    from matplotlib.figure import Figure


def save_figure(fig: Figure, out: str | Path) -> Path:
    """Writes the figure (creating its directory) and closes it.

    Raises:
        InputError: If the file cannot be written; the message says why.
    """
    import matplotlib.pyplot as plt  # loaded already: the figure was drawn with it

    path = Path(out)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(path, dpi=130)
    except OSError as exc:
        raise InputError(f"cannot write the figure {path}: {exc.strerror}") from None
    finally:
        plt.close(fig)
    return path
