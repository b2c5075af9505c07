"""FACS action units and expressions as data: resolve ``{AU12: 0.8, expression joy: 1}`` into contractions.

Nothing here knows about faces. An action unit maps deformer (muscle or zone) names to weights, optionally with
``R``/``L`` halves so ``AU12R``/``AU12L`` fire one side; an expression maps *terms* to intensities. A term is an
AU name (with an optional R/L suffix), ``expression NAME`` or a bare expression name, or a deformer name. The
contraction of a deformer is the sum over terms of intensity × weight; the scene clamps it to its range.

Scenes name libraries with the top-level keys ``action_units:`` and ``expressions:``: a YAML file path (relative
to the scene; when the file has a section of the same name, that section is used), an inline mapping, or a list
of those merged in order, later entries replacing earlier ones of the same name.
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from engine.errors import MimikaError, SceneError, UsageError, did_you_mean
from engine.schema import Ctx, Field, check_mapping
from engine.yamlio import LineDict, LineList, atomic_write_bytes, load_yaml, parse_yaml

SIDES = ("R", "L")
LIBRARY_SECTIONS = {"action_units", "expressions"}
EXPRESSION_PREFIX = "expression "
NAME_RE = re.compile(r"^[A-Za-z_][A-Za-z0-9_.-]*$")

AU_FIELDS = {
    "name": Field("str", "what the unit does, e.g. 'lip corner puller'"),
    "muscles": Field("mapping", "deformer name -> weight, for both sides (or a midline muscle)"),
    "R": Field("mapping", "deformer name -> weight for the person's right side (fired by AU…R)"),
    "L": Field("mapping", "deformer name -> weight for the person's left side (fired by AU…L)"),
}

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
        """Contraction per deformer name for terms -> intensities (summed; unmentioned deformers absent)."""
        fail = fail or _usage_fail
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
                weights = self.resolve(item.terms, _expression_fail(item), (*_stack, item.name))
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


def _usage_fail(term: str, message: str) -> MimikaError:
    return UsageError(message, "--au")


def _expression_fail(ex: Expression) -> Fail:
    return lambda term, message: SceneError(message, ex.file, ex.lines.get(term, ex.line))


# --- loading --------------------------------------------------------------------------------------------------


def _sources(value: Any, section: str, base: Path, file: str,
             line: int) -> list[tuple[LineDict, str, Path | None]]:
    """(mapping, file it came from, path when from a file) for each source of a section."""
    items = value if isinstance(value, LineList) else [value]
    out = []
    for i, item in enumerate(items):
        where = value.line_of(i) if isinstance(value, LineList) else line
        if isinstance(item, LineDict):
            out.append((item, file, None))
            continue
        try:
            path = (base / item).resolve()
            found = path.is_file()
        except (OSError, ValueError):  # a name the OS cannot use (too long, a NUL byte) is not there either
            path, found = base / item[:80], False
        if not found:
            raise SceneError(f"'{section}' file '{item}' not found (looked for {path})", file, where)
        doc = load_yaml(path)
        if doc is None:
            doc = LineDict()
            doc.line, doc.key_lines = 1, {}
        if not isinstance(doc, LineDict):
            raise SceneError(f"a '{section}' file must hold a mapping of names", path, 1)
        if LIBRARY_SECTIONS & set(doc):  # a library file with sections: take ours (maybe absent)
            doc = doc.get(section)
            if doc is None:
                continue
            if not isinstance(doc, LineDict):
                raise SceneError(f"'{section}' must be a mapping of names", path, 1)
        out.append((doc, str(path), path))
    return out


def _weights(ctx: Ctx, node: Any, what: str, deformers: list[str]) -> dict[str, float]:
    if not isinstance(node, LineDict):
        raise ctx.fail(f"{what} must map muscle names to weights", getattr(node, "line", 1))
    out = {}
    for name, value in node.items():
        line = node.line_of(name)
        if name not in deformers:
            raise ctx.fail(f"{what} names '{name}', which is no zone or muscle of the scene"
                           f"{did_you_mean(name, deformers)}", line)
        if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
            raise ctx.fail(f"the weight of '{name}' in {what} must be a number (not inf or NaN), got {value!r}", line)
        out[name] = float(value)
    return out


def _check_name(ctx: Ctx, name: str, what: str, line: int) -> None:
    if not NAME_RE.match(name):
        raise ctx.fail(f"{what} name '{name}' must be letters, digits, '_', '-' or '.', starting with a letter",
                       line)


def load_facs(action_units: Any, expressions: Any, base: Path, file: str, lines: dict[str, int],
              deformers: list[str]) -> Facs:
    """Read and check the scene's ``action_units``/``expressions`` values (either may be None)."""
    facs = Facs(deformers=list(deformers))
    if action_units is not None:
        for doc, src, _ in _sources(action_units, "action_units", base, file, lines.get("action_units", 1)):
            ctx = Ctx(src)
            for name, node in doc.items():
                line = doc.line_of(name)
                _check_name(ctx, name, "an action unit", line)
                if name in deformers:
                    raise ctx.fail(f"action unit '{name}' has the name of a zone or muscle", line)
                values = check_mapping(ctx, node, AU_FIELDS, f"action unit '{name}'")
                both = _weights(ctx, values["muscles"], f"'{name}'", deformers) if values["muscles"] else {}
                sides = {s: _weights(ctx, values[s], f"'{name}' {s}", deformers) for s in SIDES if values[s]}
                if not both and not sides:
                    raise ctx.fail(f"action unit '{name}' needs 'muscles', 'R' or 'L'", line)
                facs.action_units[name] = ActionUnit(name, values["name"] or "", both, sides, src, line)
    if expressions is not None:
        for doc, src, path in _sources(expressions, "expressions", base, file, lines.get("expressions", 1)):
            ctx = Ctx(src)
            if path is not None:
                facs.expression_files.append(path)
            for name, node in doc.items():
                line = doc.line_of(name)
                _check_name(ctx, name, "an expression", line)
                if name in deformers or name in facs.action_units:
                    raise ctx.fail(f"expression '{name}' has the name of a muscle or action unit", line)
                if not isinstance(node, LineDict):
                    raise ctx.fail(f"expression '{name}' must map action units, expressions or muscles to "
                                   "intensities, e.g. {AU6: 0.8, AU12: 1}", line)
                terms = {}
                for term, value in node.items():
                    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
                        raise ctx.fail(f"the intensity of '{term}' in expression '{name}' must be a number "
                                       f"(not inf or NaN), got {value!r}", node.line_of(term))
                    terms[term] = float(value)
                facs.expressions[name] = Expression(name, terms, src, line, dict(node.key_lines))
    for ex in facs.expressions.values():  # every term must resolve, and no expression may include itself
        facs.resolve({ex.name: 1.0}, _expression_fail(ex))
    return facs


