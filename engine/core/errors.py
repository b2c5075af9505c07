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
        self.anchor = 0  # the line of the file being checked that led here, for sorting (see SceneErrors.of)
        super().__init__(str(self))

    def __str__(self) -> str:
        if self.where and self.line:
            return f"{self.where}:{self.line}: {self.message}"
        if self.where:
            return f"{self.where}: {self.message}"
        return self.message


class SceneError(MimikaError):
    """Invalid scene, mesh or material data."""


class SceneErrors(SceneError):
    """Several errors of one file, reported at once in file order: one ``file:line: message`` per line, at most
    ``LIMIT`` of them. ``where``/``line``/``message`` are the first error's, so a caller that wants one gets it."""

    LIMIT = 20

    def __init__(self, errors: list[SceneError]) -> None:
        self.errors = errors
        first = errors[0]
        super().__init__(first.message, first.where, first.line)

    @staticmethod
    def of(errors: list[SceneError], file: str) -> SceneError:
        """One error as itself, several as a SceneErrors: this file's in line order, then the others (each
        where the line of this file that named it, its ``anchor``, puts it)."""
        flat: list[SceneError] = []
        for error in errors:
            flat.extend(error.errors if isinstance(error, SceneErrors) else [error])
        unique = list({str(e): e for e in flat}.values())  # one mistake seen by two checks is reported once
        unique.sort(key=lambda e: e.line or 0 if e.where == file and not e.anchor else e.anchor)
        return unique[0] if len(unique) == 1 else SceneErrors(unique)

    def __str__(self) -> str:
        shown = [str(e) for e in self.errors[: self.LIMIT]]
        more = len(self.errors) - self.LIMIT
        if more > 0:
            shown.append(f"... and {more} more error{'s' if more > 1 else ''} (fix these first)")
        return "\n".join(shown)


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
