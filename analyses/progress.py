"""The progress bar every long command shows: count, rate and ETA, on stderr, only on a terminal."""

from __future__ import annotations

import shutil
import sys

from tqdm import tqdm


def progress_bar(total: int | None, desc: str, unit: str, *, leave: bool = True) -> tqdm:
    """A tqdm bar on stderr; hidden when stderr is not a terminal (logs stay clean).

    A terminal that reports no size (some pseudo-terminals report 0 x 0, and tqdm then hides
    every bar) gets 100 columns and 20 lines.
    """
    size = shutil.get_terminal_size((100, 20))
    return tqdm(total=total, desc=desc, unit=unit, file=sys.stderr, leave=leave, disable=None,
                ncols=size.columns if size.columns >= 40 else 100, nrows=size.lines if size.lines >= 2 else 20)
