"""What every analysis shares for output: report folders, figures, tables, progress bars, genome files.

Public names: :class:`ReportFolder`, :func:`save_figure`, :func:`write_csv`, :func:`group_name`,
:func:`group_order`, :func:`incomplete_text`, :func:`progress_bar`, :func:`read_genome`.
"""

from analyses.output.figures import save_figure
from analyses.output.genomes import read_genome
from analyses.output.progress import progress_bar
from analyses.output.report_folder import ReportFolder
from analyses.output.tables import group_name, group_order, incomplete_text, write_csv

__all__ = ["ReportFolder", "group_name", "group_order", "incomplete_text", "progress_bar", "read_genome",
           "save_figure", "write_csv"]
