"""Writing an STN study: GraphML, the figure, and the ``stn`` command's summary.

Each network goes to ``stn-{name}.graphml``, the shown one is drawn as ``stn.png``, and the ``stn``
command adds ``summary.json``. Everything is drawn from a :class:`StnStudy` already computed (its
layout included), so writing reads no store and fits nothing.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from analyses.lon.figure import write_graphml
from analyses.output.figures import save_figure
from analyses.output.report_folder import ReportFolder
from analyses.stn.figure import draw_stn
from analyses.stn.network import for_graphml
from analyses.stn.study import StnStudy


def write_stn_files(study: StnStudy, folder: ReportFolder) -> None:
    """The GraphML of every network and the figure of the shown one."""
    for name, g in study.networks.items():
        write_graphml(for_graphml(g), folder.file(f"stn-{name.replace(' ', '-')}.graphml"))
    m = study.metrics[study.shown]
    lay = study.layout
    fig, ax = plt.subplots(figsize=(8, 6.5))
    draw_stn(study.networks[study.shown], lay.pos, lay.groups, lay.best, lay.explained, ax,
             title=f"STN ({study.shown}), {study.partition.label}: {m['nodes']} locations, {m['shared_nodes']} "
                   f"shared, {m['best_nodes']} best")
    save_figure(fig, folder.file("stn.png"))


def write_stn_report(study: StnStudy, out: str | Path) -> Path:
    """The files of :func:`write_stn_files` and ``summary.json`` in ``out``; returns the summary's path."""
    folder = ReportFolder(out)
    write_stn_files(study, folder)
    return folder.write_json("summary.json", study.to_dict())
