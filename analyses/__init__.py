"""The analyses of the landscape, one subpackage per concept, and the command line.

* :mod:`analyses.evolution`: final bests compared, Fig. 2, start robustness, the evolution report.
* :mod:`analyses.knockout`: knockouts, epistasis, Fig. 5, the knockout report.
* :mod:`analyses.agents`: the four agents of Table 2.
* :mod:`analyses.bench`: the benchmarks.
* :mod:`analyses.output`: what every analysis shares for output (report folders, figures, tables).
* :mod:`analyses.cli`: the ``landscape`` command line.
* To come: :mod:`analyses.walks`, :mod:`analyses.projection`, :mod:`analyses.bypass`,
  :mod:`analyses.lon`, :mod:`analyses.stn`, :mod:`analyses.stats`, :mod:`analyses.report`.

Every analysis takes any :class:`landscape.Problem` and evaluates through
:class:`evolve.Evaluator`, so it is tested first on a synthetic problem whose answer is known.
"""
