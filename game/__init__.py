"""mimika's expression editor: the face-specific layer (key map, HUD, CLI, default scene) over ``engine``."""

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_SCENE = ROOT / "data" / "default.yaml"
