"""Lip-sync accuracy of ``mimika say`` (run: python -m benchmarks.speech [--quick] [--images]).

Prints markdown tables (docs/speech.md keeps the latest):
- text timing: each phoneme's start in the face's timeline against espeak-ng's own event position (by
  construction the same samples), and the frame-rate rounding of a start to the nearest frame at 30 fps;
- alignment: synthesise sentences whose phoneme timing is known, align the WAV with PocketSphinx (with the
  transcript), and compare phoneme onsets of matching visemes (mean and 95th percentile, ms; goal ≤ 50 ms mean);
- bilabial closure: for every p/b/m, at the frame nearest its middle, the distance between the upper and the
  lower lip landmark vertices (numpy twin engine.deform.evaluate) against the rest pose; closed when it is no
  wider than at rest plus 0.3 mm. On the default head and the rigged real heads (ICT-FaceKit, MakeHuman).
``--images`` writes docs/images/speech_envelope.png (mouth opening vs the audio's loudness over a sentence) and
docs/images/speech_strip.png (frames of a sentence).
"""

from __future__ import annotations

import argparse
import difflib
import time
from pathlib import Path

import numpy as np

from engine.gl.context import use_headless

use_headless(True)  # before any pyglet.gl import: the pictures render offscreen (EGL)

from benchmarks.harness import Goal, Section, Table  # noqa: E402
from engine.deform.evaluate import evaluate_positions  # noqa: E402
from engine.export.morph import scene_influence  # noqa: E402
from engine.export.scene_gltf import contractions_for  # noqa: E402
from engine.face.speech import Phone  # noqa: E402
from engine.face.visemes import SILENCE, VisemeLibrary  # noqa: E402
from engine.scene.build import Scene, load_scene  # noqa: E402
from game.speech import track  # noqa: E402
from game.speech.espeak import synthesize  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
HEADS = {"default": ROOT / "data" / "default.yaml", "ICT-FaceKit": ROOT / "tests" / "scenes" / "ict.yaml",
         "MakeHuman": ROOT / "tests" / "scenes" / "makehuman.yaml"}
SENTENCES = [
    "Hello world, my name is Bob and I am a happy papa.",
    "The quick brown fox jumps over the lazy dog.",
    "She sells sea shells by the sea shore.",
    "Peter Piper picked a peck of pickled peppers.",
    "Maybe my mother remembers the bumblebee.",
    "We will meet at the museum by the bridge at nine.",
]
FPS = 30.0
EMOTIONS: list[dict[str, float]] = [{}, {"joy": 0.7}, {"surprise": 0.5}]
STRIP_SENTENCE = "Hi Bob, how are you?"
CLOSED_MM = 0.3
UNIT_MM = {"mm": 1.0, "cm": 10.0, "dm": 100.0, "m": 1000.0}


def text_timing(speech, phones: list[Phone], fps: float = FPS) -> tuple[float, float]:
    """(max |face start − the event's audio_position| ms, mean frame rounding of the starts ms)."""
    position = {e.time: e.position for e in speech.phonemes}
    starts = np.array([p.start for p in phones])
    exact = float(max(abs(position[p.start] - p.start) for p in phones) * 1000.0)
    rounding = float(np.mean(np.abs(np.round(starts * fps) / fps - starts)) * 1000.0)
    return exact, rounding


def onset_errors(truth: list[Phone], aligned: list[Phone]) -> np.ndarray:
    """Onset difference aligned − truth (ms) of phones matched by viseme sequence (difflib), silences left out."""
    a = [p for p in truth if p.viseme != SILENCE]
    b = [p for p in aligned if p.viseme != SILENCE]
    matcher = difflib.SequenceMatcher(a=[p.viseme for p in a], b=[p.viseme for p in b], autojunk=False)
    out = []
    for block in matcher.get_matching_blocks():
        for k in range(block.size):
            out.append((b[block.b + k].start - a[block.a + k].start) * 1000.0)
    return np.array(out)


def lip_vertices(scene: Scene) -> tuple[int, int]:
    marks = scene.spec.landmarks
    rest = scene.mesh.rest
    skin = scene.mesh.positions_of(scene.spec.select) if scene.spec.select else np.arange(len(rest))
    out = []
    for name in ("upper_lip_center", "lower_lip_center"):
        p = np.asarray(marks[name])
        out.append(int(skin[np.argmin(np.linalg.norm(rest[skin] - p, axis=1))]))
    return out[0], out[1]


def lip_openings(scene: Scene, frames: list[dict[str, float]]) -> np.ndarray:
    """Upper-to-lower lip landmark distance minus the rest distance, in mm, per face."""
    influence = scene_influence(scene)
    up, low = lip_vertices(scene)
    rest = scene.mesh.rest
    base = np.linalg.norm(rest[up] - rest[low])
    mm = UNIT_MM.get(scene.spec.units or "cm", 10.0)
    out = []
    for values in frames:
        pos = evaluate_positions(rest, influence, contractions_for(scene.spec, values))
        out.append((np.linalg.norm(pos[up] - pos[low]) - base) * mm)
    return np.array(out)


