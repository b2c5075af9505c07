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
  roll: [-8, 8]         # degrees the camera turns about its viewing axis

# The shader's lights are fixed in view space, so yaw/pitch/roll already move them over the face; these vary the
# camera's exposure and white balance, the colour of the light on the head, and the backdrop's grey level.
lighting:
  exposure: [0.8, 1.2]
  white_balance: 0.08       # ± per-channel gain
  colour_temperature: [3800, 8000]  # kelvin of the light on the head (6500: neutral)
  background: [0.05, 0.45]  # grey level

# What is behind the head: flat by default; these are the chances of the other kinds.
backdrop:
  gradient: 0.4   # a vertical gradient between two backdrop colours
  images: 0.5     # a crop of a photo from --backgrounds FOLDER (ignored without one)
  tint: 0.25      # ± per-channel colour of flat and gradient backdrops

# --identities N draws N heads from the generator's ranges (game/head/params.py, docs/head.md).
identities:
  spread: 0.8         # share of each parameter's range around its default (1: the whole range)
  texture_size: 512   # skin texture side in texels (the bundled head's is 1024; this one halves generation)
  mesh_detail: 0.5    # mesh density (the bundled head's is 1): at 512² half the triangles look the same and
                      # draw in two thirds of the time (docs/benchmarks.md, Datasets); 1 for large close-ups
  surface_detail: 0.5 # the skin between the lips', eyes' and neck's rings at half that again: ≈ 4 ms less an
                      # image at 512², the outlines and the nose's and mouth's dense patches as they are
  skin_tones:         # base skin RGB, light to dark; an identity mixes two neighbours
    - [0.94, 0.78, 0.69]
    - [0.86, 0.66, 0.55]
    - [0.78, 0.56, 0.42]
    - [0.64, 0.44, 0.31]
    - [0.50, 0.33, 0.23]
    - [0.36, 0.23, 0.16]
  eye_colours:        # iris RGB: brown, dark brown, hazel, green, blue, grey
    - [0.36, 0.25, 0.14]
    - [0.20, 0.12, 0.07]
    - [0.42, 0.34, 0.16]
    - [0.26, 0.36, 0.18]
    - [0.26, 0.40, 0.58]
    - [0.40, 0.44, 0.47]
  mottling: [0.0, 0.08]   # blotchy tone variation over the skin

# Segmentation classes of the masks (0 is the background). Rules apply in order, a later one overriding an
# earlier one; a rule takes the vertices of its 'objects' (all when absent; names a head lacks match nothing)
# that lie in all of its regions: 'near' a polyline of head points (landmark or mix of landmarks + offset in
# cm, x the head's left, y up, z front), 'below' the plane of three points, or a 'uv' box / 'uv_disc' of the
# texture. Triangles take the class of their last vertex, so borders follow mesh edges.
classes:
  - {name: skin}
  - name: neck
    objects: [skin]
    below: [{at: jaw_angle_R, offset: [0, -1.0, 0]}, {at: chin, offset: [0, -0.4, -1.0]},
            {at: jaw_angle_L, offset: [0, -1.0, 0]}]
  - name: brows
    objects: [skin]
    near: {through: [{at: brow_R_outer}, {at: brow_R_mid}, {at: brow_R_inner}], radius: 0.45}
  - name: brows
    objects: [skin]
    near: {through: [{at: brow_L_inner}, {at: brow_L_mid}, {at: brow_L_outer}], radius: 0.45}
  - name: upper_lip
    objects: [skin]
    near: {through: [{at: lip_corner_R}, {at: upper_lip_center, offset: [-1.1, 0.05, -0.2]},
                     {at: upper_lip_center}, {at: upper_lip_center, offset: [1.1, 0.05, -0.2]},
                     {at: lip_corner_L}], radius: 0.42}
  - name: lower_lip
    objects: [skin]
    near: {through: [{at: lip_corner_R}, {at: lower_lip_center, offset: [-1.1, 0.05, -0.2]},
                     {at: lower_lip_center}, {at: lower_lip_center, offset: [1.1, 0.05, -0.2]},
                     {at: lip_corner_L}], radius: 0.5}
  - {name: ears, objects: [ear_L, ear_R]}
  - {name: sclera, objects: [eye_L, eye_R]}
  - {name: iris, objects: [eye_L, eye_R], uv_disc: [0.5, 0.5, 0.085]}
  - {name: mouth, objects: [mouth]}
  - {name: teeth, objects: [mouth], uv: [0.5, 0.7, 1.0, 1.0]}  # (its gums, v 0.5-0.7, are the mouth's)
  - {name: tongue, objects: [mouth], uv: [0.5, 0.0, 1.0, 0.5]}
  # what `mimika rig` gives a head without teeth (game/rig/teeth.py), for --heads
  - {name: mouth, objects: [mimika_gums]}
  - {name: teeth, objects: [mimika_teeth]}
  - {name: tongue, objects: [mimika_tongue]}
