"""Scene files: validate YAML into specs with file:line errors, then build the mesh and every deformer's basis."""
