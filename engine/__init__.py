"""mimika's generic engine: ECS, meshes, scene loading, selection, deformation kernels, GL glue, plugins.

Nothing in this package knows about faces; the face editor lives in ``game``.
"""
