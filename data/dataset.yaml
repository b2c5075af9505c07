# What `mimika dataset` samples (docs/datasets.md). Every [low, high] is drawn uniformly. The AUs are those of
# data/facs.yaml; a scene without action units falls back to its own zones and muscles over their ranges.

# Action units that may fire, and their intensity when they do. A bilateral AU may fire on one side only
# (see 'one_sided'); AU names with R/L (AU12R) are allowed here too.
units:
  AU1: [0.2, 1.0]
  AU2: [0.2, 1.0]
  AU4: [0.2, 1.0]
  AU5: [0.2, 1.0]
  AU6: [0.2, 1.0]
  AU7: [0.2, 1.0]
  AU9: [0.2, 1.0]
  AU10: [0.2, 1.0]
  AU12: [0.2, 1.0]
  AU14: [0.2, 1.0]
  AU15: [0.2, 1.0]
  AU17: [0.2, 1.0]
  AU20: [0.2, 1.0]
  AU23: [0.2, 1.0]
  AU25: [0.2, 1.0]
  AU26: [0.2, 1.0]
  AU43: [0.3, 1.0]

active: [1, 4]     # how many units fire in one image
one_sided: 0.15    # chance that a unit with R/L halves fires on one side only

# Units that never fire together: antagonists, or one movement that excludes the other.
exclusions:
  - [AU12, AU15]   # lip corner up vs down
  - [AU1, AU4]     # inner brow up vs brow lowerer pulling it down
  - [AU5, AU43]    # upper lid raised vs eyes closed
  - [AU5, AU7]     # wide open vs tightened lids
  - [AU23, AU25]   # lips pressed tight vs lips apart
  - [AU23, AU26]   # lips tight vs jaw dropped
  - [AU20, AU23]   # lips stretched wide vs tightened

# Some images start from a named expression of the scene (intensity drawn from the range), plus at most
# one extra unit from the list above.
expressions:
  probability: 0.3
  intensity: [0.5, 1.0]

view:
  yaw: [-30, 30]        # degrees added to the scene camera's yaw
  pitch: [-12, 12]      # degrees added to its pitch
  distance: [0.9, 1.15] # factor on its distance

# The shader's lights are fixed in view space, so yaw/pitch already move them over the face; these vary the
# camera's exposure, its white balance and the backdrop.
lighting:
  exposure: [0.8, 1.2]
  white_balance: 0.08       # ± per-channel gain
  background: [0.05, 0.45]  # grey level
