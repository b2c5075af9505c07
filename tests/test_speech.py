"""Speech (docs/speech.md): espeak-ng phoneme timing, the viseme library, co-articulation, PocketSphinx alignment,
lip closure on the default head (numpy twin) and ``mimika say`` writing an MP4 with sound or frames plus a WAV."""

from __future__ import annotations

import wave
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from benchmarks.speech import closures, lip_openings, onset_errors
from engine.core.errors import MimikaError, SceneError
from engine.core.yamlio import parse_yaml
from engine.face.speech import Phone, articulate
from engine.face.visemes import VisemeLibrary
from engine.scene.build import load_scene
from game.cli import main
from game.speech import espeak, track
from game.speech.align import align
from tests.conftest import DEFAULT_SCENE, SCENES, SHARED, needs_shared
from tests.test_editor import _shooter, _window, display, editor_process, quit_editor, xdo  # noqa: F401

TEXT = "Bob, pour me a pea."


@pytest.fixture(scope="module")
def scene():
    return load_scene(DEFAULT_SCENE)


@pytest.fixture(scope="module")
def lib(scene):
    return VisemeLibrary.load(track.DEFAULT_VISEMES, scene.spec.facs)


@pytest.fixture(scope="module")
def speech():
    return espeak.synthesize(TEXT)


def test_espeak_phoneme_events_time_the_audio(speech, lib):
    assert speech.rate > 8000 and speech.duration > 0.5
    times = [e.time for e in speech.phonemes]
    assert times == sorted(times) and times[-1] <= speech.duration
    # the event's sample index and its millisecond position agree: one clock for sound and face
    assert max(abs(e.time - e.position) for e in speech.phonemes) <= 0.0011
    phones = track.phones_from_speech(speech, lib)
    assert [p.label for p in phones if p.viseme == "PP"] == ["b", "b", "p", "m", "p"]
    assert any(p.stressed for p in phones)
    # the audio is loud where a vowel is and nearly silent at the very start
    vowel = next(p for p in phones if p.viseme == "oh")
    seg = speech.samples[int(vowel.start * speech.rate): int(vowel.end * speech.rate)].astype(float)
    assert np.sqrt(np.mean(seg ** 2)) > 10 * (np.sqrt(np.mean(speech.samples[:50].astype(float) ** 2)) + 1)


def test_empty_text_and_bad_voice_are_errors():
    with pytest.raises(MimikaError, match="no text"):
        espeak.synthesize("  ")
    with pytest.raises(MimikaError, match="no voice 'xx-nope'"):
        espeak.synthesize("hello", voice="xx-nope")


@pytest.mark.parametrize("fps", [24.0, 30.0, 60.0])
def test_bilabials_close_fully_at_any_frame_rate(scene, lib, speech, fps):
    phones = track.phones_from_speech(speech, lib)
    tl = track.timeline(phones, lib, fps, speech.duration)
    pp = lib.visemes["PP"]
    target = {**pp.targets["jaw"], **pp.targets["lips"]}
    for p in phones:
        if p.viseme == "PP":
            key = tl.keys[int(round(p.centre * fps))]
            for name, value in target.items():
                assert key.values[name] == pytest.approx(value, abs=1e-6), (p, name)


def test_coarticulation_anticipates_rounding_and_moves_smoothly(lib):
    phones = [Phone(0.3, 0.5, "aa"), Phone(0.5, 0.55, "DD"), Phone(0.55, 0.75, "ou")]
    times = np.arange(0.0, 1.1, 0.005)
    names, values = articulate(phones, lib, times, 1 / 30)
    pucker = values[:, names.index("lips_pucker")]
    jaw = values[:, names.index("jaw")]
    t = np.searchsorted(times, 0.5)
    assert pucker[t] > 0.2 * pucker.max()  # the lips round before the 'u' (through the short 't')
    assert jaw[np.searchsorted(times, 0.4)] > 2 * jaw[np.searchsorted(times, 0.65)]  # open 'a', nearly shut 'u'
    assert np.abs(np.diff(values, axis=0)).max() < 0.1  # no step changes (5 ms steps)
    assert np.abs(values[0]).max() < 0.05 and np.abs(values[-1]).max() < 0.05  # starts and ends at rest


def test_lips_meet_on_every_bilabial_of_the_default_head(scene, lib):
    gaps = closures(scene, lib, [TEXT, "Maybe my mother remembers the bumblebee."])
    assert len(gaps) >= 12
    assert (gaps <= 0.3).all(), gaps  # mm wider than at rest
    smiling = closures(scene, lib, [TEXT], {"joy": 0.7, "surprise": 0.3})  # expressions that part the lips
    assert (smiling <= 0.3).all(), smiling
    assert lip_openings(scene, [{"jaw": 0.6, "lips_part": 0.6}])[0] > 3.0  # the measure sees an open mouth


