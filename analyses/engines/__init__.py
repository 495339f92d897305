"""Engine robustness: each landscape conclusion asked of two studies evolved under two physics engines.

``landscape report-engines STUDY --against OTHER`` (:mod:`analyses.cli.report_engines`) reads both
studies' archives, matched by run set (:mod:`.pairing`), measures what it is asked for
(:mod:`.parts`, :mod:`.chaos`), reads each conclusion on each engine (:mod:`.conclusions`) and
whether it holds on both, one or neither (:mod:`.verdict`), as a study (:mod:`.study`), and writes
the report (:mod:`.render`).
"""
