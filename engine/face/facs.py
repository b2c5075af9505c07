"""FACS action units and expressions as data: resolve ``{AU12: 0.8, expression joy: 1}`` into contractions.

An action unit maps deformer (muscle or zone) names to weights, optionally with
``R``/``L`` halves so ``AU12R``/``AU12L`` fire one side; an expression maps *terms* to intensities. A term is an
AU name (with an optional R/L suffix), ``expression NAME`` or a bare expression name, or a deformer name. The
contraction of a deformer is the sum over terms of intensity × weight; the scene clamps it to its range.

Scenes name libraries with the top-level keys ``action_units:`` and ``expressions:`` (``engine.face.library``
reads them); ``engine.face.save`` writes a face into a library file.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from engine.core.errors import MimikaError, SceneError, did_you_mean

SIDES = ("R", "L")
EXPRESSION_PREFIX = "expression "
NAME_RE = re.compile(r"^[A-Za-z_][A-Za-z0-9_.-]*$")

Fail = Callable[[str, str], MimikaError]  # (term, message) -> error to raise


@dataclass
class ActionUnit:
    name: str
    title: str
    both: dict[str, float]
    sides: dict[str, dict[str, float]]  # "R"/"L" -> weights
    file: str
    line: int

    def weights(self, side: str | None) -> dict[str, float]:
        """Deformer weights; one side fires the shared/midline muscles at half weight (AU4R + AU4L = AU4)."""
        half = 1.0 if side is None else 0.5
        out = {name: half * w for name, w in self.both.items()}
        for s in (SIDES if side is None else (side,)):
            for name, w in self.sides.get(s, {}).items():
                out[name] = out.get(name, 0.0) + w
        return out


@dataclass
class Expression:
    name: str
    terms: dict[str, float]
    file: str
    line: int
    lines: dict[str, int] = field(default_factory=dict)


@dataclass
class Facs:
    """The action units and expressions a scene can use, checked against its deformer names."""

    action_units: dict[str, ActionUnit] = field(default_factory=dict)
    expressions: dict[str, Expression] = field(default_factory=dict)
    deformers: list[str] = field(default_factory=list)
    expression_files: list[Path] = field(default_factory=list)  # file sources of 'expressions', in order

    def au_terms(self) -> list[str]:
        out = []
        for name, au in self.action_units.items():
            out.append(name)
            out += [name + s for s in SIDES if au.sides]
        return out

    def terms(self) -> list[str]:
        return self.au_terms() + list(self.expressions) + list(self.deformers)

    def _lookup(self, term: str, fail: Fail) -> tuple[str, Any]:
        text = term.strip()
        if text.startswith(EXPRESSION_PREFIX):
            name = text[len(EXPRESSION_PREFIX):].strip()
            if name not in self.expressions:
                raise fail(term, f"unknown expression '{name}'{did_you_mean(name, self.expressions)}; "
                                 f"known: {', '.join(self.expressions) or 'none'}")
            return "expression", self.expressions[name]
        if text in self.action_units:
            return "au", (self.action_units[text], None)
        if text[-1:] in SIDES and text[:-1] in self.action_units:
            au = self.action_units[text[:-1]]
            if not au.sides:
                raise fail(term, f"action unit '{au.name}' has no sides (it defines no 'R'/'L' muscles)")
            return "au", (au, text[-1])
        if text in self.expressions:
            return "expression", self.expressions[text]
        if text in self.deformers:
            return "deformer", text
        raise fail(term, f"unknown action unit, expression or muscle '{term}'{did_you_mean(text, self.terms())}")

    def resolve(self, terms: Mapping[str, float], fail: Fail | None = None,
                _stack: tuple[str, ...] = ()) -> dict[str, float]:
        """Contraction per deformer name for terms -> intensities (summed; unmentioned deformers absent).

        ``fail(term, message)`` makes the error for a term that does not resolve: callers say where the terms
        came from (an option, a file and line)."""
        fail = fail or _plain_fail
        out: dict[str, float] = {}
        for term, intensity in terms.items():
            kind, item = self._lookup(term, fail)
            if kind == "deformer":
                weights = {item: 1.0}
            elif kind == "au":
                weights = item[0].weights(item[1])
            else:
                if item.name in _stack:
                    raise fail(term, f"expression '{item.name}' includes itself "
                                     f"({' -> '.join((*_stack, item.name))})")
                weights = self.resolve(item.terms, expression_fail(item), (*_stack, item.name))
            for name, w in weights.items():
                out[name] = out.get(name, 0.0) + float(intensity) * w
        return out

    def describe(self) -> list[str]:
        """One line per AU and expression, for ``mimika check``."""
        lines = []
        for name, au in self.action_units.items():
            sides = "/".join(s for s in SIDES if s in au.sides)
            muscles = ", ".join(sorted(au.weights(None)))
            lines.append(f"{name}{f' ({sides})' if sides else ''}: {au.title or ''} [{muscles}]")
        for name, ex in self.expressions.items():
            lines.append(f"expression {name}: " + ", ".join(f"{t} {v:g}" for t, v in ex.terms.items()))
        return lines


def _plain_fail(term: str, message: str) -> MimikaError:
    return MimikaError(message)


def expression_fail(ex: Expression) -> Fail:
    return lambda term, message: SceneError(message, ex.file, ex.lines.get(term, ex.line))
