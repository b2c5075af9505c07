"""mimika's engine, in layers that import only downward (docs/architecture.md, enforced by tests/test_style.py):
core < geometry < deform < face < scene < ecs < gl, export. Nothing here knows about the editor (``game``).
"""
