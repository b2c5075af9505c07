# ICT-FaceKit generic neutral mesh (MIT), read from ../shared/data; cm, +Y up, +Z front. Parts are its materials.
# The muscles below are the standard rig (python -m game.rig.standard --scale 1 ...) tuned for
# benchmarks/ict_fidelity.py against the kit's ARKit expression shapes.
mesh:
  obj: ../../../shared/data/ict_facekit/generic_neutral_mesh.obj
  up: +y
  front: +z
  units: cm
  draw: [M_Face, M_BackHead, M_GumsTongue, M_Teeth, M_ScleraLeft, M_IrisLeft, M_ScleraRight, M_IrisRight,
         M_EyeLashes]
  select: [M_Face, M_BackHead]
landmarks: ict_landmarks.yaml
camera:
  distance: 1.4
zones:  # the thesis' five, as in data/default.yaml (both heads are in cm)
  # Thesis rectangles: the top edge stays, the brow below it follows up/down (Q/A, W/S, E/D).
  - name: brow_R
    shape: rectangle
    corners:
      - {at: brow_R_outer, offset: [-0.7, -0.9, -1.5]}
      - {at: brow_R_inner, offset: [0.0, -0.9, -1.5]}
      - {at: brow_R_inner, offset: [0.0, 1.7, 1.0]}
      - {at: brow_R_outer, offset: [-0.7, 1.7, 2.0]}
    keys: {increase: Q, decrease: A}
    range: [-0.5, 0.5]
    rate: 0.8
  - name: brow_inner
    shape: rectangle
    corners:
      - {at: brow_R_inner, offset: [0.0, -0.9, -1.5]}
      - {at: brow_L_inner, offset: [0.0, -0.9, -1.5]}
      - {at: brow_L_inner, offset: [0.0, 1.7, 1.0]}
      - {at: brow_R_inner, offset: [0.0, 1.7, 1.0]}
    keys: {increase: W, decrease: S}
    range: [-0.5, 0.5]
    rate: 0.8
  - name: brow_L
    shape: rectangle
    corners:
      - {at: brow_L_inner, offset: [0.0, -0.9, -1.5]}
      - {at: brow_L_outer, offset: [0.7, -0.9, -1.5]}
      - {at: brow_L_outer, offset: [0.7, 1.7, 2.0]}
      - {at: brow_L_inner, offset: [0.0, 1.7, 1.0]}
    keys: {increase: E, decrease: D}
    range: [-0.5, 0.5]
    rate: 0.8
  # Thesis triangles: the root (first corner) sits toward the mouth; the corner moves away from it (R/F, T/G).
  - name: lip_corner_R
    shape: triangle
    root: 0
    corners:
      - {at: lip_corner_R, offset: [1.7, 0.0, 3.0]}
      - {at: lip_corner_R, offset: [-2.0, 2.0, -3.0]}
      - {at: lip_corner_R, offset: [-2.0, -2.0, -3.0]}
    keys: {increase: R, decrease: F}
    range: [-0.3, 0.3]
    rate: 0.6
  - name: lip_corner_L
    shape: triangle
    root: 0
    corners:
      - {at: lip_corner_L, offset: [-1.7, 0.0, 3.0]}
      - {at: lip_corner_L, offset: [2.0, 2.0, -3.0]}
      - {at: lip_corner_L, offset: [2.0, -2.0, -3.0]}
    keys: {increase: T, decrease: G}
    range: [-0.3, 0.3]
    rate: 0.6
