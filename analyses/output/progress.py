"""The progress every long command shows, on stderr: a bar on a terminal, plain lines otherwise.

On a terminal, a tqdm bar (count, rate, ETA) that disappears or stays as asked. With stderr going
to a file or a pipe (a job left running, a log), a bar would be noise and nothing at all leaves a
long run silent for minutes: instead, a plain line every ``$LANDSCAPE_PROGRESS_SECONDS`` (60 by
default) with the count, the rate and the ETA, and one closing line if any was printed. A command
that ends sooner prints nothing.
"""

from __future__ import annotations

import os
import shutil
import sys
import time
from collections.abc import Callable
from typing import Any

from tqdm import tqdm

PROGRESS_ENV = "LANDSCAPE_PROGRESS_SECONDS"
"""The environment variable that sets the seconds between plain progress lines (default 60)."""


def bar_size() -> tuple[int, int]:
    """Columns and lines for a bar: the terminal's, or 100 x 20 when it reports no size.

    Some pseudo-terminals report 0 x 0, and tqdm then hides every bar.
    """
    size = shutil.get_terminal_size((100, 20))
    return (size.columns if size.columns >= 40 else 100), (size.lines if size.lines >= 2 else 20)


def plain_every() -> float:
    """Seconds between plain progress lines: ``$LANDSCAPE_PROGRESS_SECONDS``, or 60."""
    try:
        seconds = float(os.environ.get(PROGRESS_ENV, "60"))
    except ValueError:
        return 60.0
    return seconds if seconds >= 0 else 60.0


def duration_text(seconds: float) -> str:
    """``45 s``, ``3 min 20 s``, ``2 h 05 min``."""
    s = round(seconds)
    if s < 60:
        return f"{s} s"
    if s < 3600:
        return f"{s // 60} min {s % 60:02d} s"
    return f"{s // 3600} h {s % 3600 // 60:02d} min"


def _plural(unit: str) -> str:
    """``walk`` -> ``walks``, ``analysis`` -> ``analyses``."""
    return unit[:-2] + "es" if unit.endswith("is") else unit + "s"


class PlainProgress(tqdm):
    """A tqdm that draws nothing and prints a plain line of count, rate and ETA every ``every`` seconds.

    It takes the calls a bar takes (``update``, ``set_description``, ``set_postfix_str``, ``total``,
    ``refresh``, ``close``, ``with``), so a command uses either without knowing which it has.
    """

    def __init__(self, total: int | None, desc: str, unit: str, *, every: float, initial: int = 0) -> None:
        super().__init__(total=total, desc=desc, unit=unit, disable=True, initial=initial)
        self.n, self.start_n = initial, initial  # done before this process (a journal's): counted, not in the rate
        self.label, self.unit_name, self.every = desc, unit, every
        self.postfix_text = ""
        self.started = self.last = time.monotonic()
        self.printed = False
        self.closed = False

    def text(self) -> str:
        """The line: ``walks: 12/40 walks (30 %), 0.35 walk/s, ETA 1 min 20 s``."""
        elapsed = time.monotonic() - self.started
        rate = (self.n - self.start_n) / elapsed if elapsed > 0 else 0.0
        units = self.unit_name if (self.total or self.n) == 1 else _plural(self.unit_name)
        if self.total:
            left = (self.total - self.n) / rate if rate > 0 else None
            done = f"{self.n:,}/{self.total:,} {units} ({100 * self.n / self.total:.0f} %)"
            eta = "unknown" if left is None else duration_text(left)
        else:
            done, eta = f"{self.n:,} {units}", "unknown (no total)"
        more = f"; {self.postfix_text}" if self.postfix_text else ""
        return (f"{self.label}: {done}, {rate:.3g} {self.unit_name}/s, {duration_text(elapsed)} so far, "
                f"ETA {eta}{more}")

    def update(self, n: float | None = 1) -> bool | None:
        """Counts ``n`` more, and prints a line if ``every`` seconds have passed since the last."""
        self.n += 1 if n is None else n
        now = time.monotonic()
        if now - self.last >= self.every:
            self.last = now
            self.printed = True
            print(self.text(), file=sys.stderr, flush=True)
        return None

    def set_description(self, desc: str | None = None, refresh: bool | None = True) -> None:
        """The label of the lines to come."""
        self.label = desc or ""

    def set_postfix_str(self, s: str = "", refresh: bool | None = True) -> None:
        """Text to add to the lines to come (a run's generation and best, say)."""
        self.postfix_text = str(s)

    def refresh(self, *args: Any, **kwargs: Any) -> None:
        """Nothing to redraw."""

    def close(self) -> None:
        """Prints a closing line if any line was printed."""
        if self.closed:
            return
        self.closed = True
        if self.printed:
            n = self.n - self.start_n
            print(f"{self.label}: done, {n:,} {self.unit_name if n == 1 else _plural(self.unit_name)} in "
                  f"{duration_text(time.monotonic() - self.started)}", file=sys.stderr, flush=True)


def progress_bar(total: int | None, desc: str, unit: str, *, leave: bool = True, plain: bool = True,
                 initial: int = 0) -> tqdm:
    """A tqdm bar on stderr when it is a terminal; otherwise plain periodic lines (or none, with ``plain=False``).

    ``initial`` units were done before (read from a journal, say): they count towards the total but
    not in the rate, so the ETA is that of the work still to do.
    """
    if not sys.stderr.isatty():
        if plain:
            return PlainProgress(total, desc, unit, every=plain_every(), initial=initial)
        return tqdm(total=total, desc=desc, unit=unit, file=sys.stderr, leave=leave, disable=True, initial=initial)
    ncols, nrows = bar_size()
    return tqdm(total=total, desc=desc, unit=unit, file=sys.stderr, leave=leave, disable=None, ncols=ncols,
                nrows=nrows, initial=initial)


def open_ended(bar: tqdm, label: str) -> Callable[[int], None]:
    """``bar.update``, until the count passes the bar's total: then the total is dropped and the label changed.

    For work whose total a command cannot know ahead, after a part it can: the basin identity's
    segments come after the LON sample, and how many depends on the optima found. Past the total
    the bar says what it is counting and shows count and rate, not a percentage above 100 or a
    negative ETA.
    """
    def tick(n: int) -> None:
        if bar.total is not None and bar.n + n > bar.total:
            bar.total = None
            bar.set_description(label)
        bar.update(n)

    return tick
