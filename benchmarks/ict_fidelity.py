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
from engine.export.scene_gltf import contractions_for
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
# AUs without an ARKit counterpart, approximated by the shapes that do that motion (for expression recipes)
APPROXIMATE = {"AU25": [("mouthLowerDown_L", 0.4), ("mouthLowerDown_R", 0.4), ("mouthUpperUp_L", 0.2),
                        ("mouthUpperUp_R", 0.2)],
               "AU23": [("mouthPress_L", 1.0), ("mouthPress_R", 1.0)],
               "AU24": [("mouthPress_L", 1.0), ("mouthPress_R", 1.0)],
               "AU27": [("jawOpen", 1.0)], "AU41": [("eyeBlink_L", 0.3), ("eyeBlink_R", 0.3)],
               "AU43": [("eyeBlink_L", 1.0), ("eyeBlink_R", 1.0)]}
FACES = ("joy", "surprise", "sadness", "anger", "fear", "disgust", "contempt")


def arkit_weights(terms: dict[str, float]) -> dict[str, float]:
    """ARKit shape weights for a FACS recipe: an AU without a side drives both sides' shapes.

    A weight is at most 1: ARKit's coefficients are defined on [0, 1] and each shape is sculpted at 1, the apex, so a
    recipe's AU4 1.4 reaches the artist's apex, as it reaches ours (muscles clamp at 1), instead of extrapolating it.
    """
    pairs = dict(PAIRS)
    out: dict[str, float] = {}
    for term, w in terms.items():
        names = [term] if term in pairs or term in APPROXIMATE else [term + "R", term + "L"]
        for name in names:
            shapes = [(pairs[name], 1.0)] if name in pairs else APPROXIMATE.get(name, [])
            for shape, k in shapes:
                out[shape] = out.get(shape, 0.0) + w * k
    return {shape: min(w, 1.0) for shape, w in out.items()}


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
        mesh = scene.mesh
        self.scene = scene
        self.influence = pack(scene.bases, mesh.rest, mesh.triangles, face_normal_sums(mesh.rest, mesh.triangles))
        self.drawn = np.unique(mesh.triangles)

    def displacement(self, terms: dict[str, float], scale: float = 1.0) -> np.ndarray:
        """Every position's displacement (OBJ axes) for FACS terms at ``scale``, clamped as the editor clamps."""
        spec, mesh = self.scene.spec, self.scene.mesh
        values = {name: scale * w for name, w in spec.facs.resolve(terms).items()}
        pos, _ = evaluate(mesh.rest, mesh.normals, self.influence, contractions_for(spec, values))
        return pos - mesh.rest

    def __call__(self, terms: dict[str, float], scale: float = 1.0) -> np.ndarray:
        return self.displacement(terms, scale)[self.drawn]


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


def compare_expressions(fields: Fields, path: Path = DELTAS) -> list[dict]:
    """Each preset of the scene's library against the ARKit shapes driven by the same recipe."""
    deltas = np.load(path)
    rows = []
    for face in FACES:
        expression = fields.scene.spec.facs.expressions.get(face)
        if expression is None:
            continue
        ours = fields(dict(expression.terms))
        target = sum(k * deltas[s].astype(np.float64)[fields.drawn]
                     for s, k in arkit_weights(expression.terms).items())
        rows.append({"expression": face, "cosine": cosine(ours, target),
                     "ratio": float(np.linalg.norm(ours) / np.linalg.norm(target))})
    return rows


def run(scene_path: Path = SCENE) -> tuple[list[dict], list[dict]]:
    """The AU rows and the expression rows of a scene rigged on ICT-FaceKit's neutral mesh."""
    fields = Fields(load_scene(scene_path))
    return compare(fields, load_deltas(fields.drawn)), compare_expressions(fields)


def meets(row: dict) -> tuple[bool, bool]:
    return row["cosine"] >= COSINE_GOAL, RATIO_GOAL[0] <= row["ratio"] <= RATIO_GOAL[1]


