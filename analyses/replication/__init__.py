"""The paper's experiment at its own scale, reported from a study's archives.

Public names: :func:`collect` (the archived runs, :class:`StudyRuns`), :func:`rescore` (final bests
scored again), :func:`assess_claims` (H1, H3, H4 with Holm), :func:`assess_secondary` (the paper's
other claims), :func:`knockout_null` (the knockouts against selected random children),
:func:`replicate` (all of it, as a :class:`Replication`), :func:`write_replication` (the report's
files), :func:`check_report` (is a report still its archives?), :func:`replication_looks` (the
tests' error over the study's looks) and :func:`null_cost` (the matched null's cost, estimated).
"""

from analyses.output.lazy import lazy_exports

_WHERE = {"collect": "collect", "StudyRuns": "collect", "ArchivedRun": "collect", "rescore": "rescore",
          "Rescores": "rescore", "assess_claims": "claims", "Claims": "claims", "replicate": "study_result",
          "Replication": "study_result", "write_replication": "report",
          "check_report": "manifest", "ArchiveSet": "manifest", "knockout_null": "selected_null",
          "KnockoutNull": "selected_null", "assess_secondary": "secondary", "SecondaryClaims": "secondary",
          "replication_looks": "looks", "null_cost": "null_cost"}

__getattr__, __dir__ = lazy_exports(__name__, _WHERE)
__all__ = sorted(_WHERE)
