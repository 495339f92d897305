"""How an evaluation is written to SQLite and read back: one encoding for stores and caches.

A genome is float64 little-endian bytes (exact, compact, no pickle); a gait is the JSON of
:class:`landscape.GaitSummary`'s fields, or NULL for a problem without a body.
"""

from __future__ import annotations

import json
from typing import Any

import numpy as np

from landscape.evaluation import Evaluation, GaitSummary


def genome_to_blob(genome: np.ndarray) -> bytes:
    """A genome as float64 little-endian bytes."""
    return np.asarray(genome, dtype="<f8").tobytes()


def blob_to_genome(blob: bytes) -> np.ndarray:
    """The inverse of :func:`genome_to_blob`."""
    return np.frombuffer(blob, dtype="<f8").astype(np.float64)


def gait_to_dict(gait: GaitSummary | None) -> dict[str, Any] | None:
    """A gait summary as a plain dict (``None`` stays ``None``)."""
    return None if gait is None else dict(gait.__dict__)


def gait_to_json(gait: GaitSummary | dict[str, Any] | None) -> str | None:
    """The JSON text a gait is stored as (``None`` for no gait)."""
    if gait is None:
        return None
    return json.dumps(gait if isinstance(gait, dict) else gait_to_dict(gait))


def gait_from_json(text: str | None) -> GaitSummary | None:
    """The inverse of :func:`gait_to_json`."""
    return None if text is None else GaitSummary(**json.loads(text))


def evaluation_row(e: Evaluation) -> tuple[float, int, str, str | None]:
    """The columns ``fitness, steps, halt, gait`` that stores and caches keep of an evaluation."""
    return e.fitness, e.steps, e.halt, gait_to_json(e.gait)


def evaluation_from_row(fitness: float, steps: int, halt: str, gait: str | dict[str, Any] | None,
                        trajectory: np.ndarray | None = None) -> Evaluation:
    """The evaluation a stored row holds (``gait`` as stored JSON, or already a dict)."""
    summary = GaitSummary(**gait) if isinstance(gait, dict) else gait_from_json(gait)
    return Evaluation(fitness=fitness, steps=steps, halt=halt, gait=summary, trajectory=trajectory)  # type: ignore[arg-type]
