"""The face-rig vocabulary a scene can use: rotation rigs (jaw, eyelids, gaze), FACS action units and
expressions as weight sets over deformers, and key-frame timelines of faces."""
