"""The errors of the dustflow_plot reader and views.

Every problem with an input file raises :class:`DustflowInputError`, whose message
names the file and says what was expected; a bad option value raises :class:`UsageError`.
"""
from __future__ import annotations

__all__ = ["DustflowInputError", "UsageError"]


class DustflowInputError(Exception):
    """An input file is missing, is not the expected dustflow output, or lacks
    what a view needs.  ``str(err)`` is a one-line message naming the file."""

    def __init__(self, path, message):
        self.path = str(path)
        self.message = message
        super().__init__(f"{self.path}: {message}")


class UsageError(ValueError):
    """A bad option value (not tied to a file)."""
