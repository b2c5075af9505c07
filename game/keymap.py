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
    "L": "show/hide the vertices of the zone being edited (last key used or last reloaded)",
    "HOME": "reset the camera",
    "PERIOD": "frame the zone or muscle in use (the last one keyed or edited)",
    "1-9": "apply the scene's expression presets in order (0: neutral)",
    "-/=": "lower / raise the preset intensity",
    "F5": "save the current face as a named expression (expressions.yaml)",
}


KEY_GROUPS = {"1-9": [str(d) for d in range(10)], "-/=": ["MINUS", "EQUAL"]}  # HUD labels -> key names


def reserved() -> dict[str, str]:
    """Key -> what uses it, in the form scene validation reports clashes with."""
    out: dict[str, str] = {}
    for label, action in BUILTIN_KEYS.items():
        for key in KEY_GROUPS.get(label, [label]):
            out[key] = f"the editor ({action})"
    return out
