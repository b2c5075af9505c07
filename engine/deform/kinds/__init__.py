"""The built-in generic deformer kinds, one module each; every module here registers itself when imported."""
