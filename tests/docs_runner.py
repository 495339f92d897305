"""Runs a Markdown guide as written: its ```python NAME blocks saved as files, its ```sh blocks run line by line.

A ``landscape ...`` line runs as ``python -m analyses.cli ...`` (the command the console script
calls) and a ``python ...`` line with this interpreter, each in the guide's folder, so a guide is
tested as a reader would type it, in a fresh folder.
"""

from __future__ import annotations

import os
import re
import shlex
import subprocess
import sys
import time
from pathlib import Path

BLOCK = re.compile(r"```(\w+)[ \t]*([\w.\-/]*)\n(.*?)```", re.S)


def run_guide(guide: Path, folder: Path, *, env: dict[str, str] | None = None) -> list[tuple[str, str, float]]:
    """Saves the guide's files into ``folder`` and runs its shell lines there, in order.

    Returns:
        ``(line, stdout, seconds)`` of each line run.

    Raises:
        AssertionError: If a line exits non-zero (with its output).
    """
    done = []
    for lang, name, body in BLOCK.findall(guide.read_text()):
        if lang == "python" and name:
            (folder / name).write_text(body)
        elif lang == "sh":
            for line in filter(None, (x.split("  #")[0].strip() for x in body.splitlines())):
                argv = shlex.split(line)
                if argv[0] == "landscape":
                    argv = [sys.executable, "-m", "analyses.cli", *argv[1:]]
                elif argv[0] == "python":
                    argv = [sys.executable, *argv[1:]]
                start = time.perf_counter()
                out = subprocess.run(argv, cwd=folder, capture_output=True, text=True,
                                     env={**os.environ, "LANDSCAPE_WORKERS": "1", **(env or {})})
                assert out.returncode == 0, f"{line}\n{out.stdout}\n{out.stderr}"
                done.append((line, out.stdout, time.perf_counter() - start))
    return done
