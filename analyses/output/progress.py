"""The progress bar every long command shows: count, rate and ETA, on stderr, only on a terminal."""

from __future__ import annotations

import shutil
import sys

from tqdm import tqdm


def bar_size() -> tuple[int, int]:
    """Columns and lines for a bar: the terminal's, or 100 x 20 when it reports no size.

    Some pseudo-terminals report 0 x 0, and tqdm then hides every bar.
    """
    size = shutil.get_terminal_size((100, 20))
    return (size.columns if size.columns >= 40 else 100), (size.lines if size.lines >= 2 else 20)


def progress_bar(total: int | None, desc: str, unit: str, *, leave: bool = True) -> tqdm:
    """A tqdm bar on stderr; hidden when stderr is not a terminal (logs stay clean)."""
    ncols, nrows = bar_size()
    return tqdm(total=total, desc=desc, unit=unit, file=sys.stderr, leave=leave, disable=None, ncols=ncols,
                nrows=nrows)
