"""A study's status as text and JSON: what each set holds and what is left, and the time left at the recent pace."""

from __future__ import annotations

import io
from dataclasses import asdict
from typing import Any

from evolve.study import planned_runs
from evolve.study_file import StudyFile
from evolve.study_status import format_seconds, study_status


def study_status_text(study: StudyFile, stage: int | None) -> str:
    """The table of what each set holds and what is left, and the estimated time left."""
    out = io.StringIO()
    status = study_status(study, stage=stage)
    print(f"{study.path}: study {study.name!r}, {len(planned_runs(study, stage=stage))} runs"
          + (f" up to stage {stage}" if stage else "") + f" of {study.ga.evaluations:,} evaluations each", file=out)
    print(f"{'set':>5} {'archived':>9} {'planned':>8}  in progress", file=out)
    for s in status.sets:
        going = ", ".join(f"seed {seed} at generation {g}" for seed, g in s.in_progress) or "-"
        print(f"{s.label:>5} {s.archived:>9} {s.planned:>8}  {going}", file=out)
    pace = ("" if status.seconds_per_generation is None
            else f" at {status.seconds_per_generation:.2f} s a generation (the median of the "
                 f"{status.paced_on} run{'s' if status.paced_on != 1 else ''} archived last)")
    if status.undigested:
        print(f"{status.undigested} archive{'s have' if status.undigested > 1 else ' has'} no digest in "
              f"{study.archive / 'DIGESTS'} yet (written by an older version, checked page by page): "
              f"landscape study digest {study.path} records them", file=out)
    if status.stage == 2:
        print("every run archived", file=out)
        return out.getvalue().rstrip("\n")
    first = status if stage == 1 else study_status(study, stage=1)
    if status.stage == 0:
        print(f"stage 1 not yet complete: {first.generations_left:,} generations left, about "
              f"{format_seconds(first.seconds_left)}{pace}", file=out)
    else:
        print("stage 1 complete", file=out)
    if stage != 1:
        print(f"{'every run' if stage is None else 'up to stage 2'}: {status.generations_left:,} generations left, "
              f"about {format_seconds(status.seconds_left)}", file=out)
    return out.getvalue().rstrip("\n")


def study_status_dict(study: StudyFile, stage: int | None) -> dict[str, Any]:
    """The status as JSON: the study, the stage asked for and reached, each set's runs, and the time left."""
    status = study_status(study, stage=stage)
    out: dict[str, Any] = {"study": study.name, "file": str(study.path), "stage_asked": stage,
                           "planned_runs": len(planned_runs(study, stage=stage)),
                           "evaluations_a_run": study.ga.evaluations} | asdict(status)
    out["sets"] = [{**row, "in_progress": [{"seed": seed, "generations_completed": g}
                                           for seed, g in row["in_progress"]]} for row in out["sets"]]
    out["seconds_left"] = status.seconds_left
    return out
