"""Every logged individual of some stores replayed (:func:`evolve.replay.replay_stores`): its text and JSON."""

from __future__ import annotations

from typing import Any

from evolve.replay import ReplayCheck

SHOWN = 20
"""Mismatches listed in the text; ``--json`` lists them all."""


def replay_check_dict(result: ReplayCheck) -> dict[str, Any]:
    """JSON-ready: the counts, the numerics floor and every mismatch."""
    return {"stores": list(result.stores), "individuals": result.individuals, "simulated": result.simulated,
            "identical": result.identical, "seconds": result.seconds, "numerics": result.numerics,
            "mismatches": [m.__dict__ | {"what": list(m.what)} for m in result.mismatches]}


def replay_check_text(result: ReplayCheck) -> str:
    """How many came back to the bit, and the first mismatches."""
    lines = [f"{result.identical} of {result.individuals} logged individuals replayed to the bit "
             f"({result.simulated} genomes simulated, {result.seconds:.0f} s, numerics: {result.numerics})"]
    for m in result.mismatches[:SHOWN]:
        lines.append(f"  {m.store}: individual {m.individual} (run {m.run}) logged {m.logged}, replayed {m.replayed} "
                     f"({', '.join(m.what)} differ)")
    if len(result.mismatches) > SHOWN:
        lines.append(f"  ... and {len(result.mismatches) - SHOWN} more (--json lists them all)")
    return "\n".join(lines)
