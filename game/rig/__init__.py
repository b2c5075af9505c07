"""``mimika rig``: any head OBJ rigged automatically — axes, units and landmarks found on the mesh, then the
standard zones, muscles, FACS library and expressions written as a scene beside it."""
