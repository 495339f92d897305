"""Replays: one logged individual re-simulated (and filmed), or every one of some stores, against the log."""
