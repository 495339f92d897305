"""Analyses of fitness landscapes, and the ``landscape`` command line."""
