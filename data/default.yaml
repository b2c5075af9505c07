# mimika's bundled scene: the generated parametric head (data/head, `mimika head` rebuilds it) with the
# thesis' five zones. Every point is a landmark plus an offset in cm, so the zones follow the face when
# data/head/params.yaml changes. See docs/scene-format.md for every key.
mesh:
  obj: head/head.obj
  up: +y
  front: +z
  units: cm
  draw: [skin, eye_L, eye_R, mouth]
  select: [skin]
landmarks: head/landmarks.yaml
camera:
  distance: 1.35
  target: {at: nasion, offset: [0, -2.5, -8]}

zones:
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
