"""Declarative checks for YAML mappings: unknown keys, types, ranges — each error with file:line.

A mapping reports every bad key at once (``SceneErrors``), so a copied file is fixed in one pass, not one
error per run; ``Ctx.attempt`` lets a caller go on after a failed part and gather the rest.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from engine.core.errors import SceneError, SceneErrors, did_you_mean
from engine.core.yamlio import LineDict, LineList


@dataclass(frozen=True)
class PointRef:
    """A 3D point written as [x, y, z] or as a landmark name with an optional offset."""

    xyz: tuple[float, float, float] | None = None
    landmark: str | None = None
    offset: tuple[float, float, float] = (0.0, 0.0, 0.0)
    line: int = field(default=0, compare=False)  # so moving a line in the file is not a change of the point

    def resolve(self, landmarks: dict[str, tuple[float, float, float]], file: str) -> tuple[float, float, float]:
        if self.xyz is not None:
            return self.xyz
        assert self.landmark is not None
        if self.landmark not in landmarks:
            hint = did_you_mean(self.landmark, landmarks) if landmarks else " (the scene has no landmarks file)"
            raise SceneError(f"unknown landmark '{self.landmark}'{hint}", file, self.line)
        base = landmarks[self.landmark]
        if not isinstance(base, tuple):
            raise SceneError(f"landmark '{self.landmark}' is a number; a point [x, y, z] is needed here", file,
                             self.line)
        return (base[0] + self.offset[0], base[1] + self.offset[1], base[2] + self.offset[2])


@dataclass(frozen=True)
class FileRef:
    """A file a scene names, resolved against the scene file's folder. ``stamp`` (mtime, size) makes a file
    edited on disk compare unequal, so hot reload rebuilds what reads it."""

    path: Path
    text: str  # as written, for messages
    line: int = field(default=0, compare=False)
    stamp: tuple[int, int] = (0, 0)


@dataclass(frozen=True)
class Field:
    """One key of a mapping. ``kind`` is a name from ``CHECKERS``; ``extra`` passes options to the checker."""

    kind: str
    doc: str
    required: bool = False
    default: Any = None
    extra: dict[str, Any] = field(default_factory=dict)


class Ctx:
    """Where we are: the file, for messages; ``errors`` gathers what ``attempt`` blocks raised."""

    errors: list[SceneError] | None = None

    def __init__(self, file: str) -> None:
        self.file = file
        self.errors = []

    def fail(self, message: str, line: int) -> SceneError:
        return SceneError(message, self.file, line)

    @property
    def folder(self) -> Path:
        return Path(self.file).parent

    @contextmanager
    def attempt(self, anchor: int | None = None) -> Iterator[None]:
        """Run a part of the file's checks; a SceneError it raises is kept (``raise_gathered`` reports them all)
        instead of ending the checks. ``anchor``: the line of this file that a failure in another file (one it
        names) sorts by."""
        try:
            yield
        except SceneError as exc:
            if self.errors is None:
                raise
            for error in exc.errors if isinstance(exc, SceneErrors) else [exc]:
                if error.where != self.file or not error.line:
                    error.anchor = anchor if anchor is not None else error.line or 0
                self.errors.append(error)

    def raise_gathered(self) -> None:
        """Raise what ``attempt`` gathered, in file order (one error as itself); nothing when all passed."""
        if self.errors:
            errors, self.errors = self.errors, []
            raise SceneErrors.of(errors, self.file)


def _type_name(value: Any) -> str:
    if isinstance(value, LineDict | dict):
        return "a mapping"
    if isinstance(value, LineList | list):
        return "a list"
    if value is None:
        return "nothing"
    if isinstance(value, bool):
        return f"'{str(value).lower()}'"
    return f"'{value}'"


def _looks_numeric(text: str) -> bool:
    try:
        return math.isfinite(float(text))
    except ValueError:
        return False


def _number(ctx: Ctx, key: str, value: Any, line: int, extra: dict[str, Any], integer: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        expected = "an integer" if integer else "a number"
        hint = ""
        if isinstance(value, str) and _looks_numeric(value):  # YAML 1.1 reads 1e-3 (no dot) as text
            hint = f" (YAML reads '{value}' as text: write it with a dot, e.g. {value.replace('e', '.0e', 1)})"
        raise ctx.fail(f"'{key}' must be {expected}, got {_type_name(value)}{hint}", line)
    if integer and not isinstance(value, int):
        raise ctx.fail(f"'{key}' must be an integer, got {_type_name(value)}", line)
    if not math.isfinite(value):
        raise ctx.fail(f"'{key}' must be a finite number, got {value}", line)
    low, high = extra.get("min"), extra.get("max")
    if low is not None and value < low or high is not None and value > high:
        bound = (f"between {low:g} and {high:g}" if low is not None and high is not None
                 else f"at least {low:g}" if low is not None else f"at most {high:g}")
        raise ctx.fail(f"'{key}' must be {bound}, got {value}", line)
    if extra.get("positive") and value <= 0:
        raise ctx.fail(f"'{key}' must be greater than 0, got {value}", line)
    return int(value) if integer else float(value)


def _vec3(ctx: Ctx, key: str, value: Any, line: int) -> tuple[float, float, float]:
    if not isinstance(value, list) or len(value) != 3:
        raise ctx.fail(f"'{key}' must be a list of 3 numbers [x, y, z], got {_type_name(value)}", line)
    return tuple(_number(ctx, key, v, line, {}) for v in value)  # type: ignore[return-value]


def _pair(ctx: Ctx, key: str, value: Any, line: int, extra: dict[str, Any]) -> tuple[float, float]:
    """Two numbers [a, b] (each checked against ``extra``: min, max, positive)."""
    if not isinstance(value, list) or len(value) != 2:
        raise ctx.fail(f"'{key}' must be a list of 2 numbers [a, b], got {_type_name(value)}", line)
    return tuple(_number(ctx, key, v, line, extra) for v in value)  # type: ignore[return-value]


def _point(ctx: Ctx, key: str, value: Any, line: int, extra: dict[str, Any]) -> PointRef:
    if isinstance(value, str):
        return PointRef(landmark=value, line=line)
    if isinstance(value, LineDict):
        inner = check_mapping(ctx, value, POINT_FIELDS, f"point '{key}'")
        return PointRef(landmark=inner["at"], offset=inner["offset"], line=value.line)
    if isinstance(value, list):
        return PointRef(xyz=_vec3(ctx, key, value, line), line=line)
    raise ctx.fail(
        f"'{key}' must be a point: [x, y, z], a landmark name, or {{at: landmark, offset: [dx, dy, dz]}}; "
        f"got {_type_name(value)}",
        line,
    )


def _points(ctx: Ctx, key: str, value: Any, line: int, extra: dict[str, Any]) -> list[PointRef]:
    counts: tuple[int, ...] = extra.get("counts", ())
    if not isinstance(value, LineList):
        raise ctx.fail(f"'{key}' must be a list of points, got {_type_name(value)}", line)
    if counts and len(value) not in counts:
        want = " or ".join(str(c) for c in counts)
        raise ctx.fail(f"'{key}' must have {want} points, got {len(value)}", line)
    return [_point(ctx, key, item, value.line_of(i), {}) for i, item in enumerate(value)]


def _range(ctx: Ctx, key: str, value: Any, line: int, extra: dict[str, Any]) -> tuple[float, float]:
    if not isinstance(value, list) or len(value) != 2:
        raise ctx.fail(f"'{key}' must be [low, high], got {_type_name(value)}", line)
    low, high = (_number(ctx, key, v, line, {}) for v in value)
    if low >= high:
        raise ctx.fail(f"'{key}' is reversed or empty: low {low} must be less than high {high}", line)
    return (low, high)


def _str(ctx: Ctx, key: str, value: Any, line: int, extra: dict[str, Any]) -> str:
    if not isinstance(value, str) or not value.strip():
        raise ctx.fail(f"'{key}' must be a non-empty text, got {_type_name(value)}", line)
    choices: tuple[str, ...] = extra.get("choices", ())
    if choices and value not in choices:
        raise ctx.fail(
            f"'{key}' must be one of {', '.join(choices)}; got '{value}'{did_you_mean(value, choices)}", line
        )
    return value


def _str_list(ctx: Ctx, key: str, value: Any, line: int, extra: dict[str, Any]) -> list[str]:
    if not isinstance(value, LineList):
        raise ctx.fail(f"'{key}' must be a list of names, got {_type_name(value)}", line)
    return [_str(ctx, key, item, value.line_of(i), extra) for i, item in enumerate(value)]


def _path(ctx: Ctx, key: str, value: Any, line: int, extra: dict[str, Any]) -> FileRef:
    """A file relative to the scene file's folder, which must exist (so ``check`` reports it in file order)."""
    text = _str(ctx, key, value, line, {})
    try:
        path = (ctx.folder / text).resolve()
        found = path.is_file()
    except (OSError, ValueError) as exc:  # too long, a NUL byte
        raise ctx.fail(f"'{key}' path '{text[:80]}' cannot be used: {exc}", line) from None
    if not found:
        problem = "is a folder, not a file" if path.is_dir() else "not found"
        raise ctx.fail(f"'{key}' file '{text}' {problem} (looked for {path}; paths are relative to the scene "
                       "file's folder)", line)
    suffixes: tuple[str, ...] = extra.get("suffixes", ())
    if suffixes and path.suffix.lower() not in suffixes:
        raise ctx.fail(f"'{key}' must be a {', '.join(suffixes)} file, got '{text}'", line)
    st = path.stat()
    return FileRef(path, text, line, (st.st_mtime_ns, st.st_size))


