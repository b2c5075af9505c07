# The 68 iBUG / multi-PIE face landmarks (docs/datasets.md), located on any head with mimika's landmark names
# (the generated heads, and heads rigged by `mimika rig`). Read by game/dataset/landmarks68.py.
#
# The points come as curves, in iBUG order: each curve passes through its control points (a landmark, or a mix
# of landmarks, plus an offset in cm in the head's frame: x toward the head's left, y up, z front) and gives
# `count` points evenly spaced along it by length; `ends: false` spaces them as if the two ends were there and
# drops the ends (shared with the curve before, as the lower lid shares the eye corners). Every point is then
# snapped to the nearest vertex of the scene's selectable objects (the skin) at rest, so it moves with the skin.
# R is the person's right (image left in a frontal view), where iBUG point 0 starts.
curves:
  - name: jaw                       # 0-16, from the right temple down round the chin to the left
    count: 17
    through:
      - {at: ear_R, offset: [2.1, 1.3, 4.6]}
      - {at: jaw_angle_R, offset: [0.6, 0.9, 3.2]}
      - {mix: {jaw_angle_R: 0.55, chin: 0.45}, offset: [0.3, -0.3, 1.8]}
      - {at: chin, offset: [0, 0.1, 0.1]}
      - {mix: {jaw_angle_L: 0.55, chin: 0.45}, offset: [-0.3, -0.3, 1.8]}
      - {at: jaw_angle_L, offset: [-0.6, 0.9, 3.2]}
      - {at: ear_L, offset: [-2.1, 1.3, 4.6]}
  - name: brow_R                    # 17-21, outer to inner
    count: 5
    through: [{at: brow_R_outer}, {at: brow_R_mid}, {at: brow_R_inner}]
  - name: brow_L                    # 22-26, inner to outer
    count: 5
    through: [{at: brow_L_inner}, {at: brow_L_mid}, {at: brow_L_outer}]
  - name: nose_bridge               # 27-30, nasion down to the tip
    count: 4
    through: [{at: nasion}, {at: nose_tip}]
  - name: nose_base                 # 31-35, right wing base, subnasale, left wing base
    count: 5
    through:
      - {at: nostril_R, offset: [-0.35, 0.25, -0.1]}
      - {at: subnasale}
      - {at: nostril_L, offset: [0.35, 0.25, -0.1]}
  - name: eye_R_upper               # 36-39: outer corner, upper lid, inner corner
    count: 4
    through: [{at: eye_R_outer}, {at: lid_R_upper}, {at: eye_R_inner}]
  - name: eye_R_lower               # 40-41: lower lid, inner to outer
    count: 2
    ends: false
    through: [{at: eye_R_inner}, {at: lid_R_lower}, {at: eye_R_outer}]
  - name: eye_L_upper               # 42-45: inner corner, upper lid, outer corner
    count: 4
    through: [{at: eye_L_inner}, {at: lid_L_upper}, {at: eye_L_outer}]
  - name: eye_L_lower               # 46-47: lower lid, outer to inner
    count: 2
    ends: false
    through: [{at: eye_L_outer}, {at: lid_L_lower}, {at: eye_L_inner}]
  - name: lips_outer_upper          # 48-54: right corner, upper lip's outer edge, left corner
    count: 7
    through:
      - {at: lip_corner_R}
      - {at: upper_lip_center, offset: [-1.0, 0.35, -0.15]}
      - {at: upper_lip_center, offset: [0, 0.4, 0]}
      - {at: upper_lip_center, offset: [1.0, 0.35, -0.15]}
      - {at: lip_corner_L}
  - name: lips_outer_lower          # 55-59: lower lip's outer edge, left to right
    count: 5
    ends: false
    through:
      - {at: lip_corner_L}
      - {at: lower_lip_center, offset: [1.0, -0.4, -0.2]}
      - {at: lower_lip_center, offset: [0, -0.5, 0]}
      - {at: lower_lip_center, offset: [-1.0, -0.4, -0.2]}
      - {at: lip_corner_R}
  - name: lips_inner_upper          # 60-64: inner corners and the upper lip's inner edge
    count: 5
    through:
      - {at: lip_corner_R, offset: [0.25, 0, 0.05]}
      - {mix: {upper_lip_center: 0.55, lower_lip_center: 0.45}, offset: [0, 0.05, 0]}
      - {at: lip_corner_L, offset: [-0.25, 0, 0.05]}
  - name: lips_inner_lower          # 65-67: the lower lip's inner edge, left to right
    count: 3
    ends: false
    through:
      - {at: lip_corner_L, offset: [-0.25, 0, 0.05]}
      - {mix: {upper_lip_center: 0.45, lower_lip_center: 0.55}, offset: [0, -0.05, 0]}
      - {at: lip_corner_R, offset: [0.25, 0, 0.05]}
