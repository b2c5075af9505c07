# Lee Perry-Smith scan (CC BY 3.0, see ../shared/data/lee_perry_smith/ATTRIBUTION.txt); arbitrary units,
# +Y up, +Z front; eyes closed, no eyeballs or mouth interior.
mesh:
  obj: ../../../shared/data/lee_perry_smith/LeePerrySmith.obj
  up: +y
  front: +z
camera:
  target: [0, 0.9, 0]
  distance: 1.1
zones:
  - name: brow_R
    shape: rectangle
    corners: [[-1.9, 1.95, 1.2], [-0.45, 1.95, 1.2], [-0.45, 2.7, 2.6], [-1.9, 2.7, 2.6]]
    keys: {increase: Q, decrease: A}
    range: [-0.4, 0.4]
  - name: brow_inner
    shape: rectangle
    corners: [[-0.45, 1.85, 1.6], [0.45, 1.85, 1.6], [0.45, 2.6, 2.7], [-0.45, 2.6, 2.7]]
    keys: {increase: W, decrease: S}
    range: [-0.4, 0.4]
  - name: brow_L
    shape: rectangle
    corners: [[0.45, 1.95, 1.2], [1.9, 1.95, 1.2], [1.9, 2.7, 2.6], [0.45, 2.7, 2.6]]
    keys: {increase: E, decrease: D}
    range: [-0.4, 0.4]
  - name: lip_corner_R
    shape: triangle
    corners: [[-0.2, 0.35, 2.9], [-1.3, 0.95, 1.0], [-1.3, -0.25, 1.0]]
    keys: {increase: R, decrease: F}
    range: [-0.3, 0.3]
  - name: lip_corner_L
    shape: triangle
    corners: [[0.2, 0.35, 2.9], [1.3, 0.95, 1.0], [1.3, -0.25, 1.0]]
    keys: {increase: T, decrease: G}
    range: [-0.3, 0.3]
