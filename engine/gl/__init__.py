"""OpenGL glue (pyglet). Import only after choosing headless or windowed mode: see ``engine.gl.context``."""
