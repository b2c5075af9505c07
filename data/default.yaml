# mimika's bundled scene: the generated parametric head (data/head, `mimika head` rebuilds it) with the
# thesis' five zones. Every point is a landmark plus an offset in cm, so the zones follow the face when
# data/head/params.yaml changes. See docs/scene-format.md for every key.
mesh:
  obj: head/head.obj
  up: +y
  front: +z
  units: cm
  draw: [skin, eye_L, eye_R, mouth, ear_L, ear_R]
  select: [skin]
  follow: [mouth]  # the sack's rim lies on the lips' inner margin: it moves with them
  materials:
    # the sack, teeth and tongue move with the jaw: their occlusion is not baked; the sack's walls, seen from
    # behind at the corners of a mouth stretched open (fear), are drawn from both sides
    mouth: {occlusion: 0.4, double_sided: true}
landmarks: head/landmarks.yaml
camera:
  distance: 1.45
  target: {at: nasion, offset: [0, -1.5, -8]}

zones:
  # Thesis rectangles: the top edge stays, the brow below it follows up/down (Q/A, W/S, E/D).
  - name: brow_R
    shape: rectangle
    corners:
      - {at: brow_R_outer, offset: [-0.5336, -0.3805, -0.5937]}
      - {at: brow_R_inner, offset: [-0.3527, -1.0617, -1.5266]}
      - {at: brow_R_inner, offset: [-0.3527, 1.5383, 0.9734]}
      - {at: brow_R_outer, offset: [-0.5336, 2.2195, 2.9063]}
    keys: {increase: Q, decrease: A}
    range: [-0.5, 0.5]
    rate: 0.8
  - name: brow_inner
    shape: rectangle
    corners:
      - {at: brow_R_inner, offset: [-0.3527, -1.0617, -1.5266]}
      - {at: brow_L_inner, offset: [0.3527, -1.0617, -1.5266]}
      - {at: brow_L_inner, offset: [0.3527, 1.5383, 0.9734]}
      - {at: brow_R_inner, offset: [-0.3527, 1.5383, 0.9734]}
    keys: {increase: W, decrease: S}
    range: [-0.5, 0.5]
    rate: 0.8
  - name: brow_L
    shape: rectangle
    corners:
      - {at: brow_L_inner, offset: [0.3527, -1.0617, -1.5266]}
      - {at: brow_L_outer, offset: [0.5336, -0.3805, -0.5937]}
      - {at: brow_L_outer, offset: [0.5336, 2.2195, 2.9063]}
      - {at: brow_L_inner, offset: [0.3527, 1.5383, 0.9734]}
    keys: {increase: E, decrease: D}
    range: [-0.5, 0.5]
    rate: 0.8
  # Thesis triangles: the root (first corner) sits toward the mouth; the corner moves away from it (R/F, T/G).
  - name: lip_corner_R
    shape: triangle
    root: 0
    corners:
      - {at: lip_corner_R, offset: [1.703, -0.0976, 2.988]}
      - {at: lip_corner_R, offset: [-1.997, 1.9024, -3.012]}
      - {at: lip_corner_R, offset: [-1.997, -2.0976, -3.012]}
    keys: {increase: R, decrease: F}
    range: [-0.3, 0.3]
    rate: 0.6
  - name: lip_corner_L
    shape: triangle
    root: 0
    corners:
      - {at: lip_corner_L, offset: [-1.703, -0.0976, 2.988]}
      - {at: lip_corner_L, offset: [1.997, 1.9024, -3.012]}
      - {at: lip_corner_L, offset: [1.997, -2.0976, -3.012]}
    keys: {increase: T, decrease: G}
    range: [-0.3, 0.3]
    rate: 0.6