def parse_assignments(text: str, option: str) -> tuple[str, float]:
    """``NAME`` or ``NAME=I`` from the command line (intensity 1 when omitted)."""
    name, sep, value = text.partition("=")
    name = name.strip()
    if not name:
        raise UsageError(f"expected NAME or NAME=INTENSITY, got '{text}'", option)
    if not sep:
        return name, 1.0
    try:
        number = float(value)
    except ValueError:
        raise UsageError(f"intensity '{value}' of '{name}' is not a number", option) from None
    if not math.isfinite(number):  # NaN would pass every range clamp unnoticed
        raise UsageError(f"intensity '{value}' of '{name}' must be a finite number", option)
    return name, number


# --- saving a face as a named expression (keeps the rest of the file, comments included) -----------------------


def _block(name: str, values: Mapping[str, float], indent: str) -> list[str]:
    def key(text: str) -> str:
        return text if NAME_RE.match(text) else json.dumps(text)

    lines = [f"{indent}{key(name)}:" + ("" if values else " {}")]
    lines += [f"{indent}  {key(k)}: {round(float(v), 4):g}" for k, v in values.items()]
    return lines


def _trim_end(lines: list[str], start: int, end: int) -> int:
    """Move ``end`` back over blank and comment lines: they belong to what follows."""
    while end > start and (not lines[end - 1].strip() or lines[end - 1].lstrip().startswith("#")):
        end -= 1
    return end


def save_expression(path: Path | str, name: str, values: Mapping[str, float]) -> None:
    """Add or replace expression ``name`` in a user YAML file, atomically, by editing text (not re-dumping).

    The file may be a bare mapping of expressions or have an ``expressions:`` section; a missing file is created
    with an ``expressions:`` section. Other entries, comments and formatting stay as they were.
    """
    path = Path(path)
    if not NAME_RE.match(name):
        raise UsageError(f"expression name '{name}' must be letters, digits, '_', '-' or '.'", str(path))
    text = path.read_text(encoding="utf-8") if path.exists() else "# Expressions saved by mimika.\nexpressions:\n"
    doc = parse_yaml(text, path)
    lines = text.splitlines()
    if doc is None:
        doc = LineDict()
        doc.line, doc.key_lines = 1, {}
    if not isinstance(doc, LineDict):
        raise SceneError("an expressions file must hold a mapping", path, 1)
    if "expressions" in doc:
        section = doc["expressions"]
        key_line = doc.line_of("expressions")
        later = [ln for ln in doc.key_lines.values() if ln > key_line]
        sec_start, sec_end = key_line, (min(later) - 1 if later else len(lines))
        indent = "  "
        if section is not None and not isinstance(section, LineDict):
            raise SceneError("'expressions' must be a mapping", path, key_line)
        if not section:
            section = LineDict()
            section.line, section.key_lines = key_line, {}
            if "{" in lines[key_line - 1]:  # "expressions: {}": make it a block header before adding a block
                lines[key_line - 1] = "expressions:"
    else:
        section, sec_start, sec_end, indent = doc, 0, len(lines), ""
    if section.key_lines:
        first = lines[min(section.key_lines.values()) - 1]
        indent = first[: len(first) - len(first.lstrip())]
    block = _block(name, values, indent)
    if name in section:
        start = section.line_of(name) - 1
        siblings = [ln - 1 for ln in section.key_lines.values() if ln - 1 > start]
        end = _trim_end(lines, start + 1, min(siblings) if siblings else sec_end)
        lines[start:end] = block
    else:
        end = _trim_end(lines, sec_start, sec_end)
        lines[end:end] = block
    new_text = "\n".join(lines) + "\n"
    check = parse_yaml(new_text, path)  # never write a file we could not read back
    saved = check.get("expressions", check) if isinstance(check, LineDict) else None
    if not isinstance(saved, LineDict) or name not in saved:
        raise SceneError(f"could not add expression '{name}' to this file's layout; edit it by hand", path)
    atomic_write_bytes(path, new_text.encode("utf-8"))


def apply_face(facs: Facs, terms: Mapping[str, float], fail: Fail | None = None, reset: bool = True) -> dict:
    """Set the current app's contractions to the face ``terms`` describe (from neutral unless ``reset`` is
    False); values are clamped to each deformer's range. Returns the resolved contractions."""
    from engine import world  # the ECS side; imported here because world imports the scene module

    values = facs.resolve(terms, fail)
    if reset:
        world.reset()
    for name, value in values.items():
        world.set_contraction(name, value)
    return values
