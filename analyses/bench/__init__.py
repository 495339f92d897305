"""The benchmarks of ``landscape bench``: loop against bare physics; GA against its evaluations; solver fidelity."""

from analyses.output.lazy import lazy_exports

_WHERE = {
    "CANDIDATES": "fidelity",
    "Candidate": "fidelity",
    "DRIVES": "servo",
    "FidelityBench": "fidelity",
    "bench_fidelity": "fidelity",
    "evolved_genomes": "mix",
    "format_fidelity_bench": "fidelity",
    "plot_tradeoff": "tradeoff",
    "random_genomes": "mix",
    "run_drive": "servo",
    "ExecutorBench": "ga",
    "GABench": "ga",
    "SimulationBench": "simulation",
    "bench_ga": "ga",
    "bench_simulation": "simulation",
    "format_ga_bench": "ga",
}

__getattr__, __dir__ = lazy_exports(__name__, _WHERE)
__all__ = sorted(_WHERE)
