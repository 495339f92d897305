"""The one error type for input a user can fix.

Every layer raises :class:`InputError` for a store that is not ours, an unknown individual, a
flag out of range or a genome of the wrong length, with a message of one line that says what is
wrong and how to fix it; the command line prints that line and exits non-zero. It is a
``ValueError``, so code that catches ``ValueError`` keeps working.
"""

from __future__ import annotations


class InputError(ValueError):
    """Input that cannot be used as given; the message says why and what to do instead."""
