"""The paper's experiment at its own scale, reported from a study's archives.

Public names: :func:`collect` (the archived runs, :class:`StudyRuns`), :func:`rescore` (final bests
scored again), :func:`assess_claims` (H1, H3, H4 with Holm), :func:`replicate` (all of it, as a
:class:`Replication`) and :func:`write_replication` (the report's files).
"""

from analyses.output.lazy import lazy_exports

_WHERE = {"collect": "collect", "StudyRuns": "collect", "ArchivedRun": "collect", "rescore": "rescore",
          "Rescores": "rescore", "assess_claims": "claims", "Claims": "claims", "replicate": "study_result",
          "Replication": "study_result", "write_replication": "report"}

__getattr__, __dir__ = lazy_exports(__name__, _WHERE)
__all__ = sorted(_WHERE)
