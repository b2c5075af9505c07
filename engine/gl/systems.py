"""The built-in GL systems: deformation (uploads) and rendering."""

from __future__ import annotations

import esper
import numpy as np

from engine.components import DeformState, DeformZone, Muscle, RenderSettings, SceneState, Viewport
from engine.deformers import zone_polygon
from engine.ecs import App, System
from engine.evaluate import rotation_uniforms
from engine.gl.renderer import Renderer
from engine.systems import contraction_vector
from engine.world import camera


class DeformationSystem(System):
    """Uploads per-vertex influence when selection changed; every frame sends only contractions/rotations."""

    name = "deformation"
    after = ("selection",)

    def __init__(self, renderer: Renderer) -> None:
        self.renderer = renderer
        self.uploaded = -1
        self.highlighted: tuple[int, str | None] = (-1, None)

    def update(self, app: App, dt: float) -> None:
        state = app.get(DeformState)
        if state.influence is None:
            return
        if state.version != self.uploaded:
            self.renderer.gpu.upload_influence(state.influence)
            self._update_overlays(app)
            self.uploaded = state.version
        highlight = app.get(RenderSettings).highlight
        if self.highlighted != (state.version, highlight):
            self.highlighted = (state.version, highlight)
            self.renderer.set_highlight(selected_positions(highlight))
        state.contractions = contraction_vector()
        mats, pivots = rotation_uniforms(state.influence, state.contractions)
        self.renderer.set_deformation(state.contractions, mats, pivots)

    def _update_overlays(self, app: App) -> None:
        ctx = app.get(SceneState).context
        polys = [zone_polygon(z.spec.params, ctx, z.spec.type)
                 for _, z in sorted(esper.get_component(DeformZone), key=lambda e: e[1].slot)]
        self.renderer.set_overlays(polys)


def selected_positions(name: str | None) -> np.ndarray:
    for kind in (DeformZone, Muscle):
        for _, comp in esper.get_component(kind):
            if comp.spec.name == name and comp.basis is not None:
                return comp.basis.index
    return np.zeros(0, dtype=np.int64)


class RenderSystem(System):
    """Draws into whatever framebuffer is bound, at the Viewport size."""

    name = "render"
    after = ("deformation",)

    def __init__(self, renderer: Renderer) -> None:
        self.renderer = renderer

    def update(self, app: App, dt: float) -> None:
        vp = app.get(Viewport)
        settings = app.get(RenderSettings)
        cam = camera()
        self.renderer.draw(cam.view(), cam.projection(vp.width / max(vp.height, 1)), settings.mode,
                           settings.show_zones, settings.background, settings.show_selection)


def add_gl_systems(app: App) -> Renderer:
    """Create the renderer for the app's scene and add the GL systems; needs a current GL context."""
    scene = app.get(SceneState).scene
    known = len(scene.warnings)
    renderer = Renderer(scene.mesh, scene.warnings, double_sided=scene.spec.double_sided)
    for warning in scene.warnings[known:]:  # textures that exist but cannot be read: say so, on stderr and HUD
        app.report(f"warning: {warning}")
    app.add_system(DeformationSystem(renderer))
    app.add_system(RenderSystem(renderer))
    return renderer
