#!/usr/bin/env bash
# Pictures of the real editor window (HUD and control panel included) on a virtual screen: Xvfb + xdotool +
# ImageMagick's import. Writes docs/images/editor_window.png (zones shown, right brow raised, lip corner pulled),
# editor_panel.png (the panel's filter found AU12, PageUp made the smile) and editor_zone_draw.png (Z and five
# clicks on the cheek: the outline and the vertices it selects, before Enter; Esc cancels, so the bundled
# scene is never written).
set -euo pipefail
cd "$(dirname "$0")/.."
display=:77
Xvfb $display -screen 0 1280x720x24 -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null || true' EXIT
sleep 1
export DISPLAY=$display

start_editor() {
    .venv/bin/mimika edit --size 1280x720 --no-plugins --screenshots /tmp/mimika-shots &
    editor=$!
    window=""
    for _ in $(seq 60); do
        window=$(xdotool search --onlyvisible --name mimika 2>/dev/null | head -1 || true)
        [ -n "$window" ] && break
        sleep 0.5
    done
    xdotool mousemove 640 40
    xdotool windowfocus "$window"
    sleep 1
}

hold() {  # KEY SECONDS
    xdotool keydown "$1"; sleep "$2"; xdotool keyup "$1"
}

start_editor
xdotool key n
hold q 1.2
hold r 1.0
sleep 1
import -window root docs/images/editor_window.png
xdotool key Escape
wait $editor || true

start_editor
xdotool key slash
xdotool type --delay 80 AU12
sleep 0.5
xdotool key Return
xdotool key --delay 60 --repeat 17 Prior  # 5% of the range a press (and on while a frame sees it held): a full smile
sleep 1
import -window root docs/images/editor_panel.png
xdotool key Escape
wait $editor || true

start_editor
xdotool key z
for corner in "545 392" "600 375" "615 430" "585 475" "535 455"; do
    # shellcheck disable=SC2086
    xdotool mousemove $corner click 1
    sleep 0.6
done
xdotool mousemove 640 40
sleep 1.5
import -window root docs/images/editor_zone_draw.png
xdotool key Escape  # cancel the drawing: the bundled scene stays as it is
xdotool key Escape
wait $editor || true
echo "wrote docs/images/editor_window.png, editor_panel.png, editor_zone_draw.png"
