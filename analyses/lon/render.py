"""Writing a LON study: each space's trace, networks, CMLON figure and basin map.

Each space gets its trace (CSV in the shared format), LON, MLON and CMLON (GraphML) and a figure
of the CMLON. Files of the basin identity carry ``-basin`` after the space's name, with ``{space}-basins.csv``
mapping each rounded node to its basin. Everything here is drawn from a :class:`LonStudy` (or a
trace's :class:`Networks`) already computed: nothing is sampled or evaluated, so a study can be
written again, or elsewhere, from its result.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from analyses.lon.basin import Basins
from analyses.lon.figure import draw_network, write_graphml
from analyses.lon.metrics import Networks
from analyses.lon.study import LonStudy, SpaceResult
from analyses.output.figures import save_figure
from analyses.output.report_folder import ReportFolder


def write_networks(nets: Networks, folder: ReportFolder, prefix: str, *, title: str, maximize: bool,
                   limits: tuple[float, float] | None = None) -> None:
    """``{prefix}lon``, ``-mlon``, ``-cmlon`` GraphML and the CMLON's figure ``{prefix}cmlon.png``.

    ``limits`` is the figure's colour scale (shared by the spaces a study compares; by default the
    network's own).
    """
    write_graphml(nets.lon, folder.file(f"{prefix}lon.graphml"))
    write_graphml(nets.mlon, folder.file(f"{prefix}mlon.graphml"))
    write_graphml(nets.cmlon, folder.file(f"{prefix}cmlon.graphml"))
    fig, ax = plt.subplots(figsize=(7, 6))
    draw_network(nets.cmlon, ax, title=title, maximize=maximize, limits=limits)
    save_figure(fig, folder.file(f"{prefix}cmlon.png"))


def file_tag(space: str, identity: str) -> str:
    """The prefix of a space's files under an identity: ``full``, ``full-basin``."""
    return space if identity == "rounded" else f"{space}-{identity}"


def write_space(result: SpaceResult, folder: ReportFolder, *, precision: int, maximize: bool = True,
                limits: tuple[float, float] | None = None) -> None:
    """One space's files under each of its identities (see the module docstring)."""
    for identity, naming in result.namings.items():
        tag = file_tag(result.space, identity)
        result.traces[identity].write(folder.file(f"{tag}-trace.csv"))
        metrics = result.identities[identity]
        nodes = f"{metrics['optima']['value']} optima, precision {precision}" if identity == "rounded" else \
            f"{metrics['optima']['value']} basins of optima at precision {precision}"
        write_networks(result.networks[identity], folder, f"{tag}-", maximize=maximize, limits=limits,
                       title=f"{result.space}: CMLON of {nodes}, {metrics['funnels']['value']} funnels\n"
                             f"{result.problem}")
        if isinstance(naming, Basins):
            folder.write_csv(f"{result.space}-basins.csv", ["node", "basin"], sorted(naming.basin.items()))


def write_lon_study(study: LonStudy, folder: ReportFolder) -> None:
    """Every space's files, the figures on the study's one colour scale."""
    for result in study.spaces:
        write_space(result, folder, precision=study.precision, maximize=study.maximize, limits=study.limits)


def lon_summary(study: LonStudy, *, settings: Mapping[str, Any], warnings: Sequence[str]) -> dict[str, Any]:
    """The ``lon`` command's summary: the settings its command line gave, the pilot's warnings, the spaces."""
    return {"settings": dict(settings), "warnings": list(warnings), "spaces": [r.to_dict() for r in study.spaces]}


def write_lon_report(study: LonStudy, out: str | Path, *, settings: Mapping[str, Any],
                     warnings: Sequence[str]) -> dict[str, Any]:
    """Writes the study's files and ``summary.json`` into ``out``, and returns the summary."""
    folder = ReportFolder(out)
    write_lon_study(study, folder)
    summary = lon_summary(study, settings=settings, warnings=warnings)
    folder.write_json("summary.json", summary)
    return summary
