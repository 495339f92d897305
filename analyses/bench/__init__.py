"""The benchmarks of ``landscape bench``: the evaluation loop against bare physics; the GA against its evaluations."""

from analyses.bench.ga import ExecutorBench, GABench, bench_ga, format_ga_bench
from analyses.bench.simulation import SimulationBench, bench_simulation

__all__ = [
    "ExecutorBench",
    "GABench",
    "SimulationBench",
    "bench_ga",
    "bench_simulation",
    "format_ga_bench",
]