def test_lips_meet_on_a_real_head():
    path = SCENES / "makehuman.yaml"
    needs_shared(SHARED / "makehuman_head")
    head = load_scene(path)
    gaps = closures(head, VisemeLibrary.load(track.DEFAULT_VISEMES, head.spec.facs), [TEXT], {"joy": 0.5})
    assert len(gaps) == 5 and (gaps <= 0.3).all(), gaps


def test_alignment_of_synthesised_speech_matches_its_timing(lib, speech):
    phones = track.phones_from_speech(speech, lib)
    aligned = align(speech.samples, speech.rate, lib, TEXT)
    err = np.abs(onset_errors(phones, aligned))
    assert len(err) >= 8
    assert err.mean() <= 50.0, err
    heard = align(speech.samples, speech.rate, lib)  # no transcript: recognised first, then aligned
    assert heard and heard[-1].end <= speech.duration + 0.01 and any(p.viseme != "sil" for p in heard)


def test_viseme_library_errors_name_file_and_line(scene):
    good = track.DEFAULT_VISEMES.read_text()
    cases = [(good.replace("  PP:\n    name:", "  PP:\n    shape: 1\n    name:"), "unknown key 'shape'"),
             (good.replace("  p: PP\n", "  p: QQ\n"), "unknown viseme 'QQ'"),
             (good.replace("lips: {AU24: 0.6", "lips: {AU99: 0.6"), "unknown action unit")]
    for text, message in cases:
        with pytest.raises(SceneError, match=message) as info:
            VisemeLibrary.from_yaml(parse_yaml(text, "v.yaml"), scene.spec.facs, "v.yaml")
        assert str(info.value).startswith("v.yaml:")


