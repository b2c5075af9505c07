"""The editor's built-in keys (thesis table B.1 plus a few). Scene key bindings may not reuse these.

``BUILTIN_KEYS`` is what scene validation reserves; ``HELP`` is what the HUD prints, built from the same labels
so the help says what is really bound (tests/test_hud.py checks every reserved key is in the help)."""

from __future__ import annotations

BUILTIN_KEYS: dict[str, str] = {
    "X": "reset to the neutral face",
    "P": "screenshot (JPG into screenshots/)",
    "C": "wireframe mode",
    "V": "textured mode",
    "B": "clay mode (lit, untextured)",
    "N": "show zones",
    "M": "hide zones",
    "H": "show/hide this help and the control panel",
    "L": "show/hide the vertices of the zone being edited (last key used or last reloaded)",
    "HOME": "reset the camera",
    "PERIOD": "frame the zone or muscle in use (the last one keyed or edited)",
    "1-9": "apply the scene's expression presets in order (0: neutral)",
    "-/=": "lower / raise the preset intensity",
    "F5": "save the current face as a named expression (expressions.yaml)",
    "TAB": "control panel: select the next control (Shift+Tab: the previous one; Up/Down too)",
    "PGUP/PGDN": "control panel: raise / lower the selected control by 5% of its range (held: on at its rate)",
    "BACKSPACE": "control panel: zero the selected control",
    "/": "control panel: filter (type a name, Enter selects the first match, Esc closes)",
    "Z": "draw a new zone: left clicks add corners on the face, Enter saves it into the scene, Esc cancels",
    "[/]": "scroll the HUD's messages back / forward",
}

# HUD labels -> the key names they stand for
KEY_GROUPS = {
    "1-9": [str(d) for d in range(10)],
    "-/=": ["MINUS", "EQUAL"],
    "TAB": ["TAB", "UP", "DOWN"],
    "PGUP/PGDN": ["PAGEUP", "PAGEDOWN"],
    "/": ["SLASH"],
    "[/]": ["BRACKETLEFT", "BRACKETRIGHT"],
}

# Key pairs (increase, decrease) a drawn zone gets, the first pair the scene does not bind yet.
DRAWN_ZONE_KEYS: list[tuple[str, str]] = [("U", "J"), ("I", "K"), ("O", "SEMICOLON"), ("Y", "G"), ("F6", "F7"),
                                          ("F8", "F9"), ("F10", "F11")]

PRESETS = "{presets}"  # in HELP: the preset keys, counted when the HUD prints them ("1-7 presets")
# What the HUD's help says, a few keys a line (labels as in BUILTIN_KEYS).
HELP: list[list[tuple[str, str]]] = [
    [("X", "reset"), ("P", "screenshot"), ("C/V/B", "wire/textured/clay")],
    [("N/M", "zones on/off"), ("L", "vertices in use"), (".", "frame it")],
    [(PRESETS, "presets"), ("0", "neutral"), ("-/=", "intensity"), ("F5", "save face")],
    [("Tab/Up/Down", "select"), ("PgUp/PgDn", "change"), ("Bksp", "zero")],
    [("/", "filter controls"), ("Z", "draw a zone"), ("[/]", "messages")],
    [("H", "hide help"), ("Home", "camera"), ("Esc", "quit")],
    [("mouse:", "left rotate, right/wheel zoom, middle pan")],
    [("panel:", "click/drag sets, wheel nudges, double-click 0")],
]


def reserved() -> dict[str, str]:
    """Key -> what uses it, in the form scene validation reports clashes with."""
    out: dict[str, str] = {}
    for label, action in BUILTIN_KEYS.items():
        for key in KEY_GROUPS.get(label, [label]):
            out[key] = f"the editor ({action})"
    return out
