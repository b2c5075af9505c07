"""How close do our action units come to ICT-FaceKit's ARKit shapes? (python -m benchmarks.ict_fidelity)

For every AU with an ARKit counterpart the AU is applied at intensity 1.0, with no fitted scale, and its
displacement field over every drawn part (skin, back of the head, teeth and gums, eyes, lashes) is compared
with the ARKit delta: the cosine similarity of the two fields (3·N vectors) and the magnitude ratio
‖ours‖ / ‖ARKit‖. The goals are cosine ≥ 0.85 and a ratio in [0.8, 1.25]. As an extra column the intensity that
fits the ARKit shape best (bounded 1-D least squares; nonlinear only where the AU drives a rotation) is kept,
with the cosine there. Positions compare directly: MeshData.rest is indexed by the OBJ's v lines, as the deltas
are. Writes docs/fidelity.md (``--no-write`` to only print).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
from scipy.optimize import minimize_scalar

from engine.deform.evaluate import evaluate
from engine.deform.influence import pack
from engine.geometry.mesh import face_normal_sums
from engine.scene.build import Scene, load_scene

ROOT = Path(__file__).resolve().parents[1]
SCENE = ROOT / "tests" / "scenes" / "ict.yaml"
DELTAS = ROOT.parent / "shared" / "data" / "ict_facekit" / "ict_expression_deltas_f16.npz"
REPORT = ROOT / "docs" / "fidelity.md"
COSINE_GOAL = 0.85
RATIO_GOAL = (0.8, 1.25)

# (our term, ARKit shape). ICT splits browInnerUp into _L/_R; ARKit _L/_R are the person's left/right.
PAIRS = [
    ("AU1R", "browInnerUp_R"), ("AU1L", "browInnerUp_L"),
    ("AU2R", "browOuterUp_R"), ("AU2L", "browOuterUp_L"),
    ("AU4R", "browDown_R"), ("AU4L", "browDown_L"),
    ("AU5R", "eyeWide_R"), ("AU5L", "eyeWide_L"),
    ("AU6R", "cheekSquint_R"), ("AU6L", "cheekSquint_L"),
    ("AU7R", "eyeSquint_R"), ("AU7L", "eyeSquint_L"),
    ("AU9R", "noseSneer_R"), ("AU9L", "noseSneer_L"),
    ("AU10R", "mouthUpperUp_R"), ("AU10L", "mouthUpperUp_L"),
    ("AU12R", "mouthSmile_R"), ("AU12L", "mouthSmile_L"),
    ("AU14R", "mouthDimple_R"), ("AU14L", "mouthDimple_L"),
    ("AU15R", "mouthFrown_R"), ("AU15L", "mouthFrown_L"),
    ("AU16R", "mouthLowerDown_R"), ("AU16L", "mouthLowerDown_L"),
    ("AU17", "mouthShrugLower"),
    ("AU18", "mouthPucker"),
    ("AU20R", "mouthStretch_R"), ("AU20L", "mouthStretch_L"),
    ("AU22", "mouthFunnel"),
    ("AU26", "jawOpen"),
    ("AU45R", "eyeBlink_R"), ("AU45L", "eyeBlink_L"),
]


def fit(field, target: np.ndarray) -> tuple[float, np.ndarray]:
    """The smallest intensity in [0, 3] minimising ‖field(s) − target‖², and the field there.

    A coarse scan first: contractions clip at their range, so the error is flat past saturation and the
    smallest minimiser is the meaningful one; then a bounded refinement around it."""
    def err(s: float) -> float:
        return float(np.sum((field(s) - target) ** 2))

    grid = np.linspace(0.0, 3.0, 31)
    errors = [err(s) for s in grid]
    best = int(np.argmin(np.round(errors, 9)))
    lo, hi = grid[max(best - 1, 0)], grid[min(best + 1, len(grid) - 1)]
    res = minimize_scalar(err, bounds=(lo, hi), method="bounded", options={"xatol": 1e-4})
    s = float(res.x) if res.fun < errors[best] else float(grid[best])
    return s, field(s)


def cosine(a: np.ndarray, b: np.ndarray) -> float:
    a, b = a.ravel(), b.ravel()
    return float(a @ b / max(np.linalg.norm(a) * np.linalg.norm(b), 1e-30))


class Fields:
    """Displacement fields of a built scene over its drawn positions, for any FACS terms."""

    def __init__(self, scene: Scene):
        mesh, spec = scene.mesh, scene.spec
        self.scene = scene
        self.influence = pack(scene.bases, mesh.rest, mesh.triangles, face_normal_sums(mesh.rest, mesh.triangles))
        self.slots = {d.name: i for i, d in enumerate(spec.deformers)}
        self.ranges = np.array([d.range for d in spec.deformers])
        self.drawn = np.unique(mesh.triangles)

    def __call__(self, terms: dict[str, float], scale: float = 1.0) -> np.ndarray:
        mesh = self.scene.mesh
        c = np.zeros(len(self.slots))
        for name, w in self.scene.spec.facs.resolve(terms).items():
            c[self.slots[name]] += scale * w
        c = np.clip(c, self.ranges[:, 0], self.ranges[:, 1])
        pos, _ = evaluate(mesh.rest, mesh.normals, self.influence, c)
        return (pos - mesh.rest)[self.drawn]


def load_deltas(drawn: np.ndarray, path: Path = DELTAS) -> dict[str, np.ndarray]:
    deltas = np.load(path)
    return {arkit: deltas[arkit].astype(np.float64)[drawn] for _, arkit in PAIRS}


def compare(fields: Fields, targets: dict[str, np.ndarray], pairs=PAIRS, with_fit: bool = True) -> list[dict]:
    rows = []
    for term, arkit in pairs:
        target = targets[arkit]
        ours = fields({term: 1.0})
        norm_t = float(np.linalg.norm(target))
        row = {"au": term, "arkit": arkit, "cosine": cosine(ours, target),
               "ratio": float(np.linalg.norm(ours)) / norm_t,
               "max_cm": float(np.linalg.norm(target, axis=1).max())}
        if with_fit:
            s, at_fit = fit(lambda s, term=term: fields({term: s}), target)
            row |= {"intensity": s, "fit_cosine": cosine(at_fit, target)}
        rows.append(row)
    return rows


def run(scene_path: Path = SCENE) -> list[dict]:
    fields = Fields(load_scene(scene_path))
    return compare(fields, load_deltas(fields.drawn))


def meets(row: dict) -> tuple[bool, bool]:
    return row["cosine"] >= COSINE_GOAL, RATIO_GOAL[0] <= row["ratio"] <= RATIO_GOAL[1]


def markdown(rows: list[dict]) -> str:
    goals = [meets(r) for r in rows]
    cos_met = sum(c for c, _ in goals)
    ratio_met = sum(m for _, m in goals)
    both = sum(c and m for c, m in goals)
    lo, hi = RATIO_GOAL
    out = [
        "# Fidelity against ICT-FaceKit's ARKit shapes",
        "",
        "Generated by `python -m benchmarks.ict_fidelity` (scene `tests/scenes/ict.yaml`, AU library",
        "`data/facs.yaml`). Each action unit is applied at **intensity 1.0, with no fitted scale**, and its",
        "displacement field over every drawn part (skin, back of the head, teeth and gums, eyeballs, lashes: "
        "all 3 components",
        "of every position) is compared with the ARKit shape: *cosine* is the cosine similarity of the two fields,",
        "*ratio* is ‖ours‖ / ‖ARKit‖. The extra columns give the intensity that would fit the ARKit shape best",
        "(least squares) and the cosine there; *max* is the largest ARKit displacement in cm.",
        "",
        f"Goals: cosine ≥ {COSINE_GOAL} (met by {cos_met} of {len(rows)}), ratio in [{lo}, {hi}] "
        f"(met by {ratio_met} of {len(rows)}); both: {both} of {len(rows)}.",
        "",
        f"| AU | ARKit | cosine | ratio | cos ≥ {COSINE_GOAL} | ratio in [{lo}, {hi}] | fitted intensity | "
        "cosine at fit | max (cm) |",
        "|---|---|---:|---:|:---:|:---:|---:|---:|---:|",
    ]
    for r, (c, m) in zip(rows, goals, strict=True):
        out.append(f"| {r['au']} | {r['arkit']} | {r['cosine']:.3f} | {r['ratio']:.2f} | {'✓' if c else '✗'} | "
                   f"{'✓' if m else '✗'} | {r['intensity']:.2f} | {r['fit_cosine']:.3f} | {r['max_cm']:.2f} |")
    return "\n".join(out) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="AU vs ARKit fidelity on ICT-FaceKit")
    ap.add_argument("--no-write", action="store_true", help="print only, do not write docs/fidelity.md")
    ap.add_argument("--scene", type=Path, default=SCENE)
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    rows = run(args.scene)
    text = markdown(rows)
    print(text, end="")
    print(f"({time.perf_counter() - t0:.1f} s)", file=sys.stderr)
    if not args.no_write:
        REPORT.parent.mkdir(parents=True, exist_ok=True)
        REPORT.write_text(text + EXTRA, encoding="utf-8")
    return 0


EXTRA = """
## Which goals are not met, and why

