"""The code base stays ruff clean, and its structure stays what docs/architecture.md shows: engine layers that
import only downward, no import cycles anywhere, pyglet only behind engine/gl."""

from __future__ import annotations

import ast
import re
import subprocess
import sys
from pathlib import Path

from tests.conftest import ROOT

# engine subpackages, lowest first; a module may import its own layer and the ones below, never above.
LAYERS: tuple[tuple[str, ...], ...] = (("core",), ("geometry",), ("deform",), ("face",), ("scene",), ("ecs",),
                                       ("gl", "export"))
RANK = {name: rank for rank, names in enumerate(LAYERS) for name in names}


def test_ruff_clean():
    result = subprocess.run([sys.executable, "-m", "ruff", "check", "engine", "game", "tests", "benchmarks"],
                            cwd=ROOT, capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr


def modules() -> dict[str, Path]:
    """Dotted name → file of every module and package in engine/ and game/."""
    out = {}
    for top in ("engine", "game"):
        for path in (ROOT / top).rglob("*.py"):
            parts = list(path.relative_to(ROOT).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts.pop()
            out[".".join(parts)] = path
    return out


def imports_of(name: str, path: Path, known: dict[str, Path]) -> set[str]:
    """Project modules ``name`` imports anywhere in its file (function-level imports count: a cycle through a
    lazy import is still a cycle)."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:  # `from . import x` in package a.b: level 1 is a.b itself, level 2 is a
                parts = package.split(".")[: len(package.split(".")) - (node.level - 1)]
                base = ".".join([*parts, base] if base else parts)
            targets = [f"{base}.{alias.name}" if f"{base}.{alias.name}" in known else base for alias in node.names]
        else:
            continue
        for target in targets:
            while target and target not in known:  # `import engine.gl.context` names a module; `a.b.attr` its module
                target = target.rpartition(".")[0]
            if target and target != name:
                found.add(target)
    return found


def graph() -> dict[str, set[str]]:
    known = modules()
    return {name: imports_of(name, path, known) for name, path in known.items()}


def find_cycle(edges: dict[str, set[str]]) -> list[str]:
    """One import cycle as a path that returns to its start, or [] (iterative DFS, three colours)."""
    state: dict[str, int] = {}
    for root in sorted(edges):
        if state.get(root):
            continue
        stack: list[tuple[str, list[str]]] = [(root, sorted(edges[root]))]
        path = [root]
        state[root] = 1
        while stack:
            node, todo = stack[-1]
            if not todo:
                stack.pop()
                path.pop()
                state[node] = 2
                continue
            nxt = todo.pop()
            if state.get(nxt) == 1:
                return path[path.index(nxt):] + [nxt]
            if not state.get(nxt):
                state[nxt] = 1
                path.append(nxt)
                stack.append((nxt, sorted(edges.get(nxt, ()))))
    return []


def test_no_import_cycles():
    cycle = find_cycle(graph())
    assert cycle == [], "import cycle: " + " -> ".join(cycle)


def test_the_cycle_finder_finds_cycles():
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert find_cycle({"a": {"b", "c"}, "b": {"c"}, "c": set()}) == []


def layer(name: str) -> str | None:
    parts = name.split(".")
    return parts[1] if parts[0] == "engine" and len(parts) > 1 else None


def test_every_engine_subpackage_has_a_layer():
    subpackages = {p.name for p in (ROOT / "engine").iterdir() if (p / "__init__.py").is_file()}
    assert subpackages == set(RANK), "add new engine subpackages to LAYERS (and docs/architecture.md)"
    loose = [p.name for p in (ROOT / "engine").glob("*.py") if p.name != "__init__.py"]
    assert loose == [], "engine modules live in a layer subpackage"


def test_engine_layers_import_only_downward():
    offenders = []
    for name, targets in graph().items():
        if not name.startswith("engine."):
            continue
        for target in targets:
            if target.startswith("game"):
                offenders.append(f"{name} imports {target} (the engine never imports the editor)")
                continue
            mine, theirs = layer(name), layer(target)
            if mine is None or theirs is None or mine == theirs:
                continue
            if RANK[theirs] >= RANK[mine]:
                offenders.append(f"{name} ({mine}) imports {target} ({theirs})")
    assert offenders == []


def test_pyglet_stays_behind_engine_gl():
    offenders = []
    for name, path in modules().items():
        if layer(name) == "gl":
            continue
        if re.search(r"^\s*(import pyglet|from pyglet)", path.read_text(encoding="utf-8"), flags=re.M):
            offenders.append(name)
    assert offenders == []


def test_package_inits_hold_no_code():
    """A package's __init__ is its one-line description; code in it runs on every import of the package and
    hides import cycles."""
    offenders = []
    for name, path in modules().items():
        if path.name != "__init__.py" or name in ("game", "game.head"):
            continue
        body = ast.parse(path.read_text(encoding="utf-8")).body
        if not body or not isinstance(body[0], ast.Expr) or len(body) > 1:
            offenders.append(name)
    assert offenders == []


def test_sections_are_named_only_by_the_registry():
    """Zones and muscles are one deformer model: no code decides by the section's name."""
    pattern = re.compile(r"""==\s*["'](zones|muscles)["']|["'](zones|muscles)["']\s*==""")
    offenders = [str(p.relative_to(ROOT)) for top in ("engine", "game") for p in (ROOT / top).rglob("*.py")
                 if pattern.search(p.read_text(encoding="utf-8"))]
    assert offenders == []
