"""Getting a GL 3.3 core context: a visible window (GLX) or pyglet's headless EGL pbuffer.

pyglet picks its platform layer when ``pyglet.gl`` is first imported, so callers decide the mode with
``use_headless`` before importing anything else from ``engine.gl``.
"""

from __future__ import annotations

import importlib
import os

import pyglet

from engine.core.errors import GLUnavailableError

GLX_PACKAGES = "xvfb xauth libgl1 libglx-mesa0 libgl1-mesa-dri"
EGL_PACKAGES = "libegl1 libegl-mesa0 libgl1-mesa-dri libgl1"


def use_headless(headless: bool) -> None:
    pyglet.options["headless"] = headless
    pyglet.options["shadow_window"] = False


def _config(samples: int):
    from pyglet import gl

    extra = {"sample_buffers": 1, "samples": samples} if samples > 1 else {}
    return gl.Config(major_version=3, minor_version=3, forward_compatible=True, double_buffer=True,
                     depth_size=24, red_size=8, green_size=8, blue_size=8, alpha_size=8, **extra)


def create_window(width: int, height: int, *, visible: bool = True, caption: str = "mimika",
                  resizable: bool = True, samples: int = 4):
    """A window with a GL 3.3 core context; falls back to no multisampling; clear errors otherwise."""
    headless = bool(pyglet.options["headless"])
    try:
        window_module = importlib.import_module("pyglet.window")
    except Exception as exc:  # pyglet raises plain exceptions when no display library can be loaded
        raise _unavailable(headless, exc) from None
    last: Exception | None = None
    for tries in ([samples, 0] if samples > 1 else [0]):
        try:
            return window_module.Window(width, height, caption=caption, resizable=resizable and not headless,
                                        visible=visible and not headless, config=_config(tries))
        except window_module.NoSuchConfigException as exc:
            last = exc
        except window_module.NoSuchDisplayException as exc:
            raise _unavailable(headless, exc) from None
        except Exception as exc:  # EGL/GLX loader failures surface as assorted exception types
            last = exc
    raise _unavailable(headless, last)


def _unavailable(headless: bool, exc: Exception | None) -> GLUnavailableError:
    if headless:
        return GLUnavailableError(
            f"no headless OpenGL 3.3 (EGL) context could be created ({exc}). "
            f"On Debian/Ubuntu install: sudo apt-get install {EGL_PACKAGES}"
        )
    if not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY"):
        return GLUnavailableError(
            "no display to open a window on (DISPLAY is not set). Run on a desktop, or on a virtual screen: "
            f"sudo apt-get install {GLX_PACKAGES} && xvfb-run -a -s '-screen 0 1280x720x24' mimika"
        )
    return GLUnavailableError(
        f"no OpenGL 3.3 context on display {os.environ.get('DISPLAY')} ({exc}). "
        f"On Debian/Ubuntu install: sudo apt-get install {GLX_PACKAGES}; use a 24-bit screen under Xvfb"
    )


def renderer_info() -> tuple[str, str]:
    from pyglet.gl import gl_info

    return gl_info.get_renderer(), gl_info.get_version_string()
