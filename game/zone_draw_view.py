"""Zone drawing in the window: game.zone_draw's state, the clicks and keys that drive it, and what it shows
(engine.gl.window.Sketch: the outline, its corners and the vertices it selects), plus picking a zone by
clicking its outline."""

from __future__ import annotations

from typing import Any

import numpy as np

from engine.core.errors import MimikaError
from engine.deform.evaluate import evaluate_positions
from engine.deform.registry import ZONES
from engine.ecs.app import App
from engine.ecs.components import DeformState, RenderSettings, SceneState
from engine.ecs.world import camera, deformers
from game.zone_draw import ZoneDrawing, outline_distance, project, shape_for

OUTLINE_PICK = 6.0  # pixels: a click this close to a zone's outline selects the zone


class ZoneTool:
    def __init__(self, app: App) -> None:
        from engine.gl.window import Sketch

        self.app = app
        self.drawing = ZoneDrawing()
        self.sketch = Sketch()
        self._shown: tuple = ()

    @property
    def active(self) -> bool:
        return self.drawing.active

    def _scene(self) -> Any:
        return self.app.get(SceneState)

    def key(self, name: str) -> bool:
        """Z starts; while drawing, Enter saves, Esc cancels, Backspace removes the last corner."""
        state = self._scene()
        if not self.drawing.active:
            if name != "Z":
                return False
            self.drawing.start()
            self.app.report("drawing a zone: left-click corners on the face, Enter saves, Esc cancels")
            return True
        if name in ("RETURN", "ENTER"):
            self._finish()
        elif name == "ESCAPE":
            self.drawing.cancel()
            self.app.report("zone drawing cancelled")
        elif name == "BACKSPACE":
            self.drawing.undo(state.context, state.scene.mesh.triangles)
        else:
            return False
        return True

    def _finish(self) -> None:
        spec = self._scene().scene.spec
        items = deformers()
        used = [k for d in items for k in (d.spec.increase, d.spec.decrease)]
        used += [k for system in self.app.systems for k in getattr(system, "keys", {})]  # plugins' keys too
        corners = len(self.drawing.corners)
        try:
            name = self.drawing.finish(spec.path, [d.spec.name for d in items], used)
        except (MimikaError, OSError) as exc:
            self.app.report(f"zone not saved: {exc}")
            return
        self.app.report(f"added {shape_for(corners)} zone '{name}' to {spec.path.name}")

    def click(self, x: float, y: float, width: int, height: int) -> bool:
        """A left click: a corner while drawing (True), else selects the zone whose outline is under it."""
        if not self.drawing.active:
            return False
        state = self._scene()
        mesh = state.scene.mesh
        deform = self.app.get(DeformState)
        positions = (evaluate_positions(mesh.rest, deform.influence, deform.contractions)
                     if deform.influence is not None and len(deform.contractions) else mesh.rest)
        if not self.drawing.click(x, y, width, height, camera(), positions, state.context, mesh.triangles):
            self.app.report("no surface under the mouse: click on the face")
        elif self.drawing.selection is not None:
            self.app.report(f"{len(self.drawing.corners)} corners ({shape_for(len(self.drawing.corners))}): "
                            f"{len(self.drawing.selection.index)} vertices")
        return True

    def zone_at(self, x: float, y: float, width: int, height: int) -> str | None:
        """The zone whose drawn outline passes within OUTLINE_PICK pixels of (x, y), when zones are shown."""
        if not self.app.get(RenderSettings).show_zones:
            return None
        ctx = self._scene().context
        best, name = OUTLINE_PICK, None
        for d in deformers():
            outline = d.spec.kind.outline
            if d.spec.kind.section is not ZONES or outline is None:
                continue
            try:
                polygon = project(np.asarray(outline(d.spec.params, ctx), dtype=np.float64), camera(), width, height)
            except Exception:  # a plugin outline that fails has no overlay either (engine.gl.systems)
                continue
            distance = outline_distance((x, y), polygon)
            if distance < best:
                best, name = distance, d.spec.name
        return name

    def draw(self, width: int, height: int) -> None:
        if not self.drawing.active:
            return
        cam = camera()
        mesh = self._scene().scene.mesh
        key = (len(self.drawing.corners), id(self.drawing.selection), cam.yaw, cam.pitch, cam.distance,
               tuple(cam.target), width, height)
        if key != self._shown:  # re-projected only when the corners or the view changed
            self._shown = key
            corners = project(np.stack(self.drawing.corners), cam, width, height) if self.drawing.corners else None
            selection = self.drawing.selection
            points = (project(mesh.rest[selection.index], cam, width, height) if selection is not None else None)
            self.sketch.update([tuple(p) for p in corners] if corners is not None else [], points)
        self.sketch.draw()
