"""Live editing: watch the scene file (and the files it names), re-validate on save, re-select only what
changed, keep the contraction of every zone/muscle that still exists. A broken edit leaves the running scene
untouched and its ``file:line: message`` on display until fixed."""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import esper

from engine.core.errors import MimikaError
from engine.ecs.app import App, System
from engine.ecs.components import Contraction, DeformState, Input, RenderSettings, SceneState, component_for
from engine.ecs.world import add_deformer, deformer_entities
from engine.scene.build import build_deformer
from engine.scene.spec import SceneSpec, load_scene_spec

MESH_KEYS = ("obj_path", "extra_paths", "up", "front", "draw", "select", "double_sided", "follow")


@dataclass
class ReloadStatus:
    error: str | None = None
    reloads: int = 0
    last_changed: list[str] | None = None


def dependencies(spec: SceneSpec) -> list[Path]:
    """The scene file and every file it names whose edits should reload it (landmarks, FACS libraries, the files
    deformers read such as painted weights)."""
    files = [spec.path, *spec.files]
    raw = spec.raw
    if isinstance(raw.get("landmarks"), str):
        files.append(spec.path.parent / raw["landmarks"])
    for key in ("action_units", "expressions"):
        value = raw.get(key)
        for item in value if isinstance(value, list) else [value]:
            if isinstance(item, str):
                files.append(spec.path.parent / item)
    return [f.resolve() for f in files]


def _stamp(files: list[Path]) -> tuple[Any, ...]:
    out = []
    for f in files:
        try:
            st = f.stat()
            out.append((st.st_mtime_ns, st.st_size))
        except OSError:
            out.append(None)
    return tuple(out)


def _public(params: dict[str, Any]) -> dict[str, Any]:
    return {k: v for k, v in params.items() if not k.startswith("__")}


def apply_spec(app: App, spec: SceneSpec) -> list[str]:
    """Bring the world in line with ``spec``; returns the names whose selection was rebuilt.

    All new bases are built before anything changes, so a failing zone leaves the running scene as it was.
    """
    state = app.get(SceneState)
    old = state.scene.spec
    for key in MESH_KEYS:
        if getattr(old, key) != getattr(spec, key):
            raise MimikaError(f"changing 'mesh' ({key}) needs a restart of the editor", spec.path,
                              spec.lines.get("mesh"))
    if spec.camera.target is not None:  # checked as at startup (the running view is kept, not reset)
        spec.camera.target.resolve(spec.landmarks, str(spec.path))
    ctx = state.context
    landmarks_changed = old.landmarks != spec.landmarks
    existing = {comp.spec.name: (entity, comp) for entity, comp in deformer_entities()}

    saved_landmarks = ctx.landmarks
    ctx.landmarks = spec.landmarks
    try:
        rebuilt = {}
        for d in spec.deformers:
            current = existing.get(d.name)
            same = (current is not None and current[1].spec.kind is d.kind
                    and _public(current[1].spec.params) == _public(d.params) and not landmarks_changed)
            if not same:
                rebuilt[d.name] = build_deformer(d, ctx)
    except Exception:
        ctx.landmarks = saved_landmarks
        raise

    wanted = {d.name for d in spec.deformers}
    for name, (entity, _) in existing.items():
        if name not in wanted:
            esper.delete_entity(entity, immediate=True)
    for slot, d in enumerate(spec.deformers):
        current = existing.get(d.name)
        if current is not None and isinstance(current[1], component_for(d)):
            entity, comp = current
            comp.spec, comp.slot = d, slot
            if d.name in rebuilt:
                comp.basis = rebuilt[d.name]
            inp = esper.component_for_entity(entity, Input)
            inp.increase, inp.decrease, inp.rate = d.increase, d.decrease, d.rate
            con = esper.component_for_entity(entity, Contraction)
            con.low, con.high = d.range
            con.set(con.value)
        else:
            if current is not None:  # a zone became a muscle or back: a new entity
                esper.delete_entity(current[0], immediate=True)
            add_deformer(d, slot, rebuilt[d.name])
    state.scene.spec = spec
    state.scene.bases = []  # the live bases are on the components now
    app.get(DeformState).influence = None  # repack at the next selection step
    return sorted(rebuilt)


class SceneWatcher(System):
    """Polls the scene's files' mtimes a few times a second (a stat per file: nothing per frame otherwise)."""

    name = "scene_watch"
    after = ("input",)
    before = ("selection",)

    def __init__(self, reserved_keys: dict[str, str] | None = None, interval: float = 0.25) -> None:
        self.reserved = reserved_keys or {}
        self.interval = interval
        self._next = 0.0
        self._files: list[Path] = []
        self._stamp: tuple[Any, ...] = ()

    def start(self, app: App) -> None:
        app.insert(ReloadStatus())
        self._files = dependencies(app.get(SceneState).scene.spec)
        self._stamp = _stamp(self._files)

    def update(self, app: App, dt: float) -> None:
        now = time.monotonic()
        if now < self._next:
            return
        self._next = now + self.interval
        stamp = _stamp(self._files)
        if stamp == self._stamp:
            return
        self._stamp = stamp
        self.reload(app)

    def reload(self, app: App) -> None:
        status = app.get(ReloadStatus)
        path = app.get(SceneState).scene.spec.path
        try:
            spec = load_scene_spec(path, self.reserved)
            changed = apply_spec(app, spec)
        except MimikaError as exc:
            status.error = str(exc)
            app.report(f"scene not reloaded: {exc}")
            return
        status.error = None
        status.reloads += 1
        status.last_changed = changed
        self._files = dependencies(spec)
        self._stamp = _stamp(self._files)
        settings = app.try_get(RenderSettings)
        if settings is not None and changed:
            settings.highlight = changed[-1]
        app.report(f"scene reloaded: {', '.join(changed) if changed else 'no selection changed'}")
