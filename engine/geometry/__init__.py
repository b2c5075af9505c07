"""Meshes and views: the OBJ/MTL reader, welded and render meshes with normals, the orbit camera."""