def markdown(rows: list[dict], faces: list[dict]) -> str:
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
    out += ["", "## The seven expressions", "",
            "Each preset of `data/facs.yaml` against the ARKit shapes driven by the same recipe (`arkit_weights`: the",
            "AU ↔ shape pairs above; AU23, 25, 27, 41 and 43 through the shapes that do that motion), over the same",
            "parts, at the recipe's own intensities. The sheet `docs/images/expressions_vs_arkit.png`",
            "(`python -m benchmarks.arkit_sheet`) shows them side by side.", "",
            "| expression | cosine | ratio |", "|---|---:|---:|"]
    out += [f"| {f['expression']} | {f['cosine']:.3f} | {f['ratio']:.2f} |" for f in faces]
    return "\n".join(out) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="AU vs ARKit fidelity on ICT-FaceKit")
    ap.add_argument("--no-write", action="store_true", help="print only, do not write docs/fidelity.md")
    ap.add_argument("--scene", type=Path, default=SCENE)
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    rows, faces = run(args.scene)
    text = markdown(rows, faces)
    print(text, end="")
    print(f"({time.perf_counter() - t0:.1f} s)", file=sys.stderr)
    if not args.no_write:
        REPORT.parent.mkdir(parents=True, exist_ok=True)
        REPORT.write_text(text + EXTRA, encoding="utf-8")
    return 0