The ratio goal is met everywhere: strengths in game/rig/standard.py (and the AU weights in data/facs.yaml where an
AU mixes muscles) are set so that intensity 1.0 moves as far as the artist's shape. The cosine goal is a matter of
shape. Until the muscles had `spread` (docs/scene-format.md: the pull blurred along the skin over 0.5–1.5 cm, as
skin is one elastic sheet) seven AUs stayed below it (AU1 0.80, AU6 0.76, AU9 0.82, AU10 0.81, AU15 0.80,
AU16 0.79, AU22 0.83): a Waters cone stops at its edge and the artist's fields fade out over centimetres. Per-muscle
widths chosen by coordinate descent against these shapes, strengths rescaled to ratio 1, and a new placement of
the inner frontalis (a bounded Nelder-Mead search with the spread) lift them to 0.86–0.91. One AU stays below:

- `AU6` (≈0.77): cheekSquint lifts the cheek to the jaw line and lowers the brow a little; the orbital
  orbicularis is a sphincter sector, and with the lids it reaches 0.77; a search over its centre, radii, depth,
  sector, sideways squeeze, push and spread gets 0.78, and the best non-negative mix of every muscle of the rig
  (spread or not) and the lids 0.83. The field needs a muscle shape the rig does not have (a broad cheek pad
  pushed up by the orbicularis, not squeezed toward a centre).

