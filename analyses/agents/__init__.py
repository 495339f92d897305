"""The four agents of Table 2 and a sample of their landscapes (``landscape agents``)."""

from analyses.output.lazy import lazy_exports

_WHERE = {
    "AgentSummary": "summary",
    "format_agents": "summary",
    "summarize_agents": "summary",
}

__getattr__, __dir__ = lazy_exports(__name__, _WHERE)
__all__ = sorted(_WHERE)
