"""The benchmarks of ``landscape bench``: the evaluation loop against bare physics; the GA against its evaluations."""

from analyses.output.lazy import lazy_exports

_WHERE = {
    "ExecutorBench": "ga",
    "GABench": "ga",
    "SimulationBench": "simulation",
    "bench_ga": "ga",
    "bench_simulation": "simulation",
    "format_ga_bench": "ga",
}

__getattr__, __dir__ = lazy_exports(__name__, _WHERE)
__all__ = sorted(_WHERE)