# --- muscles, action units and expressions (issue 4) ---
# Exactly what `mimika rig data/head/head.obj --landmarks data/head/landmarks.yaml` writes for this head: the
# standard rig (game/rig/standard.py, tuned against ICT-FaceKit's artist shapes), placed by the head's own
# landmarks and calibrated to its size as every rigged head is (docs/rigging.md); tests/test_rig.py checks that
# it still is. Change the rig there and paste its output here, not hand-edits: the hand-tuned muscles this
# section held before overshot the artist's brow lowerer, cheek raiser and lid tightener about twice
# (python -m benchmarks.landmark_motion: 14 of 32 action units within the goals, now 23).
action_units: facs.yaml
expressions: facs.yaml
muscles:
  - name: frontalis_inner_R
    type: sheet
    spread: 1.5
    fibres: 4
    attachments: [{at: forehead_center, offset: [-0.62, 4.23, 0.95]}, {at: forehead_center, offset: [-6.51, 3.3, 0.47]}]
    insertions: [{at: brow_R_inner, offset: [-0.38, 0.11, 3.26]}, {at: brow_R_inner, offset: [-3.84, 1.82, 0.85]}]
    angle: 27.79
    falloff_start: 1
    falloff_end: 1.4
    strength: 0.3344
    slide: true
  - name: frontalis_inner_L
    type: sheet
    spread: 1.5
    fibres: 4
    attachments: [{at: forehead_center, offset: [0.62, 4.23, 0.95]}, {at: forehead_center, offset: [6.51, 3.3, 0.47]}]
    insertions: [{at: brow_L_inner, offset: [0.38, 0.11, 3.26]}, {at: brow_L_inner, offset: [3.84, 1.82, 0.85]}]
    angle: 27.79
    falloff_start: 1
    falloff_end: 1.4
    strength: 0.3271
    slide: true
  - name: frontalis_outer_R
    type: sheet
    spread: 1
    fibres: 4
    attachments: [{at: forehead_center, offset: [-3.04, 2.98, -1.61]}, {at: forehead_center, offset: [-7.92, 1.65, -3.6]}]
    insertions: [{at: brow_R_mid, offset: [-0.64, 0.19, 1.32]}, {at: brow_R_outer, offset: [0.77, 0.33, 1.12]}]
    angle: 34.01
    falloff_start: 1
    falloff_end: 1.25
    strength: 0.1692
    slide: true
  - name: frontalis_outer_L
    type: sheet
    spread: 1
    fibres: 4
    attachments: [{at: forehead_center, offset: [3.04, 2.98, -1.61]}, {at: forehead_center, offset: [7.92, 1.65, -3.6]}]
    insertions: [{at: brow_L_mid, offset: [0.64, 0.19, 1.32]}, {at: brow_L_outer, offset: [-0.77, 0.33, 1.12]}]
    angle: 34.01
    falloff_start: 1
    falloff_end: 1.25
    strength: 0.1668
    slide: true
  - name: corrugator_R
    type: linear
    spread: 1.5
    attachment: {at: glabella, offset: [4.32, -6.8, 7.24]}
    insertion: {at: brow_R_mid, offset: [-3.07, 0.51, 7.73]}
    angle: 43.35
    strength: 0.3036
    slide: true
  - name: corrugator_L
    type: linear
    spread: 1.5
    attachment: {at: glabella, offset: [-4.32, -6.8, 7.24]}
    insertion: {at: brow_L_mid, offset: [3.07, 0.51, 7.73]}
    angle: 43.35
    strength: 0.3055
    slide: true
  - name: brow_pads_R
    type: pads
    pads:
      - {center: {at: brow_R_mid, offset: [0.43, 3.29, -1.11]}, radius: 1.5, move: [-0.152, 0.123, -0.155]}
      - {center: {at: brow_R_mid, offset: [-0.1, 2.27, -0.96]}, radius: 1.5, move: [-0.148, 0.146, -0.193]}
      - {center: {at: brow_R_mid, offset: [-1.3, 2.22, -2.12]}, radius: 1.5, move: [-0.133, 0.145, -0.214]}
      - {center: {at: brow_R_mid, offset: [1.37, 2, -0.06]}, radius: 1.5, move: [-0.15, 0.151, -0.154]}
      - {center: {at: brow_R_inner, offset: [0.56, 1.18, -0.24]}, radius: 1.5, move: [-0.067, 0.128, -0.021]}
      - {center: {at: brow_R_mid, offset: [-0.07, 0.21, -0.14]}, radius: 1.5, move: [0.118, -0.014, -0.077]}
      - {center: {at: brow_R_outer, offset: [-0.15, 1.22, -0.69]}, radius: 1.5, move: [0.007, 0.138, -0.002]}
      - {center: {at: brow_R_outer, offset: [0.53, 0.57, 0.74]}, radius: 1.5, move: [0.092, 0.059, -0.022]}
      - {center: {at: brow_R_mid, offset: [0.74, -0.67, 0.45]}, radius: 1.5, move: [0.116, -0.217, 0.121]}
      - {center: {at: brow_R_inner, offset: [-0.45, -0.83, -0.23]}, radius: 1.5, move: [0.101, -0.107, 0.094]}
      - {center: {at: brow_R_mid, offset: [-0.89, -1.22, -0.39]}, radius: 1.5, move: [0.061, -0.161, 0.126]}
      - {center: {at: brow_R_outer, offset: [-0.49, -0.41, -1.11]}, radius: 1.5, move: [0.067, 0.108, 0.131]}
      - {center: {at: brow_R_outer, offset: [-1.24, -0.44, -3.17]}, radius: 1.5, move: [0.068, 0.073, 0.15]}
      - {center: {at: brow_R_mid, offset: [-0.13, -2.17, -0.7]}, radius: 1.5, move: [-0.163, 0.029, -0.099]}
      - {center: {at: brow_R_mid, offset: [1.17, -2.38, -0.39]}, radius: 1.5, move: [-0.058, 0.017, -0.032]}
      - {center: {at: brow_R_outer, offset: [0.82, -2.43, 0.44]}, radius: 1.5, move: [-0.073, 0.025, -0.037]}
  - name: brow_pads_L
    type: pads
    pads:
      - {center: {at: brow_L_mid, offset: [-0.43, 3.29, -1.11]}, radius: 1.5, move: [0.152, 0.123, -0.155]}
      - {center: {at: brow_L_mid, offset: [0.1, 2.27, -0.96]}, radius: 1.5, move: [0.148, 0.146, -0.193]}
      - {center: {at: brow_L_mid, offset: [1.3, 2.22, -2.12]}, radius: 1.5, move: [0.133, 0.145, -0.214]}
      - {center: {at: brow_L_mid, offset: [-1.37, 2, -0.06]}, radius: 1.5, move: [0.15, 0.151, -0.154]}
      - {center: {at: brow_L_inner, offset: [-0.56, 1.18, -0.24]}, radius: 1.5, move: [0.067, 0.128, -0.021]}
      - {center: {at: brow_L_mid, offset: [0.07, 0.21, -0.14]}, radius: 1.5, move: [-0.118, -0.014, -0.077]}
      - {center: {at: brow_L_outer, offset: [0.15, 1.22, -0.69]}, radius: 1.5, move: [-0.007, 0.138, -0.002]}
      - {center: {at: brow_L_outer, offset: [-0.53, 0.57, 0.74]}, radius: 1.5, move: [-0.092, 0.059, -0.022]}
      - {center: {at: brow_L_mid, offset: [-0.74, -0.67, 0.45]}, radius: 1.5, move: [-0.116, -0.217, 0.121]}
      - {center: {at: brow_L_inner, offset: [0.45, -0.83, -0.23]}, radius: 1.5, move: [-0.101, -0.107, 0.094]}
      - {center: {at: brow_L_mid, offset: [0.89, -1.22, -0.39]}, radius: 1.5, move: [-0.061, -0.161, 0.126]}
      - {center: {at: brow_L_outer, offset: [0.49, -0.41, -1.11]}, radius: 1.5, move: [-0.067, 0.108, 0.131]}
      - {center: {at: brow_L_outer, offset: [1.24, -0.44, -3.17]}, radius: 1.5, move: [-0.068, 0.073, 0.15]}
      - {center: {at: brow_L_mid, offset: [0.13, -2.17, -0.7]}, radius: 1.5, move: [0.163, 0.029, -0.099]}
      - {center: {at: brow_L_mid, offset: [-1.17, -2.38, -0.39]}, radius: 1.5, move: [0.058, 0.017, -0.032]}
      - {center: {at: brow_L_outer, offset: [-0.82, -2.43, 0.44]}, radius: 1.5, move: [0.073, 0.025, -0.037]}
  - name: orbicularis_oculi_R
    type: sphincter
    spread: 0.5
    wrinkles: 0.5
    center: {at: eye_R_center, offset: [-2.06, -0.02, -0.05]}
    width: 6.8
    height: 21.25
    depth: 5.05
    inner: 0
    strength: 0.2743
    protrude: 0.2493
    sector: [149.15, 342.73]
    sideways: 0.02
    profile: smooth
  - name: orbicularis_oculi_L
    type: sphincter
    spread: 0.5
    wrinkles: 0.5
    center: {at: eye_L_center, offset: [2.06, -0.02, -0.05]}
    width: 6.8
    height: 21.25
    depth: 5.05
    inner: 0
    strength: 0.2762
    protrude: 0.2511
    sector: [-162.73, 30.85]
    sideways: 0.02
    profile: smooth
  - name: cheek_pads_R
    type: pads
    spread: 1
    pads:
      - {center: {at: lip_corner_R, offset: [-0.79, 1.13, 1.38]}, radius: 3.52, move: [-0.198, 0.144, -0.297]}
      - {center: {at: eye_R_center, offset: [-3.67, -1.67, -8.43]}, radius: 7.01, move: [0.003, -0.096, -0.025]}
      - {center: {at: zygomatic_origin_R, offset: [-2.02, -5.33, -3.21]}, radius: 7, move: [-0.085, -0.062, 0.252]}
  - name: cheek_pads_L
    type: pads
    spread: 1
    pads:
      - {center: {at: lip_corner_L, offset: [0.79, 1.13, 1.38]}, radius: 3.52, move: [0.198, 0.144, -0.297]}
      - {center: {at: eye_L_center, offset: [3.67, -1.67, -8.43]}, radius: 7.01, move: [-0.003, -0.096, -0.025]}
      - {center: {at: zygomatic_origin_L, offset: [2.02, -5.33, -3.21]}, radius: 7, move: [0.085, -0.062, 0.252]}
  - name: levator_nasi_R
    type: linear
    spread: 1.5
    attachment: {at: eye_R_inner, offset: [-0.03, 5.77, 3.26]}
    insertion: {at: nostril_R, offset: [-3.01, 0.65, 1.07]}
    angle: 29.29
    strength: 0.1419
    slide: true
  - name: levator_nasi_L
    type: linear
    spread: 1.5
    attachment: {at: eye_L_inner, offset: [0.03, 5.77, 3.26]}
    insertion: {at: nostril_L, offset: [3.01, 0.65, 1.07]}
    angle: 29.29
    strength: 0.1415
    slide: true
  - name: nose_pads_R
    type: pads
    pads:
      - {center: {at: glabella, offset: [-2.28, -0.33, -0.27]}, radius: 1.5, move: [0.076, -0.364, -0.102]}
      - {center: {at: glabella, offset: [-2.23, 1.37, -0.51]}, radius: 1.5, move: [0.078, -0.341, 0.097]}
      - {center: {at: glabella, offset: [-0.84, -0.81, -0.17]}, radius: 1.5, move: [0.034, -0.29, 0.013]}
      - {center: {at: eye_R_inner, offset: [-1.68, 2.32, 0.89]}, radius: 1.5, move: [0.078, -0.271, 0.024]}
      - {center: {at: eye_R_inner, offset: [0.14, -1.49, 0.92]}, radius: 1.5, move: [-0.012, 0.195, 0.217]}
      - {center: {at: eye_R_inner, offset: [-1.73, -2.23, 0.35]}, radius: 1.5, move: [-0.173, 0.124, 0.201]}
      - {center: {at: nostril_R, offset: [-1.06, 1.56, -0.75]}, radius: 1.5, move: [-0.063, 0.343, 0.33]}
      - {center: {at: nostril_R, offset: [-0.49, -1.45, 0.31]}, radius: 1.5, move: [-0.129, 0.317, -0.084]}
      - {center: {at: nostril_R, offset: [-1.6, -1.7, -0.51]}, radius: 1.5, move: [0.053, 0.176, -0.14]}
      - {center: {at: nostril_R, offset: [1.64, 1.41, -0.92]}, radius: 1.5, move: [0.024, 0.118, 0.074]}
      - {center: {at: nostril_R, offset: [0.3, 0.89, 1.05]}, radius: 1.5, move: [-0.049, -0.135, 0.122]}
      - {center: {at: nostril_R, offset: [1.02, -0.2, 0.66]}, radius: 1.5, move: [0.035, -0.124, -0.012]}
      - {center: {at: nostril_R, offset: [1.07, -2.78, -0.26]}, radius: 1.5, move: [0.039, -0.254, -0.078]}
      - {center: {at: nostril_R, offset: [-0.44, -2.56, -0.76]}, radius: 1.5, move: [0.05, -0.165, -0.052]}
      - {center: {at: nostril_R, offset: [-0.15, -2.83, 0.35]}, radius: 1.1, move: [-0.02, -0.358, -0.014]}
      - {center: {at: nostril_R, offset: [-2.45, -1.27, -1.13]}, radius: 1.5, move: [0.12, -0.242, -0.005]}
  - name: nose_pads_L
    type: pads
    pads:
      - {center: {at: glabella, offset: [2.28, -0.33, -0.27]}, radius: 1.5, move: [-0.076, -0.364, -0.102]}
      - {center: {at: glabella, offset: [2.23, 1.37, -0.51]}, radius: 1.5, move: [-0.078, -0.341, 0.097]}
      - {center: {at: glabella, offset: [0.84, -0.81, -0.17]}, radius: 1.5, move: [-0.034, -0.29, 0.013]}
      - {center: {at: eye_L_inner, offset: [1.68, 2.32, 0.89]}, radius: 1.5, move: [-0.078, -0.271, 0.024]}
      - {center: {at: eye_L_inner, offset: [-0.14, -1.49, 0.92]}, radius: 1.5, move: [0.012, 0.195, 0.217]}
      - {center: {at: eye_L_inner, offset: [1.73, -2.23, 0.35]}, radius: 1.5, move: [0.173, 0.124, 0.201]}
      - {center: {at: nostril_L, offset: [1.06, 1.56, -0.75]}, radius: 1.5, move: [0.063, 0.343, 0.33]}
      - {center: {at: nostril_L, offset: [0.49, -1.45, 0.31]}, radius: 1.5, move: [0.129, 0.317, -0.084]}
      - {center: {at: nostril_L, offset: [1.6, -1.7, -0.51]}, radius: 1.5, move: [-0.053, 0.176, -0.14]}
      - {center: {at: nostril_L, offset: [-1.64, 1.41, -0.92]}, radius: 1.5, move: [-0.024, 0.118, 0.074]}
      - {center: {at: nostril_L, offset: [-0.3, 0.89, 1.05]}, radius: 1.5, move: [0.049, -0.135, 0.122]}
      - {center: {at: nostril_L, offset: [-1.02, -0.2, 0.66]}, radius: 1.5, move: [-0.035, -0.124, -0.012]}
      - {center: {at: nostril_L, offset: [-1.07, -2.78, -0.26]}, radius: 1.5, move: [-0.039, -0.254, -0.078]}
      - {center: {at: nostril_L, offset: [0.44, -2.56, -0.76]}, radius: 1.5, move: [-0.05, -0.165, -0.052]}
      - {center: {at: nostril_L, offset: [0.15, -2.83, 0.35]}, radius: 1.1, move: [0.02, -0.358, -0.014]}
      - {center: {at: nostril_L, offset: [2.45, -1.27, -1.13]}, radius: 1.5, move: [-0.12, -0.242, -0.005]}
  - name: levator_labii_R
    type: linear
    spread: 1
    attachment: {at: eye_R_center, offset: [0, -1.1, 1.3]}
    insertion: {at: upper_lip_center, offset: [-2.01, 0.37, -0.77]}
    angle: 24.5
    falloff_start: 5.3052
    falloff_end: 7.3641
    strength: 0.1614
    slide: true
  - name: levator_labii_L
    type: linear
    spread: 1
    attachment: {at: eye_L_center, offset: [0, -1.1, 1.3]}
    insertion: {at: upper_lip_center, offset: [2.01, 0.37, -0.77]}
    angle: 24.5
    falloff_start: 5.3052
    falloff_end: 7.3641
    strength: 0.1615
    slide: true
  - name: zygomatic_minor_R
    type: linear
    spread: 1
    attachment: {at: cheekbone_R, offset: [0, 0, -0.5]}
    insertion: {at: upper_lip_center, offset: [-1.7, -0.3, -0.5]}
    angle: 25
    strength: 0.1119
    slide: true
  - name: zygomatic_minor_L
    type: linear
    spread: 1
    attachment: {at: cheekbone_L, offset: [0, 0, -0.5]}
    insertion: {at: upper_lip_center, offset: [1.7, -0.3, -0.5]}
    angle: 25
    strength: 0.1111
    slide: true
  - name: zygomatic_major_R
    type: linear
    spread: 0.5
    wrinkles: 0
    attachment: {at: zygomatic_origin_R, offset: [-1.86, 2.19, -3.25]}
    insertion: {at: lip_corner_R, offset: [-0.71, 0.49, -1.39]}
    angle: 23.44
    falloff_start: 8.4384
    falloff_end: 11.4957
    strength: 0.1945
    edge: smooth
  - name: zygomatic_major_L
    type: linear
    spread: 0.5
    wrinkles: 0
    attachment: {at: zygomatic_origin_L, offset: [1.86, 2.19, -3.25]}
    insertion: {at: lip_corner_L, offset: [0.71, 0.49, -1.39]}
    angle: 23.44
    falloff_start: 8.4384
    falloff_end: 11.4957
    strength: 0.1969
    edge: smooth
  - name: lip_lift_R
    type: pads
    spread: 1
    pads:
      - {center: {at: upper_lip_center, offset: [-0.4, -0.42, -0.24]}, radius: 2, move: [0.385, -0.015, 0.017]}
      - {center: {at: lower_lip_center, offset: [-0.4, -1.6, -0.3]}, radius: 3, move: [0.045, 0.45, -0.131]}
      - {center: {at: upper_lip_center, offset: [-0.3, -0.45, 0]}, radius: 1.5, move: [-0.163, 0.3, -0.135]}
  - name: lip_lift_L
    type: pads
    spread: 1
    pads:
      - {center: {at: upper_lip_center, offset: [0.4, -0.42, -0.24]}, radius: 2, move: [-0.385, -0.015, 0.017]}
      - {center: {at: lower_lip_center, offset: [0.4, -1.6, -0.3]}, radius: 3, move: [-0.045, 0.45, -0.131]}
      - {center: {at: upper_lip_center, offset: [0.3, -0.45, 0]}, radius: 1.5, move: [0.163, 0.3, -0.135]}
  - name: smile_pads_R
    type: pads
    wrinkles: 0
    pads:
      - {center: {at: cheek_R, offset: [-0.46, 2.38, -0.35]}, radius: 2.5, move: [-0.217, 0.405, 0.105]}
      - {center: {at: cheek_R, offset: [-2.17, 1.54, -1.71]}, radius: 2.5, move: [-0.265, 0.372, 0.148]}
      - {center: {at: cheek_R, offset: [-1.95, -0.91, -2.31]}, radius: 2.5, move: [-0.493, 0.373, -0.031]}
      - {center: {at: cheek_R, offset: [0.3, 1.03, 0.15]}, radius: 1.8, move: [-0.122, 0.188, 0.089]}
      - {center: {at: cheek_R, offset: [-1.16, 0.44, -0.81]}, radius: 2.5, move: [-0.131, -0.088, 0.348]}
      - {center: {at: cheek_R, offset: [-0.66, -0.66, -0.57]}, radius: 2.5, move: [-0.021, -0.152, 0.261]}
      - {center: {at: nostril_R, offset: [-0.53, 0.7, 0.3]}, radius: 2.5, move: [-0.144, 0.139, -0.07]}
      - {center: {at: lip_corner_R, offset: [0.24, -0.24, 0.15]}, radius: 2.5, move: [0.128, -0.049, -0.071]}
      - {center: {at: lip_corner_R, offset: [-1.61, -1.14, -1.36]}, radius: 2.5, move: [0.138, -0.271, 0.249]}
      - {center: {at: lower_lip_center, offset: [-1.07, 1, -0.51]}, radius: 1.8, move: [-0.039, -0.151, 0.163]}
      - {center: {at: upper_lip_center, offset: [0.18, -0.36, -1.01]}, radius: 2.5, move: [0.045, 0.054, -0.049]}
      - {center: {at: upper_lip_center, offset: [-1.03, -0.13, -0.23]}, radius: 1.2, move: [-0.221, 0.037, -0.116]}
      - {center: {at: nostril_R, offset: [0.08, 0.92, 0.65]}, radius: 1.8, move: [0.057, -0.069, 0.033]}
      - {center: {at: lip_corner_R, offset: [-0.49, 0.83, 0.06]}, radius: 1.2, move: [0.039, 0.127, -0.161]}
      - {center: {at: nostril_R, offset: [-0.57, 0.38, -0.52]}, radius: 1.2, move: [-0.101, 0.12, -0.028]}
      - {center: {at: lip_corner_R, offset: [0.68, -0.13, -0.18]}, radius: 1.2, move: [0.323, -0.336, 0.179]}
      - {center: {at: lip_corner_R, offset: [0.4, 0.15, -0.13]}, radius: 1.2, move: [-0.262, 0.258, -0.139]}
      - {center: {at: nostril_R, offset: [-0.86, 2.18, -0.79]}, radius: 1.8, move: [-0.066, -0.003, 0.07]}
  - name: smile_pads_L
    type: pads
    wrinkles: 0
    pads:
      - {center: {at: cheek_L, offset: [0.46, 2.38, -0.35]}, radius: 2.5, move: [0.217, 0.405, 0.105]}
      - {center: {at: cheek_L, offset: [2.17, 1.54, -1.71]}, radius: 2.5, move: [0.265, 0.372, 0.148]}
      - {center: {at: cheek_L, offset: [1.95, -0.91, -2.31]}, radius: 2.5, move: [0.493, 0.373, -0.031]}
      - {center: {at: cheek_L, offset: [-0.3, 1.03, 0.15]}, radius: 1.8, move: [0.122, 0.188, 0.089]}
      - {center: {at: cheek_L, offset: [1.16, 0.44, -0.81]}, radius: 2.5, move: [0.131, -0.088, 0.348]}
      - {center: {at: cheek_L, offset: [0.66, -0.66, -0.57]}, radius: 2.5, move: [0.021, -0.152, 0.261]}
      - {center: {at: nostril_L, offset: [0.53, 0.7, 0.3]}, radius: 2.5, move: [0.144, 0.139, -0.07]}
      - {center: {at: lip_corner_L, offset: [-0.24, -0.24, 0.15]}, radius: 2.5, move: [-0.128, -0.049, -0.071]}
      - {center: {at: lip_corner_L, offset: [1.61, -1.14, -1.36]}, radius: 2.5, move: [-0.138, -0.271, 0.249]}
      - {center: {at: lower_lip_center, offset: [1.07, 1, -0.51]}, radius: 1.8, move: [0.039, -0.151, 0.163]}
      - {center: {at: upper_lip_center, offset: [-0.18, -0.36, -1.01]}, radius: 2.5, move: [-0.045, 0.054, -0.049]}
      - {center: {at: upper_lip_center, offset: [1.03, -0.13, -0.23]}, radius: 1.2, move: [0.221, 0.037, -0.116]}
      - {center: {at: nostril_L, offset: [-0.08, 0.92, 0.65]}, radius: 1.8, move: [-0.057, -0.069, 0.033]}
      - {center: {at: lip_corner_L, offset: [0.49, 0.83, 0.06]}, radius: 1.2, move: [-0.039, 0.127, -0.161]}
      - {center: {at: nostril_L, offset: [0.57, 0.38, -0.52]}, radius: 1.2, move: [0.101, 0.12, -0.028]}
      - {center: {at: lip_corner_L, offset: [-0.68, -0.13, -0.18]}, radius: 1.2, move: [-0.323, -0.336, 0.179]}
      - {center: {at: lip_corner_L, offset: [-0.4, 0.15, -0.13]}, radius: 1.2, move: [0.262, 0.258, -0.139]}
      - {center: {at: nostril_L, offset: [0.86, 2.18, -0.79]}, radius: 1.8, move: [0.066, -0.003, 0.07]}
  - name: buccinator_R
    type: linear
    spread: 0.5
    attachment: {at: lip_corner_R, offset: [-0.81, 2.04, -3.48]}
    insertion: {at: lip_corner_R, offset: [-0.04, -0.62, -0.18]}
    angle: 24.97
    strength: 0.2213
  - name: buccinator_L
    type: linear
    spread: 0.5
    attachment: {at: lip_corner_L, offset: [0.81, 2.04, -3.48]}
    insertion: {at: lip_corner_L, offset: [0.04, -0.62, -0.18]}
    angle: 24.97
    strength: 0.2302
  - name: risorius_R
    type: linear
    wrinkles: 0
    attachment: {at: lip_corner_R, offset: [-5.2, -1.39, -4.49]}
    insertion: {at: lip_corner_R, offset: [-0.3, -0.17, -0.86]}
    angle: 19.9
    strength: 0.1471
  - name: risorius_L
    type: linear
    wrinkles: 0
    attachment: {at: lip_corner_L, offset: [5.2, -1.39, -4.49]}
    insertion: {at: lip_corner_L, offset: [0.3, -0.17, -0.86]}
    angle: 19.9
    strength: 0.1471
  - name: depressor_anguli_R
    type: linear
    spread: 1.5
    attachment: {at: chin, offset: [-5.14, -2.7, -3.23]}
    insertion: {at: lip_corner_R, offset: [-0.6, -0.38, -0.61]}
    angle: 16.45
    strength: 0.0982
    slide: true
  - name: depressor_anguli_L
    type: linear
    spread: 1.5
    attachment: {at: chin, offset: [5.14, -2.7, -3.23]}
    insertion: {at: lip_corner_L, offset: [0.6, -0.38, -0.61]}
    angle: 16.45
    strength: 0.0967
    slide: true
  - name: frown_pads_R
    type: pads
    wrinkles: 0
    pads:
      - {center: {at: lip_corner_R, offset: [-0.49, -1.39, -0.45]}, radius: 2.5, move: [-0.065, -0.072, 0.078]}
      - {center: {at: lip_corner_R, offset: [-1.87, -0.1, -1.3]}, radius: 2.5, move: [-0.081, 0.213, 0.252]}
      - {center: {at: lip_corner_R, offset: [-0.66, -1.94, -0.77]}, radius: 1.8, move: [0.107, 0.168, 0.284]}
      - {center: {at: chin, offset: [-1.72, 0.81, -0.02]}, radius: 2.5, move: [0.044, 0.111, 0.215]}
      - {center: {at: mouth_center, offset: [-1.37, -0.41, -0.07]}, radius: 1.8, move: [0.094, 0.117, 0.109]}
      - {center: {at: lip_corner_R, offset: [0.32, -0.99, 0.26]}, radius: 1.2, move: [0.063, 0.136, 0.241]}
  - name: frown_pads_L
    type: pads
    wrinkles: 0
    pads:
      - {center: {at: lip_corner_L, offset: [0.49, -1.39, -0.45]}, radius: 2.5, move: [0.065, -0.072, 0.078]}
      - {center: {at: lip_corner_L, offset: [1.87, -0.1, -1.3]}, radius: 2.5, move: [0.081, 0.213, 0.252]}
      - {center: {at: lip_corner_L, offset: [0.66, -1.94, -0.77]}, radius: 1.8, move: [-0.107, 0.168, 0.284]}
      - {center: {at: chin, offset: [1.72, 0.81, -0.02]}, radius: 2.5, move: [-0.044, 0.111, 0.215]}
      - {center: {at: mouth_center, offset: [1.37, -0.41, -0.07]}, radius: 1.8, move: [-0.094, 0.117, 0.109]}
      - {center: {at: lip_corner_L, offset: [-0.32, -0.99, 0.26]}, radius: 1.2, move: [-0.063, 0.136, 0.241]}
  - name: depressor_labii_R
    type: linear
    spread: 1
    attachment: {at: chin, offset: [-1.79, -1.78, -2.47]}
    insertion: {at: lower_lip_center, offset: [-0.86, 0.07, -0.34]}
    angle: 23.85
    falloff_start: 3.6741
    falloff_end: 7.3886
    strength: 0.2172
    slide: true
  - name: depressor_labii_L
    type: linear
    spread: 1
    attachment: {at: chin, offset: [1.79, -1.78, -2.47]}
    insertion: {at: lower_lip_center, offset: [0.86, 0.07, -0.34]}
    angle: 23.85
    falloff_start: 3.6741
    falloff_end: 7.3886
    strength: 0.1991
    slide: true
  - name: lip_press_R
    type: pads
    pads:
      - {center: {at: lip_corner_R, offset: [0.72, -1.28, 0.45]}, radius: 2.2, move: [-0.027, 0.295, 0.197]}
      - {center: {at: lip_corner_R, offset: [-0.86, -2.07, -1]}, radius: 2.2, move: [0.042, 0.345, 0.223]}
      - {center: {at: lower_lip_center, offset: [0.23, -0.97, -0.63]}, radius: 2.2, move: [0.007, 0.167, 0.104]}
      - {center: {at: lower_lip_center, offset: [-0.65, 0.28, 0.04]}, radius: 1.5, move: [-0.004, 0.131, 0.059]}
      - {center: {at: chin, offset: [-1.54, 0.31, -0.16]}, radius: 2.2, move: [0.027, 0.433, 0.178]}
      - {center: {at: chin, offset: [-1.66, -0.44, -2.36]}, radius: 2.2, move: [-0.018, 0.138, 0.24]}
      - {center: {at: chin, offset: [0.4, 0.01, 0]}, radius: 2.2, move: [-0.008, 0.149, 0.081]}
      - {center: {at: lip_corner_R, offset: [-0.9, 1.62, -0.26]}, radius: 2.2, move: [-0.089, 0.089, 0.156]}
      - {center: {at: lip_corner_R, offset: [0.25, 0.07, -0.39]}, radius: 2.2, move: [0.032, 0.089, 0.005]}
      - {center: {at: lip_corner_R, offset: [-1.87, -0.1, -1.3]}, radius: 2.2, move: [-0.086, 0.112, 0.06]}
      - {center: {at: upper_lip_center, offset: [-1.53, -0.24, -0.5]}, radius: 1.5, move: [0.089, -0.041, -0.11]}
      - {center: {at: upper_lip_center, offset: [0, -0.44, -0.06]}, radius: 1.1, move: [-0.002, -0.058, -0.092]}
      - {center: {at: upper_lip_center, offset: [0, 0.48, -0.27]}, radius: 1.5, move: [-0.001, -0.051, 0.065]}
      - {center: {at: upper_lip_center, offset: [-1.6, 0.6, -0.82]}, radius: 1.5, move: [0.025, 0.015, 0.233]}
      - {center: {at: upper_lip_center, offset: [-1.04, 2.76, -0.46]}, radius: 2.2, move: [-0.003, -0.024, -0.092]}
      - {center: {at: upper_lip_center, offset: [0, 2.57, 1.25]}, radius: 2.2, move: [0.002, -0.043, -0.054]}
  - name: lip_press_L
    type: pads
    pads:
      - {center: {at: lip_corner_L, offset: [-0.72, -1.28, 0.45]}, radius: 2.2, move: [0.027, 0.295, 0.197]}
      - {center: {at: lip_corner_L, offset: [0.86, -2.07, -1]}, radius: 2.2, move: [-0.042, 0.345, 0.223]}
      - {center: {at: lower_lip_center, offset: [-0.23, -0.97, -0.63]}, radius: 2.2, move: [-0.007, 0.167, 0.104]}
      - {center: {at: lower_lip_center, offset: [0.65, 0.28, 0.04]}, radius: 1.5, move: [0.004, 0.131, 0.059]}
      - {center: {at: chin, offset: [1.54, 0.31, -0.16]}, radius: 2.2, move: [-0.027, 0.433, 0.178]}
      - {center: {at: chin, offset: [1.66, -0.44, -2.36]}, radius: 2.2, move: [0.018, 0.138, 0.24]}
      - {center: {at: chin, offset: [-0.4, 0.01, 0]}, radius: 2.2, move: [0.008, 0.149, 0.081]}
      - {center: {at: lip_corner_L, offset: [0.9, 1.62, -0.26]}, radius: 2.2, move: [0.089, 0.089, 0.156]}
      - {center: {at: lip_corner_L, offset: [-0.25, 0.07, -0.39]}, radius: 2.2, move: [-0.032, 0.089, 0.005]}
      - {center: {at: lip_corner_L, offset: [1.87, -0.1, -1.3]}, radius: 2.2, move: [0.086, 0.112, 0.06]}
      - {center: {at: upper_lip_center, offset: [1.53, -0.24, -0.5]}, radius: 1.5, move: [-0.089, -0.041, -0.11]}
      - {center: {at: upper_lip_center, offset: [0, -0.44, -0.06]}, radius: 1.1, move: [0.002, -0.058, -0.092]}
      - {center: {at: upper_lip_center, offset: [0, 0.48, -0.27]}, radius: 1.5, move: [0.001, -0.051, 0.065]}
      - {center: {at: upper_lip_center, offset: [1.6, 0.6, -0.82]}, radius: 1.5, move: [-0.025, 0.015, 0.233]}
      - {center: {at: upper_lip_center, offset: [1.04, 2.76, -0.46]}, radius: 2.2, move: [0.003, -0.024, -0.092]}
      - {center: {at: upper_lip_center, offset: [0, 2.57, 1.25]}, radius: 2.2, move: [-0.002, -0.043, -0.054]}
  - name: lid_upper_R
    type: eyelid
    center: eye_R_center
    lid: lid_R_upper
    closed_at: {at: lid_R_lower, offset: [0, 0.1, 0]}
    radius: eye_radius
    range: [-0.6, 1]
    overshoot: 1.14
    margin: 45.45
    hold: 0.06
    reach: 24.52
    shell: 2.1
    width: 2.6
    objects: [skin]
  - name: lid_upper_L
    type: eyelid
    center: eye_L_center
    lid: lid_L_upper
    closed_at: {at: lid_L_lower, offset: [0, 0.1, 0]}
    radius: eye_radius
    range: [-0.6, 1]
    overshoot: 1.14
    margin: 45.45
    hold: 0.06
    reach: 24.52
    shell: 2.1
    width: 2.6
    objects: [skin]
  - name: lid_lower_R
    type: eyelid
    spread: 1
    center: eye_R_center
    lid: lid_R_lower
    closed_at: {at: lid_R_upper, offset: [0, -0.1, 0]}
    radius: eye_radius
    overshoot: 0.5289
    margin: 40
    hold: 0.15
    reach: 120
    shell: 2.26
    width: 2.36
    axis: [1, -0.441, -0.063]
    objects: [skin]
  - name: lid_lower_L
    type: eyelid
    spread: 1
    center: eye_L_center
    lid: lid_L_lower
    closed_at: {at: lid_L_upper, offset: [0, -0.1, 0]}
    radius: eye_radius
    overshoot: 0.5303
    margin: 40
    hold: 0.15
    reach: 120
    shell: 2.26
    width: 2.36
    axis: [1, 0.441, 0.063]
    objects: [skin]
  - name: procerus
    type: linear
    spread: 1.5
    attachment: {at: nose_bridge, offset: [0, -1.2, 0.2]}
    insertion: {at: glabella, offset: [0, 0.8, 0]}
    angle: 35
    strength: 0.2285
    slide: true
  - name: mentalis
    type: sphincter
    spread: 1
    center: mouth_center
    width: 12.72
    height: 12.86
    depth: 3.44
    inner: 0
    strength: 0.687
    protrude: 0.6393
    sector: [179.04, 360.99]
    sideways: 0
    profile: smooth
  - name: orbicularis_oris
    type: sphincter
    spread: 0.5
    center: mouth_center
    width: 8.31
    height: 2.3
    depth: 2.29
    inner: 0.44
    strength: 0.2995
    protrude: 0.4296
  - name: lips_pucker
    type: sphincter
    spread: 0.5
    center: mouth_center
    width: 18.31
    height: 5.49
    depth: 4.73
    inner: 0
    strength: 0.1431
    protrude: 0.7922
  - name: jaw
    type: jaw
    pivot: jaw_hinge
    mouth: mouth_center
    angle: 36
    blend: [-1, 12]
    fade: [30, 70]
  - name: lips_part
    type: lip_part
    pivot: jaw_hinge
    mouth: mouth_center
    angle: 36
    blend: [-1, 12]
    fade: [30, 70]
    upper: upper_lip_center
    lower: lower_lip_center
    corner: lip_corner_R
    soft: 0.8
    reach: 1.6
    rigid: [mouth]
    split: 6.5
  - name: gaze_yaw_R
    type: gaze
    objects: [eye_R]
    center: eye_R_center
    angle: 30
    range: [-1, 1]
  - name: gaze_yaw_L
    type: gaze
    objects: [eye_L]
    center: eye_L_center
    angle: 30
    range: [-1, 1]
  - name: gaze_pitch_R
    type: gaze
    objects: [eye_R]
    center: eye_R_center
    angle: 25
    axis: [-1, 0, 0]
    range: [-1, 1]
  - name: gaze_pitch_L
    type: gaze
    objects: [eye_L]
    center: eye_L_center
    angle: 25
    axis: [-1, 0, 0]
    range: [-1, 1]
