"""The bypass detector: frozen-body against free-body paths between two genomes (issue 13).

Modules: :mod:`~analyses.bypass.align` (B's hidden neurons relabelled to A's),
:mod:`~analyses.bypass.path` (the derivative-free path search, body frozen or free),
:mod:`~analyses.bypass.detector` (barriers over replicates, and the verdict).
"""

from analyses.output.lazy import lazy_exports

_WHERE = {
    "Alignment": "align",
    "Barrier": "detector",
    "Detection": "detector",
    "Path": "path",
    "PathSettings": "path",
    "align_hidden": "align",
    "barrier": "detector",
    "best_path": "path",
    "detect": "detector",
}

__getattr__, __dir__ = lazy_exports(__name__, _WHERE)
__all__ = sorted(_WHERE)
