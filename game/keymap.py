"""The editor's built-in keys (thesis table B.1 plus a few). Scene key bindings may not reuse these."""

from __future__ import annotations

BUILTIN_KEYS: dict[str, str] = {
    "X": "reset to the neutral face",
    "P": "screenshot (JPG into screenshots/)",
    "C": "wireframe mode",
    "V": "textured mode",
    "B": "clay mode (lit, untextured)",
    "N": "show zones",
    "M": "hide zones",
    "H": "show/hide this help",
    "HOME": "reset the camera",
}


def reserved() -> dict[str, str]:
    """Key -> what uses it, in the form scene validation reports clashes with."""
    return {key: f"the editor ({action})" for key, action in BUILTIN_KEYS.items()}
