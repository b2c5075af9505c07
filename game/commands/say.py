"""``mimika say``: a talking head from text (espeak-ng) or a recording (PocketSphinx), as an MP4 with sound or
as frames plus a WAV. docs/speech.md explains the pipeline."""

from __future__ import annotations

import argparse
from pathlib import Path

from engine.core.errors import UsageError
from game import DEFAULT_SCENE
from game.options import (
    add_view_options,
    check_output,
    check_pattern,
    load_scene_reporting,
    parse_assignment,
    parse_number,
    parse_size,
    parse_view,
)


def add_parser(sub: argparse._SubParsersAction, common: argparse.ArgumentParser,
               plugins: argparse.ArgumentParser) -> None:
    say = sub.add_parser("say", parents=[common, plugins], help="a talking head from text or a recording")
    say.add_argument("scene", nargs="?", default=str(DEFAULT_SCENE), help="scene YAML")
    say.add_argument("--text", help="what to say (spoken by espeak-ng), or with --audio the recording's transcript")
    say.add_argument("--audio", metavar="SPEECH.wav", help="a recording to lip-sync (PCM WAV); without --text "
                                                           "its words are recognised")
    say.add_argument("--out", required=True, help="talk.mp4 (with the sound), or a pattern frames/f_%%04d.png "
                                                  "(frames plus a WAV, see --wav)")
    say.add_argument("--wav", help="where the sound goes with a frame pattern (default: speech.wav beside the "
                                   "frames)")
    say.add_argument("--timeline", metavar="FILE.yaml", help="also write the viseme timeline (for render/edit/"
                                                             "export --animate)")
    say.add_argument("--emotion", action="append", default=[], metavar="NAME[=I]",
                     help="an expression or action unit mixed into the speech, e.g. joy=0.5 (repeatable)")
    say.add_argument("--voice", default="en-us", help="espeak-ng voice (default en-us)")
    say.add_argument("--rate", default="160", help="speaking rate in words per minute (default 160)")
    say.add_argument("--visemes", default=None, metavar="FILE.yaml",
                     help="viseme library (default: the bundled data/visemes.yaml)")
    say.add_argument("--size", default="640x640", help="image size WxH (default 640x640)")
    say.add_argument("--mode", choices=("textured", "wireframe", "clay"), default="textured")
    add_view_options(say)
    say.add_argument("--fps", default="30", help="frames per second (default 30)")
    say.add_argument("--samples", type=int, choices=(0, 2, 4, 8), default=4, help="multisampling")
    say.set_defaults(func=run)


def _check(args: argparse.Namespace) -> tuple[Path, bool]:
    if args.text is None and args.audio is None:
        raise UsageError("say what? give --text \"…\" or --audio SPEECH.wav", "--text")
    if args.text is not None and not args.text.strip():
        raise UsageError("the text is empty", "--text")
    out = Path(args.out)
    video = out.suffix.lower() == ".mp4"
    if video:
        check_output(out, "--out", (".mp4",))
        if args.wav is not None:
            raise UsageError("an MP4 carries its own sound; --wav goes with a frame pattern", "--wav")
    else:
        if "%" not in args.out:
            raise UsageError(f"expected talk.mp4 or a frame pattern such as frames/f_%04d.png, got '{args.out}'",
                             "--out")
        check_pattern(args.out)
    if args.wav is not None:
        check_output(Path(args.wav), "--wav", (".wav",))
    if args.timeline is not None:
        check_output(Path(args.timeline), "--timeline", (".yaml", ".yml"))
    if args.audio is not None and not Path(args.audio).is_file():
        raise UsageError(f"file '{args.audio}' not found", "--audio")
    if args.visemes is not None and not Path(args.visemes).is_file():
        raise UsageError(f"file '{args.visemes}' not found", "--visemes")
    return out, video


def run(args: argparse.Namespace) -> int:
    width, height = parse_size(args.size)
    fps = parse_number(args.fps, "--fps", 1, 120)
    rate = int(parse_number(args.rate, "--rate", 80, 450))
    out, video = _check(args)
    emotions = [parse_assignment(text, "--emotion", default=1.0) for text in args.emotion]
    if args.audio is not None:  # a bad recording is reported before the scene takes its time to load
        from game.speech.audio import read_wav

        samples, sample_rate = read_wav(Path(args.audio))

    from game.keymap import reserved

    scene = load_scene_reporting(args.scene, reserved())
    view = parse_view(args, scene)
    facs = scene.spec.facs

    from engine.face.visemes import VisemeLibrary
    from game.speech import track

    lib = VisemeLibrary.load(args.visemes or track.DEFAULT_VISEMES, facs)
    terms: dict[str, float] = {}
    for name, value in emotions:
        terms[name] = terms.get(name, 0.0) + value
    base = facs.resolve(terms, lambda term, message: UsageError(message, "--emotion"))

    if args.audio is not None:
        from game.speech.align import align

        phones = align(samples, sample_rate, lib, args.text)
        how = f"aligned {args.audio}" + (" to the transcript" if args.text else " (recognised)")
    else:
        from game.speech.espeak import synthesize

        speech = synthesize(args.text, args.voice, rate)
        samples, sample_rate = speech.samples, speech.rate
        phones = track.phones_from_speech(speech, lib)
        how = f"espeak-ng {args.voice}"
    duration = len(samples) / sample_rate
    timeline = track.timeline(phones, lib, fps, duration, base)
    if args.timeline is not None:
        track.write_timeline(Path(args.timeline), timeline)

    from game.headless import command_app

    with command_app(scene, args.trust, not args.no_plugins) as app:
        from engine.ecs.components import RenderSettings
        from engine.ecs.world import camera
        from game.animate import Shot, animation_frames, write_pattern
        from game.speech.audio import write_wav

        view.apply(camera(), app.get(RenderSettings))
        app.get(RenderSettings).mode = args.mode
        frames = animation_frames(app, Shot(timeline, fps, False), (width, height), args.samples)
        try:
            if video:
                from game.speech.video import write_talking_mp4

                count = write_talking_mp4(frames, out, fps, (width, height), samples, sample_rate)
                summary = f"wrote {out} ({count} frames at {fps:g} fps, {duration:.2f} s with sound; {how})"
            else:
                paths = write_pattern(frames, args.out)
                wav = Path(args.wav) if args.wav else paths[0].parent / "speech.wav"
                write_wav(wav, samples, sample_rate)
                summary = f"wrote {len(paths)} frames {paths[0]} … {paths[-1]} and {wav} ({how})"
        except OSError as exc:
            raise UsageError(f"cannot write '{args.out}': {exc.strerror or exc}", "--out") from None
        app.stop()
    print(summary)
    return 0
