"""Declarative checks for YAML mappings: unknown keys, types, ranges — each error with file:line."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from engine.core.errors import SceneError, did_you_mean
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
class Field:
    """One key of a mapping. ``kind`` is a name from ``CHECKERS``; ``extra`` passes options to the checker."""

    kind: str
    doc: str
    required: bool = False
    default: Any = None
    extra: dict[str, Any] = field(default_factory=dict)


class Ctx:
    """Where we are: the file, for messages."""

    def __init__(self, file: str) -> None:
        self.file = file

    def fail(self, message: str, line: int) -> SceneError:
        return SceneError(message, self.file, line)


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
        raise ctx.fail(f"'{key}' must be between {low} and {high}, got {value}", line)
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


def _bool(ctx: Ctx, key: str, value: Any, line: int, extra: dict[str, Any]) -> bool:
    if not isinstance(value, bool):
        raise ctx.fail(f"'{key}' must be true or false, got {_type_name(value)}", line)
    return value


def _mapping(ctx: Ctx, key: str, value: Any, line: int, extra: dict[str, Any]) -> LineDict:
    if not isinstance(value, LineDict):
        raise ctx.fail(f"'{key}' must be a mapping, got {_type_name(value)}", line)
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
    "mapping": _mapping,
    "list": _list,
    "scalar": _scalar,
    "sources": _sources,
}

POINT_FIELDS = {
    "at": Field("str", "landmark name", required=True),
    "offset": Field("vec3", "offset added to the landmark, in mesh units", default=(0.0, 0.0, 0.0)),
}


def check_mapping(ctx: Ctx, node: Any, fields: dict[str, Field], what: str) -> dict[str, Any]:
    """Validate ``node`` against ``fields``; return a plain dict with defaults filled in."""
    if not isinstance(node, LineDict):
        line = getattr(node, "line", 1) or 1
        raise ctx.fail(f"{what} must be a mapping, got {_type_name(node)}", line)
    for key in node:
        if key not in fields:
            raise ctx.fail(
                f"unknown key '{key}' in {what}{did_you_mean(key, fields)}; allowed: {', '.join(fields)}",
                node.line_of(key),
            )
    out: dict[str, Any] = {}
    for key, spec in fields.items():
        if key not in node:
            if spec.required:
                raise ctx.fail(f"{what} is missing the required key '{key}' ({spec.doc})", node.line)
            out[key] = spec.default
            continue
        out[key] = CHECKERS[spec.kind](ctx, key, node[key], node.line_of(key), spec.extra)
    out["__line__"] = node.line
    out["__lines__"] = dict(node.key_lines)
    return out