action_units: ../../data/facs.yaml
expressions: ../../data/facs.yaml
muscles:
  - name: frontalis_inner_R
    type: sheet
    fibres: 4
    attachments: [{at: forehead_center, offset: [-0.79, 1.98, 0.78]}, {at: forehead_center, offset: [-5.51, 2.39, -0.51]}]
    insertions: [{at: brow_R_inner, offset: [-0.29, -0.11, 1.92]}, {at: brow_R_inner, offset: [-3.08, 1.52, 0.48]}]
    angle: 31.88
    falloff_start: 1
    falloff_end: 1.4
    strength: 0.14
    slide: true
  - name: frontalis_inner_L
    type: sheet
    fibres: 4
    attachments: [{at: forehead_center, offset: [0.79, 1.98, 0.78]}, {at: forehead_center, offset: [5.51, 2.39, -0.51]}]
    insertions: [{at: brow_L_inner, offset: [0.29, -0.11, 1.92]}, {at: brow_L_inner, offset: [3.08, 1.52, 0.48]}]
    angle: 31.88
    falloff_start: 1
    falloff_end: 1.4
    strength: 0.14
    slide: true
  - name: frontalis_outer_R
    type: sheet
    fibres: 4
    attachments: [{at: forehead_center, offset: [-3.04, 2.98, -1.61]}, {at: forehead_center, offset: [-7.92, 1.65, -3.6]}]
    insertions: [{at: brow_R_mid, offset: [-0.64, 0.19, 1.32]}, {at: brow_R_outer, offset: [0.77, 0.33, 1.12]}]
    angle: 34.01
    falloff_start: 1
    falloff_end: 1.25
    strength: 0.14
    slide: true
  - name: frontalis_outer_L
    type: sheet
    fibres: 4
    attachments: [{at: forehead_center, offset: [3.04, 2.98, -1.61]}, {at: forehead_center, offset: [7.92, 1.65, -3.6]}]
    insertions: [{at: brow_L_mid, offset: [0.64, 0.19, 1.32]}, {at: brow_L_outer, offset: [-0.77, 0.33, 1.12]}]
    angle: 34.01
    falloff_start: 1
    falloff_end: 1.25
    strength: 0.14
    slide: true
  - name: corrugator_R
    type: linear
    attachment: {at: glabella, offset: [4.32, -6.8, 7.24]}
    insertion: {at: brow_R_mid, offset: [-3.07, 0.51, 7.73]}
    angle: 43.35
    strength: 0.11
    slide: true
  - name: corrugator_L
    type: linear
    attachment: {at: glabella, offset: [-4.32, -6.8, 7.24]}
    insertion: {at: brow_L_mid, offset: [3.07, 0.51, 7.73]}
    angle: 43.35
    strength: 0.11
    slide: true
  - name: orbicularis_oculi_R
    type: sphincter
    center: {at: eye_R_center, offset: [-1.93, 0.07, -0.25]}
    width: 8.9
    height: 22.09
    depth: 4.46
    inner: 0
    strength: 0.45
    protrude: 0.35
    sector: [148.84, 335.51]
    sideways: 0.05
    profile: smooth
  - name: orbicularis_oculi_L
    type: sphincter
    center: {at: eye_L_center, offset: [1.93, 0.07, -0.25]}
    width: 8.9
    height: 22.09
    depth: 4.46
    inner: 0
    strength: 0.45
    protrude: 0.35
    sector: [-155.51, 31.16]
    sideways: 0.05
    profile: smooth
  - name: levator_nasi_R
    type: linear
    attachment: {at: eye_R_inner, offset: [-0.03, 4.27, 3.17]}
    insertion: {at: nostril_R, offset: [-2.34, 0.46, -0.24]}
    angle: 29.39
    strength: 0.11
    slide: true
  - name: levator_nasi_L
    type: linear
    attachment: {at: eye_L_inner, offset: [0.03, 4.27, 3.17]}
    insertion: {at: nostril_L, offset: [2.34, 0.46, -0.24]}
    angle: 29.39
    strength: 0.11
    slide: true
  - name: levator_labii_R
    type: linear
    attachment: {at: eye_R_center, offset: [0, -1.1, 1.3]}
    insertion: {at: upper_lip_center, offset: [-2.01, 0.37, -0.77]}
    angle: 24.5
    falloff_start: 4.87
    falloff_end: 6.76
    strength: 0.11
    slide: true
  - name: levator_labii_L
    type: linear
    attachment: {at: eye_L_center, offset: [-0, -1.1, 1.3]}
    insertion: {at: upper_lip_center, offset: [2.01, 0.37, -0.77]}
    angle: 24.5
    falloff_start: 4.87
    falloff_end: 6.76
    strength: 0.11
    slide: true
  - name: zygomatic_minor_R
    type: linear
    attachment: {at: cheekbone_R, offset: [0, 0, -0.5]}
    insertion: {at: upper_lip_center, offset: [-1.7, -0.3, -0.5]}
    angle: 25
    strength: 0.12
    slide: true
  - name: zygomatic_minor_L
    type: linear
    attachment: {at: cheekbone_L, offset: [-0, 0, -0.5]}
    insertion: {at: upper_lip_center, offset: [1.7, -0.3, -0.5]}
    angle: 25
    strength: 0.12
    slide: true
  - name: zygomatic_major_R
    type: linear
    attachment: {at: zygomatic_origin_R, offset: [-1.86, 2.19, -3.25]}
    insertion: {at: lip_corner_R, offset: [-0.71, 0.49, -1.39]}
    angle: 26.1
    strength: 0.19
  - name: zygomatic_major_L
    type: linear
    attachment: {at: zygomatic_origin_L, offset: [1.86, 2.19, -3.25]}
    insertion: {at: lip_corner_L, offset: [0.71, 0.49, -1.39]}
    angle: 26.1
    strength: 0.19
  - name: buccinator_R
    type: linear
    attachment: {at: lip_corner_R, offset: [-0.81, 2.04, -3.48]}
    insertion: {at: lip_corner_R, offset: [-0.04, -0.62, -0.18]}
    angle: 24.97
    strength: 0.19
  - name: buccinator_L
    type: linear
    attachment: {at: lip_corner_L, offset: [0.81, 2.04, -3.48]}
    insertion: {at: lip_corner_L, offset: [0.04, -0.62, -0.18]}
    angle: 24.97
    strength: 0.19
  - name: risorius_R
    type: linear
    attachment: {at: lip_corner_R, offset: [-5.2, -1.39, -4.49]}
    insertion: {at: lip_corner_R, offset: [-0.3, -0.17, -0.86]}
    angle: 19.9
    strength: 0.14
  - name: risorius_L
    type: linear
    attachment: {at: lip_corner_L, offset: [5.2, -1.39, -4.49]}
    insertion: {at: lip_corner_L, offset: [0.3, -0.17, -0.86]}
    angle: 19.9
    strength: 0.14
  - name: depressor_anguli_R
    type: linear
    attachment: {at: chin, offset: [-5.3, -2.17, -2.24]}
    insertion: {at: lip_corner_R, offset: [-0.59, -0, -0.25]}
    angle: 16.27
    strength: 0.07
    slide: true
  - name: depressor_anguli_L
    type: linear
    attachment: {at: chin, offset: [5.3, -2.17, -2.24]}
    insertion: {at: lip_corner_L, offset: [0.59, -0, -0.25]}
    angle: 16.27
    strength: 0.07
    slide: true
  - name: depressor_labii_R
    type: linear
    attachment: {at: chin, offset: [-1.79, -1.78, -2.47]}
    insertion: {at: lower_lip_center, offset: [-0.86, 0.07, -0.34]}
    angle: 23.85
    falloff_start: 3.64
    falloff_end: 7.32
    strength: 0.16
    slide: true
  - name: depressor_labii_L
    type: linear
    attachment: {at: chin, offset: [1.79, -1.78, -2.47]}
    insertion: {at: lower_lip_center, offset: [0.86, 0.07, -0.34]}
    angle: 23.85
    falloff_start: 3.64
    falloff_end: 7.32
    strength: 0.16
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
    shell: 1.39
    objects: [M_Face, M_EyeLashes]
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
    shell: 1.39
    objects: [M_Face, M_EyeLashes]
  - name: lid_lower_R
    type: eyelid
    center: eye_R_center
    lid: lid_R_lower
    closed_at: {at: lid_R_upper, offset: [0, -0.1, 0]}
    radius: eye_radius
    overshoot: 1.2
    margin: 40
    hold: 0.15
    reach: 120
    shell: 2.26
    width: 2.36
    axis: [1, -0.441, -0.063]
    objects: [M_Face, M_EyeLashes]
  - name: lid_lower_L
    type: eyelid
    center: eye_L_center
    lid: lid_L_lower
    closed_at: {at: lid_L_upper, offset: [-0, -0.1, 0]}
    radius: eye_radius
    overshoot: 1.2
    margin: 40
    hold: 0.15
    reach: 120
    shell: 2.26
    width: 2.36
    axis: [1, 0.441, 0.063]
    objects: [M_Face, M_EyeLashes]
  - name: procerus
    type: linear
    attachment: {at: nose_bridge, offset: [0, -1.2, 0.2]}
    insertion: {at: glabella, offset: [0, 0.8, 0]}
    angle: 35
    strength: 0.12
    slide: true
  - name: mentalis
    type: sphincter
    center: mouth_center
    width: 12
    height: 11.97
    depth: 6
    inner: 0
    strength: 0.9
    protrude: 0.57
    sector: [180, 360]
    sideways: 0
    profile: smooth
  - name: orbicularis_oris
    type: sphincter
    center: mouth_center
    width: 6.6
    height: 4.6
    depth: 3
    inner: 0.55
    strength: 0.22
    protrude: 0.15
  - name: lips_pucker
    type: sphincter
    center: mouth_center
    width: 12
    height: 5.07
    depth: 3
    inner: -0
    strength: 0.15
    protrude: 1.79
  - name: jaw
    type: jaw
    pivot: jaw_hinge
    mouth: mouth_center
    angle: 25
    blend: [-1, 6]
    fade: [40, 75]
    rigid: [M_Teeth, M_GumsTongue]
  - name: gaze_yaw_R
    type: gaze
    objects: [M_ScleraRight, M_IrisRight]
    center: eye_R_center
    angle: 30
    range: [-1, 1]
  - name: gaze_yaw_L
    type: gaze
    objects: [M_ScleraLeft, M_IrisLeft]
    center: eye_L_center
    angle: 30
    range: [-1, 1]
  - name: gaze_pitch_R
    type: gaze
    objects: [M_ScleraRight, M_IrisRight]
    center: eye_R_center
    angle: 25
    axis: [-1, 0, 0]
    range: [-1, 1]
  - name: gaze_pitch_L
    type: gaze
    objects: [M_ScleraLeft, M_IrisLeft]
    center: eye_L_center
    angle: 25
    axis: [-1, -0, -0]
    range: [-1, 1]
