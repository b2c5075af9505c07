#!/usr/bin/env bash
# A picture of the real editor window (HUD included) on a virtual screen: Xvfb + xdotool + ImageMagick's import.
set -euo pipefail
cd "$(dirname "$0")/.."
display=:77
Xvfb $display -screen 0 1280x720x24 -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null || true' EXIT
sleep 1
DISPLAY=$display .venv/bin/mimika edit --size 1280x720 --no-plugins --screenshots /tmp/mimika-shots &
editor=$!
for _ in $(seq 60); do
    window=$(DISPLAY=$display xdotool search --onlyvisible --name mimika 2>/dev/null | head -1 || true)
    [ -n "$window" ] && break
    sleep 0.5
done
DISPLAY=$display xdotool windowfocus "$window"
sleep 1
DISPLAY=$display xdotool key n
DISPLAY=$display xdotool keydown q; sleep 1.2; DISPLAY=$display xdotool keyup q
DISPLAY=$display xdotool keydown r; sleep 1.0; DISPLAY=$display xdotool keyup r
sleep 1
DISPLAY=$display import -window root docs/images/editor_window.png
DISPLAY=$display xdotool key Escape
wait $editor || true
echo "wrote docs/images/editor_window.png"
