"""Writing scenes out: binary glTF with morph targets, weight sets and animation; one face as OBJ + MTL."""