def _dark_share(path: Path) -> float:
    """Share of dark pixels in the middle of a mouth close-up: the open mouth shows its inside."""
    img = np.asarray(Image.open(path).convert("L"), dtype=float)
    h, w = img.shape
    return float((img[h // 3: 2 * h // 3, w // 4: 3 * w // 4] < 60).mean())


def test_say_writes_frames_and_wav_that_open_and_close_the_mouth(tmp_path, capsys, scene, lib):
    out = tmp_path / "f_%03d.png"
    rc = main(["say", "--text", "Papa.", "--out", str(out), "--size", "64x64", "--fps", "30", "--samples", "0",
               "--target", "mouth_center", "--distance", "0.4", "--timeline", str(tmp_path / "t.yaml")])
    assert rc == 0, capsys.readouterr().err
    wav = tmp_path / "speech.wav"
    with wave.open(str(wav)) as f:
        seconds = f.getnframes() / f.getframerate()
    frames = sorted(tmp_path.glob("f_*.png"))
    assert len(frames) == int(np.floor(seconds * 30 + 1e-9)) + 1
    speech = espeak.synthesize("Papa.")
    phones = track.phones_from_speech(speech, lib)
    closed = [frames[int(round(p.centre * 30))] for p in phones if p.viseme == "PP"]
    vowel = max((p for p in phones if p.viseme == "aa"), key=lambda p: p.end - p.start)
    opened = frames[int(round(vowel.centre * 30))]
    assert max(_dark_share(f) for f in closed) + 0.02 < _dark_share(opened)
    # the timeline file plays in render/export: it is a timeline of the scene's muscles
    from engine.face.animation import Timeline

    tl = Timeline.load(tmp_path / "t.yaml", scene.spec.facs)
    assert tl.frame_count == len(frames)
    assert main(["export", "--animate", str(tmp_path / "t.yaml"), "--out", str(tmp_path / "t.glb")]) == 0
    import pygltflib

    gltf = pygltflib.GLTF2().load(str(tmp_path / "t.glb"))
    assert gltf.accessors[gltf.animations[0].samplers[0].input].count == len(frames)  # a glTF key per frame

    # and the WAV lip-syncs back through PocketSphinx (--audio with its transcript)
    rc = main(["say", "--audio", str(wav), "--text", "papa", "--out", str(tmp_path / "g_%02d.png"),
               "--size", "32x32", "--fps", "10", "--samples", "0", "--wav", str(tmp_path / "again.wav")])
    assert rc == 0, capsys.readouterr().err
    assert (tmp_path / "again.wav").stat().st_size == wav.stat().st_size


def test_say_writes_an_mp4_with_a_sound_track(tmp_path, capsys):
    out = tmp_path / "talk.mp4"
    rc = main(["say", "--text", "Hi.", "--out", str(out), "--size", "48x48", "--fps", "12", "--samples", "0",
               "--emotion", "joy=0.5", "--yaw", "20", "--mode", "clay"])
    assert rc == 0, capsys.readouterr().err
    from game.speech.video import audio_streams

    streams = audio_streams(out)
    assert len(streams) == 1 and "aac" in streams[0], streams


@pytest.mark.parametrize("args, message", [
    (["--text", "  "], "--text: the text is empty"),
    ([], "--text: say what?"),
    (["--text", "hi", "--out", "x.gif"], "--out: expected talk.mp4 or a frame pattern"),
    (["--text", "hi", "--out", "talk.avi"], "--out: expected talk.mp4 or a frame pattern"),
    (["--text", "hi", "--emotion", "glee=1"], "--emotion: unknown action unit, expression or muscle 'glee'"),
    (["--audio", "missing.wav"], "--audio: file 'missing.wav' not found"),
    (["--audio", "BAD"], "is not a PCM WAV file"),
    (["--text", "hi", "--rate", "fast"], "--rate: expected a number"),
])
def test_say_errors_are_clear(tmp_path, capsys, args, message):
    if "BAD" in args:
        bad = tmp_path / "bad.wav"
        bad.write_bytes(b"RIFF not really a wave file")
        args = [str(bad) if a == "BAD" else a for a in args]
    out = ["--out", str(tmp_path / "t.mp4")] if "--out" not in args else []
    assert main(["say", *args, *out]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err, err


def test_missing_espeak_is_a_clear_error(monkeypatch):
    monkeypatch.setattr(espeak, "_ENGINE", None)
    monkeypatch.setattr(espeak, "_find_library", lambda: ("/nonexistent/libespeak-ng.so.1", None))
    with pytest.raises(MimikaError, match="cannot load espeak-ng .*pip install 'mimika\\[speech\\]'"):
        espeak.synthesize("hello")


def test_editor_speech_system_moves_the_face_on_f12(scene):
    from engine.ecs.components import KeyEvents
    from engine.ecs.runtime import make_app
    from engine.ecs.world import contraction
    from game.speech.player import SPEAK_KEY, SpeechPlayer

    app = make_app(scene)
    player = SpeechPlayer("Papa.")
    app.add_system(player)
    app.step(0.05)
    assert contraction("jaw").value == 0.0  # silent until the key
    app.get(KeyEvents).pressed.append(SPEAK_KEY)
    app.step(0.0)
    app.get(KeyEvents).pressed.clear()
    jaw = []
    for _ in range(120):  # 2 s
        app.step(1 / 60)
        jaw.append(contraction("jaw").value)
    assert max(jaw) > 0.3 and not player.playing  # the "a" of "Papa" opened the jaw; the line is over
    assert jaw[-1] < 0.01  # back at rest
    app.stop()


def test_the_docs_viseme_example_is_the_bundled_library(scene):
    """docs/speech.md shows excerpts of data/visemes.yaml: each shown viseme must be the bundled one."""
    import re

    doc = (Path(__file__).resolve().parents[1] / "docs" / "speech.md").read_text()
    block = re.search(r"```yaml\n(.*?)```", doc, re.S).group(1)
    bundled = track.DEFAULT_VISEMES.read_text()
    for line in block.splitlines():
        code = line.split("#")[0].rstrip()
        if code.strip().startswith(("jaw:", "lips:", "dominance:", "anticipation:", "closure_takes:")):
            assert code in bundled, code


def test_the_editor_speaks_on_f12(display, tmp_path):  # noqa: F811 - the editor tests' Xvfb fixture
    """The real window (Xvfb, xdotool): `mimika edit --say` opens the mouth after F12, and only then."""
    import time

    shots = tmp_path / "shots"
    with editor_process(display, "--size", "320x320", "--screenshots", str(shots), "--no-plugins",
                        "--target", "mouth_center", "--distance", "0.5",
                        "--say", "Ah, ah, ah, ah, ah, ah, ah, ah, ah, ah.") as proc:
        _window(display, proc)
        xdo(display, "key", "h")  # no HUD: only the face is compared
        shot = _shooter(display, shots, proc)
        still, again = shot(), shot()
        xdo(display, "key", "F12")
        time.sleep(0.8)
        speaking = [shot() for _ in range(3)]
        out, err = quit_editor(display, proc)
    assert proc.returncode == 0 and "Traceback" not in err, err
    Image.fromarray(np.hstack([still, *speaking]).astype(np.uint8)).save(tmp_path / "editor_speaking.png")
    assert int((np.abs(again - still).max(axis=2) > 40).sum()) < 20  # silent: the face holds still
    changed = max(int((np.abs(s - still).max(axis=2) > 40).sum()) for s in speaking)
    assert changed > 200, f"the mouth opens while the line plays ({changed} pixels changed)"
