"""The rotation deformer kinds (jaw, eyelid, gaze), one module each; every module here registers itself."""
