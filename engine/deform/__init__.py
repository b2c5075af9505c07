"""Deformers: the Basis every kind reduces to, the kind registry, shared zone and Waters kernels, the built-in
kinds (``kinds/``), and the influence packing with its numpy evaluation (the shader's twin)."""
