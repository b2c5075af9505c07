"""Shared fixtures. Tests render with real OpenGL through pyglet's headless EGL mode (Mesa llvmpipe)."""

from __future__ import annotations

from pathlib import Path

import pytest

from engine.gl.context import use_headless

use_headless(True)  # before any pyglet.gl import: pyglet picks EGL vs GLX on first import

ROOT = Path(__file__).resolve().parents[1]
SHARED = ROOT.parent / "shared" / "data"
SCENES = Path(__file__).resolve().parent / "scenes"
DEFAULT_SCENE = ROOT / "data" / "default.yaml"


_WINDOWS: list = []


@pytest.fixture(scope="session")
def gl_window():
    """One hidden headless context for the whole session."""
    from engine.gl.context import create_window

    window = create_window(16, 16, visible=False, samples=0)
    _WINDOWS.append(window)
    yield window
    _WINDOWS.clear()
    window.close()


@pytest.fixture(autouse=True)
def _session_context_current():
    """A test that made and closed a window of its own may leave no context current: restore the session's."""
    if _WINDOWS:
        _WINDOWS[0].switch_to()
    yield


def needs_shared(path: Path) -> None:
    if not path.exists():
        pytest.fail(f"{path} is missing: tests expect ../shared beside the repository")
