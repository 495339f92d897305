"""The four agents of Table 2 and a sample of their landscapes (``landscape agents``)."""

from analyses.agents.summary import AgentSummary, format_agents, summarize_agents

__all__ = [
    "AgentSummary",
    "format_agents",
    "summarize_agents",
]