def closures(scene: Scene, lib: VisemeLibrary, sentences: list[str], emotion: dict[str, float] | None = None
             ) -> np.ndarray:
    """Lip opening (mm) at the frame nearest the middle of every bilabial of the sentences, spoken with an
    ``emotion`` (face terms) mixed in."""
    base = scene.spec.facs.resolve(emotion) if emotion else None
    out = []
    for text in sentences:
        speech = synthesize(text)
        phones = track.phones_from_speech(speech, lib)
        tl = track.timeline(phones, lib, FPS, speech.duration, base)
        frames = [tl.keys[min(int(round(p.centre * FPS)), len(tl.keys) - 1)].values
                  for p in phones if lib.visemes[p.viseme].closure]
        out.extend(lip_openings(scene, frames))
    return np.array(out)


def envelope_picture(scene: Scene, lib: VisemeLibrary, text: str, out: Path) -> None:
    from PIL import Image, ImageDraw, ImageFont

    from game.speech.audio import envelope

    try:
        font = ImageFont.truetype("DejaVuSans.ttf", 11)
    except OSError:
        font = ImageFont.load_default()
    speech = synthesize(text)
    phones = track.phones_from_speech(speech, lib)
    tl = track.timeline(phones, lib, FPS, speech.duration)
    times = np.array([k.time for k in tl.keys])
    opening = lip_openings(scene, [k.values for k in tl.keys])
    loud = envelope(speech.samples, speech.rate, times)
    w, h, pad = 1000, 300, 40
    img = Image.new("RGB", (w, h), "white")
    d = ImageDraw.Draw(img)
    span = max(times[-1], 1e-6)
    x = pad + (w - 2 * pad) * times / span
    top = max(opening.max(), 1.0)
    y_open = h - pad - (h - 2 * pad) * np.clip(opening, 0, None) / top
    y_loud = h - pad - (h - 2 * pad) * loud
    for p in phones:
        if p.viseme != SILENCE:
            xp = pad + (w - 2 * pad) * p.start / span
            d.line([(xp, h - pad), (xp, h - pad + 6)], fill=(150, 150, 150))
            d.text((xp + 1, h - pad + 6), p.viseme, fill=(110, 110, 110), font=font)
    for p in phones:
        if lib.visemes[p.viseme].closure:
            xp = pad + (w - 2 * pad) * p.centre / span
            d.line([(xp, pad), (xp, h - pad)], fill=(230, 200, 200))
    d.line(list(zip(x, y_loud, strict=True)), fill=(90, 130, 220), width=2)
    d.line(list(zip(x, y_open, strict=True)), fill=(200, 60, 40), width=3)
    d.line([(pad, h - pad), (w - pad, h - pad)], fill="black")
    d.text((pad, 8), f'"{text}"  red: lip opening (0 to {top:.1f} mm), blue: audio loudness (RMS), '
                     "pink: middle of p/b/m", fill="black", font=font)
    img.save(out)


