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
# The standard rig (python -m game.rig.standard --scale 1 --lids skin --eyes 'eye_R;eye_L'
# --jaw-rigid mouth --alias jaw_hinge=jaw_pivot_R),
# tuned on ICT-FaceKit and placed by this head's landmarks, then hand-tuned for this head as
# tests/scenes/makehuman.yaml was: corrugator attached on the bone below the glabella with procerus stronger;
# zygomatic_major with a longer falloff; 'edge: smooth' on the lower-face linear muscles so their cones leave no
# shading seam; less lower-lid overshoot; jaw blend [-0.7, 3]. The nose wrinkler and upper-lip raiser are the
# standard rig's as `mimika rig` calibrates them for this head (see their comment below).
# 'spread' (cm) as in the standard rig carries each pull along the skin past the cone's edge, so the forehead
# and glabella fold smoothly in surprise and anger; strengths raised so each muscle's reach stays as it was.
# The outer frontalis (1 cm, was 0.5: its sheet's outline drew a ridge above the brow) and the lower lids (1 cm:
# their weight's fall drew an arc under the eye) spread further as in the standard rig; the frontalis' strength
# and the lids' overshoot solved (brentq) so the outer brow and the lower lid's margin travel as far as before.
# The zygomatic major keeps no spread (its edge was already smooth; 0.5-1 cm left its line at the nose wing).
action_units: facs.yaml
expressions: facs.yaml
muscles:
  - name: frontalis_inner_R
    type: sheet
    spread: 1.5
    fibres: 4
    attachments: [{at: forehead_center, offset: [-0.79, 1.5667, 1.0105]}, {at: forehead_center, offset: [-5.51, 1.9767, -0.2795]}]
    insertions: [{at: brow_R_inner, offset: [-0.6427, -0.2717, 1.8934]}, {at: brow_R_inner, offset: [-3.4327, 1.3583, 0.4534]}]
    angle: 31.88
    falloff_start: 1
    falloff_end: 1.4
    strength: 0.2589
    slide: true
  - name: frontalis_inner_L
    type: sheet
    spread: 1.5
    fibres: 4
    attachments: [{at: forehead_center, offset: [0.79, 1.5667, 1.0105]}, {at: forehead_center, offset: [5.51, 1.9767, -0.2795]}]
    insertions: [{at: brow_L_inner, offset: [0.6427, -0.2717, 1.8934]}, {at: brow_L_inner, offset: [3.4327, 1.3583, 0.4534]}]
    angle: 31.88
    falloff_start: 1
    falloff_end: 1.4
    strength: 0.2589
    slide: true
  - name: frontalis_outer_R
    type: sheet
    spread: 1
    fibres: 4
    attachments: [{at: forehead_center, offset: [-3.04, 2.5667, -1.3795]}, {at: forehead_center, offset: [-7.92, 1.2367, -3.3695]}]
    insertions: [{at: brow_R_mid, offset: [-0.5998, 0.151, 1.3497]}, {at: brow_R_outer, offset: [0.9364, 0.8495, 2.0263]}]
    angle: 34.01
    falloff_start: 1
    falloff_end: 1.25
    strength: 0.1974
    slide: true
  - name: frontalis_outer_L
    type: sheet
    spread: 1
    fibres: 4
    attachments: [{at: forehead_center, offset: [3.04, 2.5667, -1.3795]}, {at: forehead_center, offset: [7.92, 1.2367, -3.3695]}]
    insertions: [{at: brow_L_mid, offset: [0.5998, 0.151, 1.3497]}, {at: brow_L_outer, offset: [-0.9364, 0.8495, 2.0263]}]
    angle: 34.01
    falloff_start: 1
    falloff_end: 1.25
    strength: 0.1974
    slide: true
  - name: corrugator_R
    type: linear
    spread: 1.5
    attachment: {at: glabella, offset: [-0.8, -0.7, -0.6]}
    insertion: {at: brow_R_mid, offset: [0.0402, 0.261, 0.0297]}
    angle: 60
    strength: 0.6888
    slide: true
  - name: corrugator_L
    type: linear
    spread: 1.5
    attachment: {at: glabella, offset: [0.8, -0.7, -0.6]}
    insertion: {at: brow_L_mid, offset: [-0.0402, 0.261, 0.0297]}
    angle: 60
    strength: 0.6888
    slide: true
  # AU4's brow tissue as the standard rig places it (game/rig/standard.py), not tuned for this head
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
    center: {at: eye_R_center, offset: [-1.93, 0.07, -0.25]}
    width: 8.9
    height: 22.09
    depth: 4.46
    inner: 0
    strength: 0.4661
    protrude: 0.3626
    sector: [148.84, 335.51]
    sideways: 0.05
    profile: smooth
  - name: orbicularis_oculi_L
    type: sphincter
    spread: 0.5
    center: {at: eye_L_center, offset: [1.93, 0.07, -0.25]}
    width: 8.9
    height: 22.09
    depth: 4.46
    inner: 0
    strength: 0.4661
    protrude: 0.3626
    sector: [-155.51, 31.16]
    sideways: 0.05
    profile: smooth
  # AU6's cheek pads as the standard rig places them (game/rig/standard.py), not tuned for this head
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
  # nose wrinkler and upper-lip raiser as `mimika rig` places them on this head (game/rig/standard.py,
  # calibrated): the hand-placed pair moved the nose and upper lip in another direction than ICT's artist
  # shapes (AU9 cosine 0.29, AU10 0.26x as far at the landmarks; python -m benchmarks.landmark_motion)
  - name: levator_nasi_R
    type: linear
    spread: 1.5036
    attachment: {at: eye_R_inner, offset: [-0.0301, 5.7838, 3.2678]}
    insertion: {at: nostril_R, offset: [-3.0172, 0.6516, 1.0726]}
    angle: 29.29
    strength: 0.1367
    slide: true
  - name: levator_nasi_L
    type: linear
    spread: 1.5036
    attachment: {at: eye_L_inner, offset: [0.0301, 5.7838, 3.2678]}
    insertion: {at: nostril_L, offset: [3.0172, 0.6516, 1.0726]}
    angle: 29.29
    strength: 0.1351
    slide: true
  - name: levator_labii_R
    type: linear
    spread: 1.0024
    attachment: {at: eye_R_center, offset: [0, -1.1026, 1.3031]}
    insertion: {at: upper_lip_center, offset: [-2.0148, 0.3709, -0.7718]}
    angle: 24.5
    falloff_start: 4.8817
    falloff_end: 6.7762
    strength: 0.1683
    slide: true
  - name: levator_labii_L
    type: linear
    spread: 1.0024
    attachment: {at: eye_L_center, offset: [0, -1.1026, 1.3031]}
    insertion: {at: upper_lip_center, offset: [2.0148, 0.3709, -0.7718]}
    angle: 24.5
    falloff_start: 4.8817
    falloff_end: 6.7762
    strength: 0.1738
    slide: true
  - name: zygomatic_minor_R
    type: linear
    spread: 1
    attachment: {at: cheekbone_R, offset: [-0.2889, 0.7215, -0.738]}
    insertion: {at: upper_lip_center, offset: [-1.7, -0.3, -0.5]}
    angle: 25
    strength: 0.1646
    slide: true
    edge: smooth
  - name: zygomatic_minor_L
    type: linear
    spread: 1
    attachment: {at: cheekbone_L, offset: [0.2889, 0.7215, -0.738]}
    insertion: {at: upper_lip_center, offset: [1.7, -0.3, -0.5]}
    angle: 25
    strength: 0.1646
    slide: true
    edge: smooth
  - name: zygomatic_major_R
    type: linear
    attachment: {at: zygomatic_origin_R, offset: [-1.9025, 3.4033, -3.3815]}
    insertion: {at: lip_corner_R, offset: [-0.707, 0.3924, -1.402]}
    angle: 26.1
    strength: 0.19
    falloff_end: 13
    edge: smooth
  - name: zygomatic_major_L
    type: linear
    attachment: {at: zygomatic_origin_L, offset: [1.9025, 3.4033, -3.3815]}
    insertion: {at: lip_corner_L, offset: [0.707, 0.3924, -1.402]}
    angle: 26.1
    strength: 0.19
    falloff_end: 13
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
  - name: buccinator_R
    type: linear
    spread: 0.5
    attachment: {at: lip_corner_R, offset: [-0.807, 1.9424, -3.492]}
    insertion: {at: lip_corner_R, offset: [-0.037, -0.7176, -0.192]}
    angle: 24.97
    strength: 0.2102
    edge: smooth
  - name: buccinator_L
    type: linear
    spread: 0.5
    attachment: {at: lip_corner_L, offset: [0.807, 1.9424, -3.492]}
    insertion: {at: lip_corner_L, offset: [0.037, -0.7176, -0.192]}
    angle: 24.97
    strength: 0.2102
    edge: smooth
  - name: risorius_R
    type: linear
    attachment: {at: lip_corner_R, offset: [-5.197, -1.4876, -4.502]}
    insertion: {at: lip_corner_R, offset: [-0.297, -0.2676, -0.872]}
    angle: 19.9
    strength: 0.14
    edge: smooth
  - name: risorius_L
    type: linear
    attachment: {at: lip_corner_L, offset: [5.197, -1.4876, -4.502]}
    insertion: {at: lip_corner_L, offset: [0.297, -0.2676, -0.872]}
    angle: 19.9
    strength: 0.14
    edge: smooth
  - name: depressor_anguli_R
    type: linear
    spread: 1.5
    attachment: {at: chin, offset: [-5.3, -1.5251, -1.8308]}
    insertion: {at: lip_corner_R, offset: [-0.587, -0.0976, -0.262]}
    angle: 16.27
    strength: 0.1213
    slide: true
    edge: smooth
  - name: depressor_anguli_L
    type: linear
    spread: 1.5
    attachment: {at: chin, offset: [5.3, -1.5251, -1.8308]}
    insertion: {at: lip_corner_L, offset: [0.587, -0.0976, -0.262]}
    angle: 16.27
    strength: 0.1213
    slide: true
    edge: smooth
  - name: depressor_labii_R
    type: linear
    spread: 1
    attachment: {at: chin, offset: [-1.79, -1.1351, -2.0608]}
    insertion: {at: lower_lip_center, offset: [-0.86, 0.07, -0.34]}
    angle: 23.85
    falloff_start: 3.64
    falloff_end: 7.32
    strength: 0.2531
    slide: true
  - name: depressor_labii_L
    type: linear
    spread: 1
    attachment: {at: chin, offset: [1.79, -1.1351, -2.0608]}
    insertion: {at: lower_lip_center, offset: [0.86, 0.07, -0.34]}
    angle: 23.85
    falloff_start: 3.64
    falloff_end: 7.32
    strength: 0.2531
    slide: true
  - name: lid_upper_R
    type: eyelid
    center: eye_R_center
    lid: lid_R_upper
    closed_at: {at: lid_R_lower, offset: [0, 0.1, 0]}
    radius: eye_radius
    range: [-0.6, 1]
    margin: 32.25
    hold: 10.91
    reach: 17.16
    shell: 2.0  # the visible upper lid lies 1.1-1.6 radii from the eye centre: 1.39 left it behind
    objects: [skin]
  - name: lid_upper_L
    type: eyelid
    center: eye_L_center
    lid: lid_L_upper
    closed_at: {at: lid_L_lower, offset: [-0, 0.1, 0]}
    radius: eye_radius
    range: [-0.6, 1]
    margin: 32.25
    hold: 10.91
    reach: 17.16
    shell: 2.0  # the visible upper lid lies 1.1-1.6 radii from the eye centre: 1.39 left it behind
    objects: [skin]
  - name: lid_lower_R
    type: eyelid
    spread: 1
    center: eye_R_center
    lid: lid_R_lower
    closed_at: {at: lid_R_upper, offset: [0, -0.1, 0]}
    radius: eye_radius
    overshoot: 1.016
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
    closed_at: {at: lid_L_upper, offset: [-0, -0.1, 0]}
    radius: eye_radius
    overshoot: 1.016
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
    attachment: {at: nose_bridge, offset: [0, -2.9326, 1.0136]}
    insertion: {at: glabella, offset: [0, 0.8, 0]}
    angle: 35
    strength: 0.6374
    slide: true
  - name: mentalis
    type: sphincter
    spread: 1
    center: mouth_center
    width: 12
    height: 11.97
    depth: 6
    inner: 0
    strength: 1.0798
    protrude: 0.6839
    sector: [180, 360]
    sideways: 0
    profile: smooth
  - name: orbicularis_oris
    type: sphincter
    spread: 0.5
    center: mouth_center
    width: 6.6
    height: 4.6
    depth: 3
    inner: 0.55
    strength: 0.246
    protrude: 0.1677
  - name: lips_pucker
    type: sphincter
    spread: 0.5
    center: mouth_center
    width: 12
    height: 5.07
    depth: 3
    inner: -0
    strength: 0.1533
    protrude: 1.8298
  - name: jaw
    type: jaw
    pivot: {at: jaw_pivot_R, offset: [0, 3.1, 0.3]}
    mouth: mouth_center
    angle: 25
    blend: [-0.7, 3]
    fade: [40, 75]
    rigid: [mouth]
  - name: lips_part
    type: lip_part
    pivot: {at: jaw_pivot_R, offset: [0, 3.1, 0.3]}
    mouth: mouth_center
    angle: 25
    blend: [-0.7, 3]
    fade: [40, 75]
    upper: upper_lip_center
    lower: lower_lip_center
    corner: {at: lip_corner_R, offset: [0.003, -0.0976, -0.012]}
    soft: 0.8  # the corners held between the lips as the jaw drops (game/rig/standard.py)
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
    axis: [-1, -0, -0]
    range: [-1, 1]
