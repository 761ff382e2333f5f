"""The one error type that means "the user's input is wrong", not "the code is wrong".

``fleetsim``'s command line reports a :class:`UsageError` as one line with exit status 2 (the
argparse convention); any other exception is a bug and propagates with its traceback (exit 1).
"""
from __future__ import annotations


class UsageError(ValueError):
    """An argument, a file or a value given by the user is invalid; the message names it and
    says what is wrong. A ``ValueError``, so code that validates input can be caught as before."""


class UnknownName(UsageError, KeyError):
    """A name looked up in a table (a world, a robot type, a preset, a model) that the table
    lacks; also a ``KeyError``, as a failed lookup is."""

    def __str__(self) -> str:          # KeyError would quote the message
        return str(self.args[0]) if self.args else ""


class OutputExists(UsageError, FileExistsError):
    """An output the user named (``--out``, a bag) exists already and would be overwritten;
    also a ``FileExistsError``."""
