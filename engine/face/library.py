"""Reading FACS libraries: the scene's ``action_units:`` and ``expressions:`` values, checked against its deformers.

Each value is a YAML file path (relative to the scene; when the file has a section of the same name, that
section is used), an inline mapping, or a list of those merged in order, later entries replacing earlier ones
of the same name.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from engine.core.errors import SceneError, did_you_mean
from engine.core.schema import Ctx, Field, check_mapping
from engine.core.yamlio import LineDict, LineList, load_yaml
from engine.face.facs import NAME_RE, SIDES, ActionUnit, Expression, Facs, expression_fail

LIBRARY_SECTIONS = {"action_units", "expressions"}

AU_FIELDS = {
    "name": Field("str", "what the unit does, e.g. 'lip corner puller'"),
    "muscles": Field("mapping", "deformer name -> weight, for both sides (or a midline muscle)"),
    "R": Field("mapping", "deformer name -> weight for the person's right side (fired by AU…R)"),
    "L": Field("mapping", "deformer name -> weight for the person's left side (fired by AU…L)"),
}


def _sources(value: Any, section: str, base: Path, file: str, line: int,
             parsed: dict[Path, Any]) -> list[tuple[LineDict, str, Path | None]]:
    """(mapping, file it came from, path when from a file) for each source of a section; ``parsed`` holds the
    files read so far (one library file usually gives both sections: it is parsed once)."""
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
        if path not in parsed:
            parsed[path] = load_yaml(path)
        doc = parsed[path]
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
    parsed: dict[Path, Any] = {}
    if action_units is not None:
        for doc, src, _ in _sources(action_units, "action_units", base, file, lines.get("action_units", 1),
                                    parsed):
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
        for doc, src, path in _sources(expressions, "expressions", base, file, lines.get("expressions", 1),
                                       parsed):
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
        facs.resolve({ex.name: 1.0}, expression_fail(ex))
    return facs
