#!/usr/bin/env bash
# One entry point for a fresh Debian/Ubuntu machine:
#   ./dev.sh edit [SCENE]   set up (.venv, GL packages) and open the editor on the bundled head
#   ./dev.sh test [ARGS]    set up (plus Xvfb, xdotool) and run the whole test suite
#   ./dev.sh setup          only set up
set -euo pipefail
cd "$(dirname "$0")"

GL_PACKAGES="libgl1 libglx-mesa0 libgl1-mesa-dri libegl1 libegl-mesa0 fontconfig fonts-dejavu-core"
TEST_PACKAGES="xvfb xauth xdotool"

apt_install() {
    local missing=()
    for pkg in "$@"; do dpkg -s "$pkg" >/dev/null 2>&1 || missing+=("$pkg"); done
    [ ${#missing[@]} -eq 0 ] && return 0
    local sudo=""
    if [ "$(id -u)" != 0 ]; then
        if command -v sudo >/dev/null && sudo -n true 2>/dev/null; then sudo="sudo"
        else echo "dev.sh: please install: ${missing[*]} (sudo apt-get install ${missing[*]})" >&2; return 0; fi
    fi
    echo "dev.sh: installing ${missing[*]}" >&2
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
}

setup_python() {
    local py=${PYTHON:-python3}
    if ! "$py" -c 'import sys; sys.exit(sys.version_info < (3, 11))' 2>/dev/null; then
        echo "dev.sh: Python 3.11 or newer is needed (found: $("$py" --version 2>&1))" >&2; exit 2
    fi
    if [ ! -x .venv/bin/python ]; then
        "$py" -m venv .venv 2>/dev/null || { apt_install python3-venv; rm -rf .venv; "$py" -m venv .venv; }
    fi
    local stamp=.venv/.mimika-installed
    if [ ! -f "$stamp" ] || [ pyproject.toml -nt "$stamp" ]; then
        .venv/bin/python -m pip install -q --disable-pip-version-check -e '.[test]'
        touch "$stamp"
    fi
}

command=${1:-edit}
[ $# -gt 0 ] && shift
case "$command" in
    setup)
        command -v dpkg >/dev/null && apt_install $GL_PACKAGES $TEST_PACKAGES
        setup_python ;;
    edit)
        command -v dpkg >/dev/null && apt_install $GL_PACKAGES
        setup_python
        if [ -z "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && command -v xvfb-run >/dev/null; then
            echo "dev.sh: no display; running on a virtual screen (xvfb-run)" >&2
            exec xvfb-run -a -s "-screen 0 1280x720x24" .venv/bin/mimika edit "$@"
        fi
        exec .venv/bin/mimika edit "$@" ;;
    test)
        command -v dpkg >/dev/null && apt_install $GL_PACKAGES $TEST_PACKAGES
        setup_python
        exec .venv/bin/python -m pytest "$@" ;;
    *)
        echo "usage: ./dev.sh [edit [SCENE] | test [PYTEST ARGS] | setup]" >&2; exit 2 ;;
esac
