"""The one error type users see: every message says where (file:line or option) and what was expected."""

from __future__ import annotations

import difflib
from collections.abc import Iterable
from pathlib import Path


class MimikaError(Exception):
    """A user-facing failure. ``where`` is a file path, an option name, or empty."""

    def __init__(self, message: str, where: str | Path | None = None, line: int | None = None) -> None:
        self.message = message
        self.where = str(where) if where is not None else ""
        self.line = line
        super().__init__(str(self))

    def __str__(self) -> str:
        if self.where and self.line:
            return f"{self.where}:{self.line}: {self.message}"
        if self.where:
            return f"{self.where}: {self.message}"
        return self.message


class SceneError(MimikaError):
    """Invalid scene, mesh or material data."""


class UsageError(MimikaError):
    """Invalid command-line usage."""


class GLUnavailableError(MimikaError):
    """No OpenGL context could be created."""


def did_you_mean(word: str, choices: Iterable[str]) -> str:
    """A ' (did you mean 'x'?)' suffix, or '' when nothing is close."""
    options = list(dict.fromkeys(choices))
    close = difflib.get_close_matches(word, options, n=len(options) or 1, cutoff=0.6)
    if not close:
        return ""
    # difflib breaks ties by reverse string order ('y' -> '-y'); prefer the earlier choice ('+y') instead
    score = {c: difflib.SequenceMatcher(None, word, c).ratio() for c in close}
    best = max(score.values())
    return f" (did you mean '{next(c for c in options if score.get(c) == best)}'?)"
