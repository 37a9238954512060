#!/bin/sh
# Installs what tentou's build, tests and benchmarks need on Debian, when it is missing.
# Safe to run again: it installs nothing that is already there. Run as root (or with sudo).
#   scripts/setup.sh           Debian packages, then the Python and Node test clients (best effort)
#   TN_SETUP_CLIENTS=0 ...     Debian packages only
set -eu
cd "$(dirname "$0")/.."

DEBS="build-essential pkg-config libyaml-dev libcmocka-dev libosmesa6-dev libglfw3-dev \
libgl-dev libpng-dev xvfb xauth gnuplot-nox python3-venv python3-pip nodejs npm"

missing=""
for p in $DEBS; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" || missing="$missing $p"
done
# a machine whose Node.js did not come from Debian still has node and npm: count them present
if command -v node >/dev/null 2>&1 && command -v npm >/dev/null 2>&1; then
    missing=$(echo "$missing" | tr ' ' '\n' | grep -vx -e nodejs -e npm | tr '\n' ' ')
fi
if [ -n "$(echo "$missing" | tr -d ' ')" ]; then
    echo "setup: installing Debian packages:$missing"
    SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends $missing
fi

[ "${TN_SETUP_CLIENTS:-1}" = 1 ] || exit 0

# Python clients for the cross-checks (best effort: tests that need them skip with a message)
if [ ! -x .venv/bin/python ]; then
    python3 -m venv .venv || { echo "setup: no Python venv; Python checks will skip"; exit 0; }
fi
if ! .venv/bin/python -c 'import numpy, pinocchio, mujoco, bvhio, roslibpy, scipy, pytest' 2>/dev/null; then
    echo "setup: installing Python packages into .venv (numpy pin mujoco bvhio roslibpy scipy pytest)"
    .venv/bin/pip install -q --disable-pip-version-check numpy pin mujoco bvhio roslibpy scipy pytest \
        || echo "setup: some Python packages did not install; their checks will skip"
fi
# Node client for the bridge tests (best effort)
if [ -f test/node/package.json ] && [ ! -d test/node/node_modules ]; then
    (cd test/node && npm install --silent --no-audit --no-fund) \
        || echo "setup: npm install failed; the Node bridge test will skip"
fi
exit 0
