#!/usr/bin/env bash
# Create (or reuse) .venv in the checkout and install gesticulate.
#
#   bash scripts/setup.sh         what the main job needs: generation and rendering (demo, generate, render)
#   bash scripts/setup.sh all     everything: speech synthesis, training, exports, the web app, the tests
#
# System packages (Mesa EGL for headless rendering; with `all` also the speech engines and ffmpeg)
# come from apt when run as root.
set -euo pipefail
cd "$(dirname "$0")/.."
level=${1:-main}
case $level in
    main) extras=models APT_PACKAGES=(libegl1 libegl-mesa0 libgl1-mesa-dri) ;;
    all) extras=all APT_PACKAGES=(libegl1 libegl-mesa0 libgl1-mesa-dri espeak-ng flite ffmpeg) ;;
    *) echo "unknown setup level '$level'; use 'main' (the default) or 'all'" >&2; exit 2 ;;
esac

missing=()
for pkg in "${APT_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done
if ((${#missing[@]})); then
    if [[ $(id -u) -eq 0 ]] && command -v apt-get >/dev/null; then
        echo "installing system packages: ${missing[*]}"
        apt-get update -qq
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
    else
        echo "missing system packages: ${missing[*]}; install them (e.g. sudo apt-get install ${missing[*]}) and rerun" >&2
        exit 1
    fi
fi

PY=${PYTHON:-python3}
[[ -x .venv/bin/python ]] || "$PY" -m venv .venv
stamp=.venv/.gesticulate-installed
want="$(cat pyproject.toml scripts/setup.sh | sha256sum | cut -d' ' -f1)"
# an `all` install serves the main job too
if [[ ! -f $stamp ]] || ! grep -qx -e "$want $level" -e "$want all" "$stamp"; then
    .venv/bin/python -m pip install -q --upgrade pip
    # torch pinned for our machines (a CPU build of 2.13.0 is on their disk); pyproject keeps a range.
    .venv/bin/python -m pip install -q "torch==2.13.0"
    .venv/bin/python -m pip install -q -e ".[$extras]"
    echo "$want $level" >"$stamp"
fi