def _bool(ctx: Ctx, key: str, value: Any, line: int, extra: dict[str, Any]) -> bool:
    if not isinstance(value, bool):
        raise ctx.fail(f"'{key}' must be true or false, got {_type_name(value)}", line)
    return value


def _mapping(ctx: Ctx, key: str, value: Any, line: int, extra: dict[str, Any]) -> Any:
    """A mapping; with ``extra["fields"]`` its keys are checked as well and the checked dict is returned."""
    if not isinstance(value, LineDict):
        raise ctx.fail(f"'{key}' must be a mapping, got {_type_name(value)}", line)
    if "fields" in extra:
        return check_mapping(ctx, value, extra["fields"], f"'{key}'")
    return value


def _list(ctx: Ctx, key: str, value: Any, line: int, extra: dict[str, Any]) -> LineList:
    if not isinstance(value, LineList):
        raise ctx.fail(f"'{key}' must be a list, got {_type_name(value)}", line)
    return value


def _scalar(ctx: Ctx, key: str, value: Any, line: int, extra: dict[str, Any]) -> float | str:
    """A number, or the name of a numeric landmark (resolved by the kernel, which has the landmarks)."""
    if isinstance(value, str):
        return _str(ctx, key, value, line, {})
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ctx.fail(f"'{key}' must be a number or a landmark name, got {_type_name(value)}", line)
    return _number(ctx, key, value, line, extra)


