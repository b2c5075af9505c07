"""The built-in GL systems: deformation (uploads) and rendering."""

from __future__ import annotations

import numpy as np

from engine.core.cache import cache_beside
from engine.deform.evaluate import rotation_uniforms
from engine.ecs.app import App, System
from engine.ecs.components import DeformState, RenderSettings, SceneState, Viewport
from engine.ecs.systems import contraction_vector
from engine.ecs.world import camera, deformers
from engine.gl.program import ProgramCache
from engine.gl.renderer import OCCLUSION, Renderer


class DeformationSystem(System):
    """Uploads per-vertex influence when selection changed; every frame sends only contractions/rotations."""

    name = "deformation"
    after = ("selection",)

    def __init__(self, renderer: Renderer) -> None:
        self.renderer = renderer
        self.uploaded = -1
        self.highlighted: tuple[int, str | None] = (-1, None)
        self.outline_failed: set[str] = set()

    def update(self, app: App, dt: float) -> None:
        state = app.get(DeformState)
        if state.influence is None:
            return
        if state.version != self.uploaded:
            self.renderer.gpu.upload_influence(
                state.influence, np.array([d.spec.wrinkles for d in deformers()], dtype=np.float32))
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
        polys = []
        for d in deformers():
            outline = d.spec.kind.outline
            if outline is None:
                continue
            try:
                poly = np.asarray(outline(d.spec.params, ctx), dtype=np.float64)
                if poly.ndim != 2 or poly.shape[1] != 3 or len(poly) < 3 or not np.all(np.isfinite(poly)):
                    raise ValueError(f"expected an (n >= 3, 3) array of finite points, got shape {poly.shape}")
                polys.append(poly)
            except Exception as exc:  # a plugin shape's outline must not take the editor down: no overlay
                if d.spec.name not in self.outline_failed:
                    self.outline_failed.add(d.spec.name)
                    app.report(f"no overlay for '{d.spec.name}': its {d.spec.kind.section.key} "
                               f"'{d.spec.type}' outline raised {type(exc).__name__}: {exc}")
        self.renderer.set_overlays(polys)


def selected_positions(name: str | None) -> np.ndarray:
    for d in deformers():
        if d.spec.name == name and d.basis is not None:
            return d.basis.index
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
        self.renderer.cast_shadows = settings.shadows
        self.renderer.occlusion = OCCLUSION if settings.occlusion else 0.0
        self.renderer.draw(cam.view(), cam.projection(vp.width / max(vp.height, 1)), settings.mode,
                           settings.show_zones, settings.background, settings.show_selection)


def add_gl_systems(app: App, programs: ProgramCache | None = None) -> Renderer:
    """Create the renderer for the app's scene and add the GL systems; needs a current GL context.
    ``programs``: shared with other renderers of this context (see Renderer)."""
    scene = app.get(SceneState).scene
    known = len(scene.warnings)
    spec = scene.spec
    skin = scene.mesh.positions_of(scene.context.default_objects)  # mesh.select, resolved when the scene was built
    renderer = Renderer(scene.mesh, scene.warnings, double_sided=spec.double_sided,
                        cache=cache_beside(spec.path), wrinkles=spec.wrinkles, programs=programs, receivers=skin)
    for warning in scene.warnings[known:]:  # textures that exist but cannot be read: say so, on stderr and HUD
        app.report(f"warning: {warning}")
    app.add_system(DeformationSystem(renderer))
    app.add_system(RenderSystem(renderer))
    return renderer
