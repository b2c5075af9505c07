# ICT-FaceKit generic neutral mesh (MIT), read from ../shared/data; cm, +Y up, +Z front. Parts are its materials.
# The muscles below are the standard rig (python -m benchmarks.muscle_rig --scale 1 ...) tuned for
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
action_units: ../../data/facs.yaml
expressions: ../../data/facs.yaml
muscles:
  - name: frontalis_inner_R
    type: sheet
    fibres: 4
    attachments: [{at: forehead_center, offset: [-0.4, 3, -1.5]}, {at: forehead_center, offset: [-2.6, 3, -1.8]}]
    insertions: [{at: brow_R_inner, offset: [0.7, 0, 0]}, {at: brow_R_inner, offset: [-1.4, 0.2, -0.2]}]
    angle: 22
    falloff_start: 1
    falloff_end: 1.45
    strength: 0.09
    slide: true
  - name: frontalis_inner_L
    type: sheet
    fibres: 4
    attachments: [{at: forehead_center, offset: [0.4, 3, -1.5]}, {at: forehead_center, offset: [2.6, 3, -1.8]}]
    insertions: [{at: brow_L_inner, offset: [-0.7, 0, 0]}, {at: brow_L_inner, offset: [1.4, 0.2, -0.2]}]
    angle: 22
    falloff_start: 1
    falloff_end: 1.45
    strength: 0.09
    slide: true
  - name: frontalis_outer_R
    type: sheet
    fibres: 4
    attachments: [{at: forehead_center, offset: [-2.6, 3, -1.8]}, {at: forehead_center, offset: [-5, 2.5, -3.5]}]
    insertions: [brow_R_mid, brow_R_outer]
    angle: 22
    falloff_start: 1
    falloff_end: 1.45
    strength: 0.13
    slide: true
  - name: frontalis_outer_L
    type: sheet
    fibres: 4
    attachments: [{at: forehead_center, offset: [2.6, 3, -1.8]}, {at: forehead_center, offset: [5, 2.5, -3.5]}]
    insertions: [brow_L_mid, brow_L_outer]
    angle: 22
    falloff_start: 1
    falloff_end: 1.45
    strength: 0.13
    slide: true
  - name: corrugator_R
    type: linear
    attachment: {at: glabella, offset: [-0.6, -0.9, -0.4]}
    insertion: {at: brow_R_mid, offset: [0.3, 0, 0]}
    angle: 35
    strength: 0.22
    slide: true
  - name: corrugator_L
    type: linear
    attachment: {at: glabella, offset: [0.6, -0.9, -0.4]}
    insertion: {at: brow_L_mid, offset: [-0.3, 0, 0]}
    angle: 35
    strength: 0.22
    slide: true
  - name: orbicularis_oculi_R
    type: sphincter
    center: {at: eye_R_center, offset: [0, 0.6, 1.6]}
    width: 6
    height: 6
    depth: 3
    inner: 0.45
    strength: 0.14
    protrude: 0.1
    sector: [190, 350]
  - name: orbicularis_oculi_L
    type: sphincter
    center: {at: eye_L_center, offset: [-0, 0.6, 1.6]}
    width: 6
    height: 6
    depth: 3
    inner: 0.45
    strength: 0.14
    protrude: 0.1
    sector: [-170, -10]
  - name: levator_nasi_R
    type: linear
    attachment: {at: eye_R_inner, offset: [0.4, 0.8, 0.4]}
    insertion: {at: nostril_R, offset: [0, -0.2, 0.2]}
    angle: 30
    strength: 0.16
    slide: true
  - name: levator_nasi_L
    type: linear
    attachment: {at: eye_L_inner, offset: [-0.4, 0.8, 0.4]}
    insertion: {at: nostril_L, offset: [-0, -0.2, 0.2]}
    angle: 30
    strength: 0.16
    slide: true
  - name: levator_labii_R
    type: linear
    attachment: {at: eye_R_center, offset: [1, -1.6, 1.2]}
    insertion: {at: upper_lip_center, offset: [-1.1, 0, -0.2]}
    angle: 28
    strength: 0.14
    slide: true
  - name: levator_labii_L
    type: linear
    attachment: {at: eye_L_center, offset: [-1, -1.6, 1.2]}
    insertion: {at: upper_lip_center, offset: [1.1, 0, -0.2]}
    angle: 28
    strength: 0.14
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
    attachment: {at: zygomatic_origin_R, offset: [0, 0.3, -0.8]}
    insertion: lip_corner_R
    angle: 32
    strength: 0.32
  - name: zygomatic_major_L
    type: linear
    attachment: {at: zygomatic_origin_L, offset: [-0, 0.3, -0.8]}
    insertion: lip_corner_L
    angle: 32
    strength: 0.32
  - name: buccinator_R
    type: linear
    attachment: {at: lip_corner_R, offset: [-2.4, 0.6, -3]}
    insertion: lip_corner_R
    angle: 35
    strength: 0.22
  - name: buccinator_L
    type: linear
    attachment: {at: lip_corner_L, offset: [2.4, 0.6, -3]}
    insertion: lip_corner_L
    angle: 35
    strength: 0.22
  - name: risorius_R
    type: linear
    attachment: {at: lip_corner_R, offset: [-4, -1.5, -2.5]}
    insertion: lip_corner_R
    angle: 35
    strength: 0.2
  - name: risorius_L
    type: linear
    attachment: {at: lip_corner_L, offset: [4, -1.5, -2.5]}
    insertion: lip_corner_L
    angle: 35
    strength: 0.2
  - name: depressor_anguli_R
    type: linear
    attachment: {at: chin, offset: [-2.4, 0.2, -1.2]}
    insertion: lip_corner_R
    angle: 32
    strength: 0.18
    slide: true
  - name: depressor_anguli_L
    type: linear
    attachment: {at: chin, offset: [2.4, 0.2, -1.2]}
    insertion: lip_corner_L
    angle: 32
    strength: 0.18
    slide: true
  - name: depressor_labii_R
    type: linear
    attachment: {at: chin, offset: [-1.3, -0.3, -0.6]}
    insertion: {at: lower_lip_center, offset: [-0.9, 0, -0.1]}
    angle: 30
    strength: 0.16
    slide: true
  - name: depressor_labii_L
    type: linear
    attachment: {at: chin, offset: [1.3, -0.3, -0.6]}
    insertion: {at: lower_lip_center, offset: [0.9, 0, -0.1]}
    angle: 30
    strength: 0.16
    slide: true
  - name: lid_upper_R
    type: eyelid
    center: eye_R_center
    lid: lid_R_upper
    closed_at: {at: lid_R_lower, offset: [0, 0.1, 0]}
    radius: eye_radius
    range: [-0.4, 1]
    objects: [M_Face, M_EyeLashes]
  - name: lid_upper_L
    type: eyelid
    center: eye_L_center
    lid: lid_L_upper
    closed_at: {at: lid_L_lower, offset: [-0, 0.1, 0]}
    radius: eye_radius
    range: [-0.4, 1]
    objects: [M_Face, M_EyeLashes]
  - name: lid_lower_R
    type: eyelid
    center: eye_R_center
    lid: lid_R_lower
    closed_at: {at: lid_R_upper, offset: [0, -0.1, 0]}
    radius: eye_radius
    overshoot: 0.45
    hold: 8
    reach: 35
    objects: [M_Face, M_EyeLashes]
  - name: lid_lower_L
    type: eyelid
    center: eye_L_center
    lid: lid_L_lower
    closed_at: {at: lid_L_upper, offset: [-0, -0.1, 0]}
    radius: eye_radius
    overshoot: 0.45
    hold: 8
    reach: 35
    objects: [M_Face, M_EyeLashes]
  - name: procerus
    type: linear
    attachment: {at: nose_bridge, offset: [0, -1.2, 0.2]}
    insertion: {at: glabella, offset: [0, 0.8, 0]}
    angle: 35
    strength: 0.12
    slide: true
  - name: mentalis
    type: linear
    attachment: {at: lower_lip_center, offset: [0, -0.6, 0.4]}
    insertion: {at: chin, offset: [0, 0.4, 0]}
    angle: 45
    strength: 0.3
    slide: true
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
    width: 7.5
    height: 5.5
    depth: 3
    inner: 0.45
    strength: 0.3
    protrude: 1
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
