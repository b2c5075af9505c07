"""Command-line faces: ``--expression NAME[=I]``, ``--au AU12=0.8`` and ``--animate FILE.yaml`` for ``render``."""

from __future__ import annotations

import sys
from pathlib import Path

from engine.core.errors import UsageError, did_you_mean
from engine.ecs.world import apply_face
from engine.face.facs import EXPRESSION_PREFIX, Facs
from game.options import check_pattern, parse_assignment


def face_terms(expressions: list[str], units: list[str], facs: Facs) -> dict[str, float]:
    """Terms for the engine from the two options, each name checked against the scene's library."""
    terms: dict[str, float] = {}
    for text in expressions:
        name, value = parse_assignment(text, "--expression", default=1.0)
        if name not in facs.expressions:
            known = ", ".join(facs.expressions) or "none (the scene has no 'expressions')"
            raise UsageError(f"unknown expression '{name}'{did_you_mean(name, facs.expressions)}; known: {known}",
                             "--expression")
        terms[EXPRESSION_PREFIX + name] = terms.get(EXPRESSION_PREFIX + name, 0.0) + value
    au_names = facs.au_terms()
    for text in units:
        name, value = parse_assignment(text, "--au", default=1.0)
        if name not in au_names:
            known = ", ".join(facs.action_units) or "none (the scene has no 'action_units')"
            raise UsageError(f"unknown action unit '{name}'{did_you_mean(name, au_names)}; known: {known} "
                             "(add R or L for one side, e.g. AU12L)", "--au")
        terms[name] = terms.get(name, 0.0) + value
    return terms


def pose(facs: Facs, terms: dict[str, float]) -> None:
    apply_face(facs, terms, lambda term, message: UsageError(message, "--au"))


def progress(done: int, total: int, width: int = 30) -> None:
    """A one-line progress bar on stderr (redrawn in place on a terminal, every 10 % otherwise)."""
    fill = int(width * done / max(total, 1))
    line = f"\rrendering [{'#' * fill}{'.' * (width - fill)}] {done}/{total}"
    if sys.stderr.isatty():
        sys.stderr.write(line + ("\n" if done == total else ""))
    elif done == total or done % max(total // 10, 1) == 0:
        sys.stderr.write(line[1:] + "\n")
    sys.stderr.flush()


def render_animation(app, facs: Facs, timeline_path: str, pattern: str, width: int, height: int,
                     samples: int, base: dict[str, float], fixed: list[tuple[str, float]]) -> int:
    """Render every frame of a timeline to ``pattern % frame``; ``base`` terms and ``fixed`` --set values are
    held on top of the animation. Returns the number of frames written."""
    from engine.core.yamlio import atomic_write_bytes
    from engine.ecs.world import set_contraction
    from engine.face.animation import Timeline
    from engine.gl.offscreen import render_offscreen
    from game.screenshots import encode

    timeline = Timeline.load(timeline_path, facs)
    check_pattern(pattern)
    total = timeline.frame_count
    for frame, _, values in timeline.frames():
        pose(facs, base)
        for name, value in values.items():
            set_contraction(name, value)
        for name, value in fixed:
            set_contraction(name, value, "--set")
        pixels = render_offscreen(app, width, height, samples=samples)
        out = Path(pattern % frame)
        try:
            atomic_write_bytes(out, encode(pixels, out.suffix))
        except OSError as exc:
            raise UsageError(f"cannot write '{out}': {exc.strerror}", "--out") from None
        progress(frame + 1, total)
    return total
