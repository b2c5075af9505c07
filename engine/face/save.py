"""Saving a face as a named expression into a user's YAML file: atomic, and the rest of the file — other entries,
comments, formatting — stays as it was (the text is edited, not re-dumped)."""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path

from engine.core.errors import SceneError, UsageError
from engine.core.yamlio import LineDict, atomic_write_bytes, parse_yaml
from engine.face.facs import NAME_RE


def _block(name: str, values: Mapping[str, float], indent: str) -> list[str]:
    def key(text: str) -> str:
        return text if NAME_RE.match(text) else json.dumps(text)

    lines = [f"{indent}{key(name)}:" + ("" if values else " {}")]
    lines += [f"{indent}  {key(k)}: {round(float(v), 4):g}" for k, v in values.items()]
    return lines


def trim_end(lines: list[str], start: int, end: int) -> int:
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
        end = trim_end(lines, start + 1, min(siblings) if siblings else sec_end)
        lines[start:end] = block
    else:
        end = trim_end(lines, sec_start, sec_end)
        lines[end:end] = block
    new_text = "\n".join(lines) + "\n"
    check = parse_yaml(new_text, path)  # never write a file we could not read back
    saved = check.get("expressions", check) if isinstance(check, LineDict) else None
    if not isinstance(saved, LineDict) or name not in saved:
        raise SceneError(f"could not add expression '{name}' to this file's layout; edit it by hand", path)
    atomic_write_bytes(path, new_text.encode("utf-8"))