EXTRA = """
## How the goals are met

The ratio goal is met everywhere: strengths in game/rig/standard.py (and the AU weights in data/facs.yaml where an
AU mixes muscles) are set so that intensity 1.0 moves as far as the artist's shape — but for `AU12` and `AU15`,
set to 1.15: their fields spread wider than the artist's, and at ratio 1 the lip corner, which is what a viewer
reads in a smile or a frown, moved only 0.82 times as far (now about 0.95 times). The cosine goal is a matter of
shape. Until the muscles had `spread` (docs/scene-format.md: the pull blurred along the skin over 0.5–1.5 cm, as
skin is one elastic sheet) seven AUs stayed below it (AU1 0.80, AU6 0.76, AU9 0.82, AU10 0.81, AU15 0.80,
AU16 0.79, AU22 0.83): a Waters cone stops at its edge and the artist's fields fade out over centimetres. Per-muscle
widths chosen by coordinate descent against these shapes, strengths rescaled to ratio 1, and a new placement of
the inner frontalis (a bounded Nelder-Mead search with the spread) lift them to 0.86–0.91. AU4, AU6 and AU12
needed a new kind, and every AU lost the creases its muscles' rims drew:

- `AU4` (brow lowerer, 0.894 before; now 0.974, ratio 1.01). The corrugator and procerus met the goal but
  dragged the whole forehead down, where browDown keeps the forehead and rolls the brow's lower edge down, toward
  the midline and forward over the upper lid, which recedes under it into a fold: the detail a viewer reads as a
  frown (an expression classifier read the baked anger 0.12 without it, 0.28 with browDown's fine part alone
  added, docs/expression-reading.md). AU4 now adds `brow_pads_R/L` (kind `pads`, 16 of radius 1.5 cm per side,
  no spread: 0.5 cm smoothed the forehead but lost the fold): centres picked greedily among skin points within
  3.5 cm of the brow landmarks and the glabella, placed from the nearest brow landmark, moves by ridge least
  squares against browDown minus AU4's muscles. The auto-rigged ICT gets 0.953 (ratio 0.95).
- `AU6` (cheek raiser, 0.77 before; now 0.89, ratio 1.03). cheekSquint lifts the lower lid and the cheek, carries
  the side of the face forward down to the jaw line, draws the lip corner back and out and the side of the head
  around the ear a little down: the orbital orbicularis tightening, and mostly the tissue it pushes ahead of it.
  The rig's orbicularis (a sphincter sector) with the lids reached 0.77; a search over its centre, radii, depth,
  sector, sideways squeeze, push and spread 0.78; the best non-negative mix of every muscle of the rig 0.83, and
  with an ellipsoidal "cheek pad" moved along one direction 0.80–0.86. AU6 now adds `cheek_pads_R/L` (kind `pads`,
  engine/deform/kinds/pads.py, docs/scene-format.md) to the same orbicularis and lids: soft balls of tissue, each
  carried along its own vector, the weight (1 − (d/r)²)² meeting 0 flat at the rim, spread 1 cm along the skin.
  They stand for the malar fat pad and the cheek skin pushed up by the orbital orbicularis, not for a muscle: the
  nasolabial end of the cheek with the lip corner (r 3.5 cm: up, out and back), the lower cheek down to the jaw
  line (r 7 cm: forward) and the side of the head around the ear (r 7 cm: a little down). Their centres and radii
  came from a greedy choice among skin points on a 1 cm grid and radii of 2–10 cm, then a bounded Nelder-Mead
  search (centres within 1.5 cm of the skin, radii at most 7 cm); their moves are least squares against
  cheekSquint minus what the orbicularis and the lids already do, whose AU6 weights are unchanged. So the moves
  are fitted to ICT's shape, not measured anatomy; the L side is the mirror of R, and the rig places the centres
  from the lip corner, eye centre and zygomatic origin and scales radii and moves with the head, so the
  auto-rigged ICT gets 0.88 (ratio 1.07). The fit's cosine with 1, 2, 3, 4 and 5 pads: 0.83, 0.86, 0.89, 0.90,
  0.92; from four on the search puts two pads almost on top of each other with opposite moves (a ring-shaped
  field, moves cancelling), which was not kept. Joy, which fires AU6 at 1.0, went from 0.920 to 0.924 (ratio 1.01
  to 1.06).
- `AU12` (lip corner puller, 0.918/0.915 before; 0.928/0.925 with these pads, ratio 1.15/1.16; the zygomatic's
  smooth edge below took it to 0.939/0.937, the smile's shape after it to 0.959/0.957). The zygomatic moved the
  corner as far as mouthSmile does but left the midline where it was: at both sides' AU12 the upper lip centre
  rose 0.20 cm and the lower 0.00, where the artist's smile carries the whole mouth up into a curve (0.35 and
  0.40 cm, and the chin with it). AU12 now adds `lip_lift_R/L` (kind `pads`, three per side, L the mirror of R,
  moves scaled with the head): the upper lip beside the midline, held from sliding to the smiling side (r 2 cm),
  the lower lip and the chin, lifted and drawn back (r 3 cm), and the upper lip's red down to where the lips
  touch, lifted (r 1.5 cm). Moves by ridge least squares against 1.15 × mouthSmile minus the zygomatic (1.15
  keeps the corner's reach), with the mouth's 20 landmark vertices weighted 20× (cosine 0.929); the fitted pads
  lifted the lower lip through the upper one where they touch (0.3 mm) and closed joy's parted lips at the
  midline from 0.41 cm (the artist's 0.40) to 0.33, so the chin pad and the red's pad were moved down by hand and
  their lifts raised: the lips' 0.6 mm gap at rest keeps 0.24 mm at AU12, joy's opening is 0.39 cm. The lip
  centres now rise 0.39 and 0.34 cm (111 % and 85 % of the artist's), the corner (−0.76, 1.01, −0.77) against
  (−0.71, 1.05, −0.91), as before; the auto-rigged ICT gets 0.924/0.922 (ratio 1.24/1.23).
- The smile's shape (AU12 0.939/0.937 → 0.959/0.957, ratio 1.09 → 1.03; joy 0.937 → 0.951). With the creases
  gone (below) the field matched mouthSmile in each region at the scale of its motion (lips 0.985, the fold 0.987),
  but not at the scale shading shows: in the band between the field and its 20-step umbrella smoothing, our cheek
  had cosine −0.10 with the artist's and 0.33 of its amplitude, the fold 0.51 of it. The artist's smile pushes the
  cheek lateral to the nasolabial line up, out and forward into a round, deepens the fold down to the lip corner
  and curves the lip line up. AU12 now adds `smile_pads_R/L` (kind `pads`, 12 per side, radii 0.8–2.5 cm, no
  spread: it blurred the fold), placed from the cheek, nostril, lip corner and lip centre landmarks: centres
  chosen greedily among skin points within 3.5 cm of them, moves by ridge least squares (λ 1e-3) against
  mouthSmile minus the rest of AU12, on a target that weighs the band's normal part 8× and the lips, fold and
  cheek 3×. The band's cosine went to 0.80 (cheek 0.95, fold 0.95, lips 0.80), and an expression classifier reads
  the baked joy 0.91 happy (0.64 before; the artist's 0.98). The lips still do not touch at AU12 (the inner
  gaps 0.035 / 0.064 / 0.035 cm, the artist's 0.051 / 0.083 / 0.051). A 16-pad fit matched the field a little
  better (0.961) but read worse, so 12 were kept. The auto-rigged ICT gets 0.955/0.953 (ratio 1.07/1.08).
- The smile's shading (#14). The renderer turns each normal to first order in the contractions (the derivative
  at rest, engine/deform/influence.py), which drew our cheek's round flatter than its field: ICT's hand-rig joy
  read 0.61 (3 yaws x 27 crops) with those normals and 0.84 with the same positions' exact normals. The artist's
  joy through first-order normals still reads 0.94: its cheek turns 28° (ours 22°), the fold beside the nose wing
  10° (ours 6°). Six more smile pads per side (18 in all, radii 1.2–1.8 cm, placed from the nostril and lip
  corner) were fitted to mouthSmile minus AU12 plus 3x the first-order normal change against mouthSmile's exact
  normal turn, on the cheek and fold beyond 1.2 cm of the lips: AU12 0.959/0.957 (ratio 1.04/1.04), the
  auto-rigged ICT 0.955/0.953 (1.09/1.11); live joy 0.65 -> 0.87 on the hand rig, 0.89 -> 0.96 auto, the default
  head 0.75 -> 0.72. Two of the pads, 0.3 cm apart beside the lip corner, carry the corner's crease and move the
  corner 5 % further (at the landmarks AU12 0.95 -> 1.00 of the artist's on ICT); held still there the fit read
  0.76. Fitting the displacement alone (12 more pads) read 0.62. The renderer now draws the deformed triangles'
  own normals (shaders/normals_tf.vert; first-order ones were off by up to 71° where the jaw opens): live joy
  0.87 -> 0.93 on the hand rig, 0.96 -> 0.98 auto, with the same pads.
- `AU26` (jaw drop, 0.966 before; now 0.971, ratio 0.92). The lip corners dropped 0.63 times as far as the lower
  lip (2.10 against 3.31 cm), the artist's 0.37 times (1.31 against 3.51): the modiolus holds the corner between
  the lips, so jawOpen opens an oval and dips the upper lip beside the corners (0.7–0.8 cm). `lips_part`'s `soft`
  (the width of the change from the lower lip's turn to the upper lip's none at the corners) went from 0.2 to 0.8
  mouth half-widths: the corners now drop 0.48 times the lower lip (1.60 cm; AU27 0.49 times), the upper lip
  beside them dips, and the lower lip centre drops as before. A corner-holding pad (a ball lifting the corner up
  and in) was tried first and gave 0.970, but a ball lifts both lips alike, so the upper lip's corners rose into
  horns instead of dipping.
- Creases where the artist has none. The whole-field cosine cannot see a rim, but a viewer (and an expression
  classifier, docs/expression-reading.md) reads one: baked into the mesh and rendered with exact normals, the
  zygomatic major's Waters cone (`edge: linear`, the weight meeting 0 at a slope) drew a line from the nose wing up
  across the cheek to the temple, the lower lid's reach an arc under each eye, the outer frontalis' outline a ridge
  above the brow. Joy smoothed along the skin (20 umbrella steps) read 0.79 happy where it read 0.30. The
  zygomatic is now `edge: smooth` with `spread: 0.5` (its angle, falloffs and strength re-fitted by Nelder-Mead on
  AU12's cosine plus half of joy's, the lip corner kept at ≥ 0.95 of the artist's travel: AU12 0.928 → 0.939,
  ratio 1.15 → 1.09), the lower lids `spread: 1` (AU7 0.854 → 0.870; their margin now rises 0.92 times the
  artist's in AU7, 1.18 before), the outer frontalis spread 1 (AU2 0.909 → 0.915). The upper lid cannot be
  spread: it would no longer close (the blink gap 0.065 → 0.17 cm at 0.5).

## Expression recipes and AU24

The expression table above drives ARKit with the same recipe through `arkit_weights`. `AU24` (lip pressor) is
ICT's `mouthPress` (the lower lip pressed up into the upper one): it used to fire the orbicularis-oris pucker
(cosine 0.59 against mouthPress) and now the mentalis with a little buccinator (0.79, ratio 0.99), which took
anger from 0.83 to 0.88 and gave the pressed lips of anger's pressed-lip prototype. `AU23` (lip tightener) has no
ARKit shape and is compared with mouthPress as the nearest motion. Anger is now EMFACS' open prototype
(4+5+7+10+23+25, data/facs.yaml says why), which uses AU23 but no AU24.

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
  `AU26` fires jaw and lips_part at 0.6 and `AU27` at 1.0 (the jaw turns 36° at 1.0; jawOpen is ≈ 22°). The
  change from one lip to the other is wide at the corners (`soft` 0.8), so the corners drop about half as far
  as the lower lip (AU26 above).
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
