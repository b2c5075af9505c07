"""Assembling an app from a scene — shared by the editor, the CLI and tests (GL systems come separately)."""

from __future__ import annotations

from engine.ecs.app import App
from engine.ecs.systems import InputSystem, SelectionSystem
from engine.ecs.world import populate
from engine.scene.build import Scene


def make_app(scene: Scene) -> App:
    """An app with the scene's entities and the CPU systems (input, selection)."""
    app = App()
    populate(app, scene)
    app.add_system(InputSystem())
    app.add_system(SelectionSystem())
    return app