## Lids, lashes and lips

- The eyelid muscles include the lash object (`M_EyeLashes`), and the upper lid's weights reach far enough
  (`shell` 2.1 radii, `margin` 45°, `width` 2.6 cm) for the whole upper lash row to turn with the lid: the lashes
  carry most of eyeBlink's motion, which is why blink was at 0.47 before. The lids rotate about the eyeball
  centre, so they close (AU43/45: the upper margin is carried 14 % past a point just above the lower lid's)
  without entering the eyeball where the weight is 1. Where it is partial (the lid's inner surface just before
  the margin) a weighted rotation alone would move along the chord and cut inward (22 lid-skin vertices per eye,
  up to 0.45 mm inside); eyelids are *arc* rotations (engine/deform/basis.py `arc_push`: a radial push linear in
  the versine, so the GPU, the twin and glTF carry it), which keep partly weighted points at their distance from
  the eye centre: 2 vertices per eye remain 0.085 mm inside, where the upper and lower lids' turns add up.
  `AU5` is `lid_upper` at −0.27: the same wide lid weights open it as far as eyeWide.
- Lips part: `lips_part` (kind `lip_part`, engine/face/kinds/lip_part.py) turns the lower lip about the jaw
  hinge with the weight the jaw's plane weight leaves out where the lips touch, found by distance along the
  surface from a point on each lip, and moves the lower teeth, gums and tongue rigidly (a plane through the hinge
  cannot split ICT's teeth: the upper incisors reach below the lower ones' tips). `AU25` fires it alone (0.12),
  `AU26` fires jaw and lips_part at 0.6 and `AU27` at 1.0 (the jaw turns 36° at 1.0; jawOpen is ≈ 22°).
- The ICT eyeballs do not move in `eyeLook*`, so gaze (AU61–64) has no counterpart here.

## Where the placement is anatomy and where it is only a direction field

Placements were found by bounded Nelder-Mead searches against these shapes (game/rig/standard.py records
them). Where the search was bounded to anatomical regions the muscle sits where the real one does:

- `levator_labii`: origin on the infraorbital margin below the eye, insertion in the upper lip lateral to the
  philtrum (a search that let the origin move onto the eyeball gained 0.01 and was not kept).
- `depressor_labii`: origin on the mandible's lower border lateral to the symphysis, insertion in the lower lip.
- `lid_lower`: a rotation about the eyeball centre whose axis is tilted from the right axis toward up, so the
  lower lid and the skin below it rise toward the medial canthus; it reaches 120° beyond the margin, i.e. into the
  upper cheek. Its angle is half the one that would close it onto the upper lid (`overshoot` 0.5): eyeSquint
  raises the lower lid only a little.
- `orbicularis_oculi` (AU6): the orbital ring's lower part as a sphincter sector centred 2 cm lateral of the eye
  centre, with `sideways: 0.02` (the arc below the eye mostly rises as it shortens) and `profile: smooth`. Its
  ellipse is 21 cm tall, far beyond the real muscle, because ARKit's cheekSquint lifts the whole cheek down to the
  jaw line: the lower part of that ellipse stands for passive tissue pushed up, not muscle.
- `mentalis` (AU17) is not a Waters cone: a cone from its real origin (the incisive fossa) opens downward and
  cannot reach the lower lip, which mouthShrugLower pushes up and forward. It is the lower half of an ellipse
  around the mouth centre squeezed upward (`sideways: 0`, with `protrude`); AU17 adds zygomatic minor at 0.25,
  since the shrug also lifts the upper lip a little.

Off-anatomy, as direction fields (the skin moves toward a point), not muscles with bone origins: the
`corrugator` attachments lie 5–7 cm in front of the face (glabella + (±4.3, −6.8, 7.2) cm), the `levator_nasi`
attachments about 3 cm in front of the forehead skin above the inner canthus, and `lips_pucker`'s ellipse is
18 cm wide (the pucker gathers the cheeks toward the mouth). The MakeHuman scene (tests/scenes/makehuman.yaml)
places its corrugator and levator_nasi on the bone instead, tuned by eye rather than against ARKit.
"""


if __name__ == "__main__":
    raise SystemExit(main())
