"""Reading genomes from files: plain text or JSON numbers."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np

from landscape.errors import InputError


def read_genome(path: str | Path) -> np.ndarray:
    """Reads one genome from a file.

    Accepted formats: plain text with numbers separated by spaces, commas or newlines (lines
    starting with ``#`` are comments); a JSON list of numbers; or a JSON object with a
    ``"genome"`` list.

    Raises:
        InputError: If the file is missing, unreadable, or holds anything but numbers. The
            message names the file and the problem.
    """
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError(f"genome file {str(p)!r} does not exist") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read genome file {str(p)!r}: {exc}") from None
    stripped = text.strip()
    if not stripped:
        raise InputError(f"genome file {str(p)!r} is empty")
    if stripped[0] in "[{":
        try:
            data = json.loads(stripped)
        except json.JSONDecodeError as exc:
            raise InputError(f"genome file {str(p)!r} is not valid JSON ({exc.msg}, line {exc.lineno})") from None
        if isinstance(data, dict):
            if "genome" not in data:
                raise InputError(f"genome file {str(p)!r} is a JSON object without a 'genome' list")
            data = data["genome"]
        if not isinstance(data, list) or not all(
            isinstance(x, (int, float)) and not isinstance(x, bool) for x in data
        ):
            raise InputError(f"genome file {str(p)!r} must hold a JSON list of numbers")
        return np.array(data, dtype=np.float64)
    body = "\n".join(line for line in stripped.splitlines() if not line.lstrip().startswith("#"))
    values = []
    for token in re.split(r"[\s,]+", body.strip()):
        try:
            values.append(float(token))
        except ValueError:
            raise InputError(f"genome file {str(p)!r} holds {token!r}, which is not a number") from None
    return np.array(values, dtype=np.float64)
