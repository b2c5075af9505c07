"""Appending a drawn zone to the scene file: the text is edited, not re-dumped, so comments and layout stay; the
file is read back before it replaces the old one (atomically)."""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from pathlib import Path

from engine.core.errors import SceneError
from engine.core.yamlio import LineDict, LineList, atomic_write_bytes, parse_yaml
from engine.deform.registry import ZONES
from engine.face.save import trim_end
from game.keymap import DRAWN_ZONE_KEYS

SECTION = ZONES.name  # the YAML list drawn zones go into


def fresh_name(taken: Iterable[str], stem: str = "drawn") -> str:
    names = set(taken)
    return next(f"{stem}_{n}" for n in range(1, len(names) + 2) if f"{stem}_{n}" not in names)


def free_key_pair(used: Iterable[str | None]) -> tuple[str, str] | None:
    """The first pair of DRAWN_ZONE_KEYS neither key of which the scene binds yet."""
    taken = set(used)
    return next(((a, b) for a, b in DRAWN_ZONE_KEYS if a not in taken and b not in taken), None)


def zone_block(name: str, shape: str, corners: Sequence[Sequence[float]], depth_pad: float,
               keys: tuple[str, str] | None, indent: str) -> list[str]:
    points = ", ".join("[" + ", ".join(f"{round(float(c), 4):g}" for c in p) + "]" for p in corners)
    lines = [f"{indent}- name: {name}", f"{indent}  shape: {shape}", f"{indent}  corners: [{points}]"]
    if depth_pad > 0:
        lines.append(f"{indent}  depth_pad: {depth_pad:g}")
    if keys is not None:
        lines.append(f"{indent}  keys: {{increase: {keys[0]}, decrease: {keys[1]}}}")
    return lines


def append_zone(path: Path, name: str, shape: str, corners: Sequence[Sequence[float]], depth_pad: float = 0.0,
                keys: tuple[str, str] | None = None) -> None:
    """Add a zone at the end of the scene's ``zones:`` list (created at the end of the file if missing)."""
    text = path.read_text(encoding="utf-8")
    doc = parse_yaml(text, path)
    if not isinstance(doc, LineDict):
        raise SceneError("a scene file must hold a mapping", path, 1)
    lines = text.splitlines()
    section = doc.get(SECTION)
    if SECTION not in doc:
        lines += ["", f"{SECTION}:"]
        at, indent = len(lines), "  "
    else:
        key_line = doc.line_of(SECTION)
        later = [ln for ln in doc.key_lines.values() if ln > key_line]
        end = min(later) - 1 if later else len(lines)
        if isinstance(section, LineList) and section:
            if section.line == key_line:  # a flow list on the key's line: [..]
                raise SceneError(f"'{SECTION}' is written as a flow list; write it as a block list (one '- name:'"
                                 " per zone) to add drawn zones", path, key_line)
            first = lines[section.line_of(0) - 1]
            indent = re.match(r"^(\s*)-", first).group(1) if re.match(r"^(\s*)-", first) else "  "
        elif section is None or section == []:
            lines[key_line - 1] = f"{SECTION}:"  # "zones: []" or a bare "zones:" becomes a block header
            indent = "  "
        else:
            raise SceneError(f"'{SECTION}' must be a list", path, key_line)
        at = trim_end(lines, key_line, end)
    lines[at:at] = zone_block(name, shape, corners, depth_pad, keys, indent)
    new_text = "\n".join(lines) + "\n"
    check = parse_yaml(new_text, path)  # never write a file we could not read back
    zones = check.get(SECTION) if isinstance(check, LineDict) else None
    if not isinstance(zones, list) or not any(isinstance(z, dict) and z.get("name") == name for z in zones):
        raise SceneError(f"could not add zone '{name}' to this file's layout; add it by hand", path)
    atomic_write_bytes(path, new_text.encode("utf-8"))
