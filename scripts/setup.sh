#!/bin/sh
# Installs what tentou's build, tests and benchmarks need on Debian, when it is missing.
# Safe to run again: it installs nothing that is already there. Run as root (or with sudo).
# Each package is installed on its own, so one that fails is named; the script then goes on
# with the others and exits non-zero at the end (a check whose tool is missing cannot run).
#   scripts/setup.sh           Debian packages, then the Python and Node test clients
#   TN_SETUP_CLIENTS=0 ...     Debian packages only
#   TN_SETUP_BLENDER=1 ...     Blender too (for `make check-blender`)
set -u
cd "$(dirname "$0")/.."

DEBS="build-essential pkg-config libyaml-dev libexpat1-dev libcmocka-dev libosmesa6-dev libglfw3-dev \
libgl-dev libpng-dev xvfb xauth gnuplot-nox ffmpeg python3-venv python3-pip nodejs npm \
openmpi-bin libopenmpi-dev clang libclang-rt-dev \
libegl-dev libegl-mesa0 libgl1-mesa-dri libzip-dev"
PIPS="numpy pin mujoco bvhio roslibpy scipy pytest example-robot-data"
# pin is Pinocchio (module pinocchio); example-robot-data has no module, only robots' URDFs
# the Python package (test/python.sh): setuptools and wheel build it, Gymnasium for tentou.gym,
# FMPy simulates the FMU of tentou fmu, matplotlib draws the example's plot
PIPS="$PIPS setuptools wheel gymnasium fmpy matplotlib"
# Blender only on request (large): `make check-blender` sets TN_SETUP_BLENDER=1
[ "${TN_SETUP_BLENDER:-0}" = 1 ] && DEBS="$DEBS blender"
failed=""

installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "ok installed"; }
SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
updated=0
for p in $DEBS; do
    installed "$p" && continue
    # a machine whose Node.js did not come from Debian still has node and npm: count them present
    case $p in nodejs | npm) command -v node >/dev/null 2>&1 && command -v npm >/dev/null 2>&1 && continue ;; esac
    if [ $updated = 0 ]; then $SUDO apt-get update -qq || failed="$failed apt-get-update"; updated=1; fi
    echo "setup: installing the Debian package $p"
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "$p" \
        || failed="$failed $p"
done

if [ "${TN_SETUP_CLIENTS:-1}" = 1 ]; then
    # Python packages for the cross-checks and clients, in the project's venv
    if [ ! -x .venv/bin/python ]; then
        python3 -m venv .venv || failed="$failed python-venv"
    fi
    if [ -x .venv/bin/python ]; then
        for p in $PIPS; do
            mod=$p; [ "$p" = pin ] && mod=pinocchio
            if [ "$p" = example-robot-data ]; then
                site=$(.venv/bin/python -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')
                [ -d "$site/cmeel.prefix/share/example-robot-data/robots" ] && continue
            else
                .venv/bin/python -c "import $mod" 2>/dev/null && continue
            fi
            echo "setup: installing the Python package $p into .venv"
            .venv/bin/pip install -q --disable-pip-version-check "$p" || failed="$failed pip:$p"
        done
    fi
    # the Node client for the bridge tests (test/node/package.json pins it)
    if ! [ -f test/node/node_modules/roslib/package.json ]; then
        echo "setup: installing the Node packages of test/node"
        (cd test/node && npm install --silent --no-audit --no-fund) || failed="$failed npm:test/node"
    fi
fi

if [ -n "$failed" ]; then
    echo "setup: these did not install:$failed" >&2
    exit 1
fi
exit 0