def _sources(ctx: Ctx, key: str, value: Any, line: int, extra: dict[str, Any]) -> Any:
    """A file path, an inline mapping, or a list of those (merged in order by whoever reads them)."""
    items = value if isinstance(value, LineList) else [value]
    for i, item in enumerate(items):
        where = value.line_of(i) if isinstance(value, LineList) else line
        if isinstance(item, str):
            _str(ctx, key, item, where, {})
        elif not isinstance(item, LineDict):
            raise ctx.fail(f"'{key}' must be a file path, a mapping, or a list of those; got {_type_name(item)}",
                           where)
    return value


def _feather(ctx: Ctx, key: str, value: Any, line: int, extra: dict[str, Any]) -> float | str:
    """A number (checked against ``extra``) or 'auto'."""
    if value == "auto":
        return "auto"
    if isinstance(value, str):
        raise ctx.fail(f"'{key}' must be a number or 'auto', got '{value}'", line)
    return _number(ctx, key, value, line, extra)


Checker = Callable[[Ctx, str, Any, int, dict[str, Any]], Any]

CHECKERS: dict[str, Checker] = {
    "float": lambda c, k, v, ln, x: _number(c, k, v, ln, x),
    "int": lambda c, k, v, ln, x: _number(c, k, v, ln, x, integer=True),
    "vec3": lambda c, k, v, ln, x: _vec3(c, k, v, ln),
    "pair": _pair,
    "point": _point,
    "points": _points,
    "range": _range,
    "str": _str,
    "str_list": _str_list,
    "bool": _bool,
    "path": _path,
    "feather": _feather,
    "mapping": _mapping,
    "list": _list,
    "scalar": _scalar,
    "sources": _sources,
}

POINT_FIELDS = {
    "at": Field("str", "landmark name", required=True),
    "offset": Field("vec3", "offset added to the landmark, in mesh units", default=(0.0, 0.0, 0.0)),
}


def check_mapping(ctx: Ctx, node: Any, fields: dict[str, Field], what: str,
                  partial: dict[str, Any] | None = None) -> dict[str, Any]:
    """Validate ``node`` against ``fields``; return a plain dict with defaults filled in.

    Every bad key of the mapping is reported at once, in file order (a ``SceneErrors`` when more than one).
    ``partial``, when given, receives the values that did pass (a bad key's value is None), so a caller can
    go on checking the rest after the error.
    """
    if not isinstance(node, LineDict):
        line = getattr(node, "line", 1) or 1
        raise ctx.fail(f"{what} must be a mapping, got {_type_name(node)}", line)
    errors: list[SceneError] = []
    for key in node:
        if key not in fields:
            errors.append(ctx.fail(
                f"unknown key '{key}' in {what}{did_you_mean(key, fields)}; allowed: {', '.join(fields)}",
                node.line_of(key),
            ))
    out: dict[str, Any] = {}
    for key, spec in fields.items():
        if key not in node:
            if spec.required:
                errors.append(ctx.fail(f"{what} is missing the required key '{key}' ({spec.doc})", node.line))
            out[key] = spec.default
            continue
        try:
            out[key] = CHECKERS[spec.kind](ctx, key, node[key], node.line_of(key), spec.extra)
        except SceneErrors as exc:
            errors.extend(exc.errors)
            out[key] = None
        except SceneError as exc:
            errors.append(exc)
            out[key] = None
    if partial is not None:
        partial.update(out)
    if errors:
        raise SceneErrors.of(errors, ctx.file)
    out["__line__"] = node.line
    out["__lines__"] = dict(node.key_lines)
    return out
