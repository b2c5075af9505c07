"""Key names a scene may bind (pyglet's symbol names), so the scene loader can validate without a display."""

from __future__ import annotations

LETTERS = [chr(c) for c in range(ord("A"), ord("Z") + 1)]
DIGITS = [str(d) for d in range(10)]
FUNCTION = [f"F{n}" for n in range(1, 13)]
NAMED = [
    "SPACE", "TAB", "ENTER", "BACKSPACE", "UP", "DOWN", "LEFT", "RIGHT", "HOME", "END", "PAGEUP", "PAGEDOWN",
    "INSERT", "DELETE", "MINUS", "EQUAL", "BRACKETLEFT", "BRACKETRIGHT", "SEMICOLON", "APOSTROPHE", "COMMA",
    "PERIOD", "SLASH", "BACKSLASH", "GRAVE",
] + [f"NUM_{d}" for d in range(10)]

KEY_NAMES: tuple[str, ...] = tuple(LETTERS + DIGITS + FUNCTION + NAMED)


def canonical(name: str) -> str | None:
    """'q' -> 'Q', 'f1' -> 'F1'; None if it is not a bindable key."""
    upper = name.strip().upper()
    return upper if upper in KEY_NAMES else None


def pyglet_symbol_name(name: str) -> str:
    """Digits are ``_0`` … ``_9`` in ``pyglet.window.key``."""
    return f"_{name}" if name.isdigit() else name