def _labelled_sheet(frames: list[np.ndarray], labels: list[str], out: Path, cols: int = 12) -> None:
    from PIL import Image, ImageDraw, ImageFont

    try:
        font = ImageFont.truetype("DejaVuSans.ttf", 11)  # fonts-dejavu-core (dev.sh): draws IPA
    except OSError:
        font = ImageFont.load_default()
    h, w = frames[0].shape[:2]
    rows = (len(frames) + cols - 1) // cols
    sheet = Image.new("RGB", (w * cols, (h + 16) * rows), "white")
    draw = ImageDraw.Draw(sheet)
    for i, (frame, label) in enumerate(zip(frames, labels, strict=True)):
        x, y = (i % cols) * w, (i // cols) * (h + 16)
        sheet.paste(Image.fromarray(np.ascontiguousarray(frame[..., :3])), (x, y))
        draw.text((x + 4, y + h + 2), label, fill="black", font=font)
    sheet.save(out)


def render_faces(scene: Scene, faces: list[dict[str, float]], size: int = 160, target: str = "mouth_center",
                 distance: float = 0.45) -> list[np.ndarray]:
    """One frame per face (deformer contractions), through the real renderer (headless EGL)."""
    from engine.ecs.runtime import make_app
    from engine.ecs.world import camera
    from engine.face.animation import Key, Timeline
    from engine.gl.context import create_window
    from engine.gl.systems import add_gl_systems
    from game.animate import Shot, animation_frames

    names = list(dict.fromkeys(n for f in faces for n in f))
    tl = Timeline([Key(float(i), dict(f), "step", 0) for i, f in enumerate(faces)], 1.0, float(len(faces) - 1),
                  names)
    window = create_window(16, 16, visible=False, samples=0)
    try:
        app = make_app(scene)
        add_gl_systems(app)
        cam = camera()
        cam.target = np.asarray(scene.spec.landmarks[target], dtype=np.float64)
        cam.distance = distance
        frames = list(animation_frames(app, Shot(tl, 1.0, False), (size, size), 4))
        app.stop()
    finally:
        window.close()
    return frames


def viseme_sheet(scene: Scene, lib: VisemeLibrary, out: Path) -> None:
    """Every viseme at full strength, jaw and lips together."""
    faces = []
    for v in lib.visemes.values():
        face: dict[str, float] = {}
        for targets in v.targets.values():
            for n, x in targets.items():
                face[n] = face.get(n, 0.0) + x
        faces.append(face)
    _labelled_sheet(render_faces(scene, faces), [f"{v.name}: {v.title.split(',')[0]}" for v in lib.visemes.values()],
                    out, cols=8)


def sentence_strip(scene: Scene, lib: VisemeLibrary, text: str, out: Path, step: int = 2) -> None:
    """Every ``step``-th frame of a sentence at 30 fps, each labelled with the phoneme sounding then."""
    speech = synthesize(text)
    phones = track.phones_from_speech(speech, lib)
    tl = track.timeline(phones, lib, FPS, speech.duration)
    keys = tl.keys[::step]
    labels = []
    for k in keys:
        now = next((p for p in phones if p.start <= k.time < p.end), None)
        labels.append(f"{k.time:.2f} {now.label if now and now.label else '-'} {now.viseme if now else ''}")
    _labelled_sheet(render_faces(scene, [k.values for k in keys]), labels, out)


def run(quick: bool = False) -> Section:
    """The figure as a benchmarks Section (``python -m benchmarks`` can list it like its others)."""
    from game.speech.align import align

    sentences = SENTENCES[:2] if quick else SENTENCES
    default = load_scene(HEADS["default"])
    lib = VisemeLibrary.load(track.DEFAULT_VISEMES, default.spec.facs)
    exact, rounding, errors = [], [], []
    for text in sentences:
        speech = synthesize(text)
        phones = track.phones_from_speech(speech, lib)
        e, r = text_timing(speech, phones)
        exact.append(e)
        rounding.append(r)
        errors.append(onset_errors(phones, align(speech.samples, speech.rate, lib, text)))
    signed = np.concatenate(errors)
    err = np.abs(signed)
    timing = Table(["measure", "value", "goal"], [
        [f"text: face start vs espeak-ng event (max, {len(sentences)} sentences)", f"{max(exact):.2f} ms", "≤ 10 ms"],
        [f"text: rounding to the nearest frame at {FPS:g} fps (mean)", f"{np.mean(rounding):.1f} ms", "—"],
        [f"recording: PocketSphinx onset error, {len(err)} phonemes (mean)", f"{err.mean():.1f} ms", "≤ 50 ms"],
        ["recording: onset error (95th percentile)", f"{np.percentile(err, 95):.1f} ms", "—"],
        ["recording: bias (mean of aligned − true; negative: early)", f"{signed.mean():+.1f} ms", "—"],
    ], "Timing")
    closure = Table(["head", "bilabials", "closed", "widest opening at a closure", "time"], [],
                    "Bilabial closure (p, b, m)")
    all_closed = True
    for name, path in HEADS.items():
        if quick and name != "default":
            continue
        if not path.exists() or (name != "default" and not (ROOT.parent / "shared").exists()):
            closure.rows.append([name, "—", "not found", "", ""])
            continue
        scene = default if name == "default" else load_scene(path)
        head_lib = lib if name == "default" else VisemeLibrary.load(track.DEFAULT_VISEMES, scene.spec.facs)
        for emotion in EMOTIONS:
            t = time.perf_counter()
            gaps = closures(scene, head_lib, sentences, emotion)
            closed = int((gaps <= CLOSED_MM).sum())
            all_closed &= closed == len(gaps)
            label = name + (" + " + ", ".join(f"{k} {v:g}" for k, v in emotion.items()) if emotion else "")
            closure.rows.append([label, str(len(gaps)), f"{closed} ({100.0 * closed / max(len(gaps), 1):.0f} %)",
                                 f"{gaps.max():+.2f} mm", f"{time.perf_counter() - t:.1f} s"])
    goals = [Goal("text timing", "≤ 10 ms", f"{max(exact):.2f} ms", max(exact) <= 10.0),
             Goal("recording alignment (mean)", "≤ 50 ms", f"{err.mean():.1f} ms", err.mean() <= 50.0),
             Goal("bilabial closure", "100 % of p/b/m", "all closed" if all_closed else "some open", all_closed)]
    return Section("Lip sync (mimika say)", __doc__.split("\n\n")[0], [timing, closure], goals)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="two sentences, the default head only")
    ap.add_argument("--images", action="store_true", help="write docs/images/speech_envelope.png, speech_strip.png "
                                                          "and visemes_default.png")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    print(run(args.quick).markdown())
    if args.images:
        default = load_scene(HEADS["default"])
        lib = VisemeLibrary.load(track.DEFAULT_VISEMES, default.spec.facs)
        images = ROOT / "docs" / "images"
        envelope_picture(default, lib, SENTENCES[0], images / "speech_envelope.png")
        sentence_strip(default, lib, STRIP_SENTENCE, images / "speech_strip.png")
        viseme_sheet(default, lib, images / "visemes_default.png")
        print(f"wrote {images}/speech_envelope.png, speech_strip.png, visemes_default.png")
    print(f"*(measured in {time.perf_counter() - t0:.0f} s)*")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
