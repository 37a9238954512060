#!/bin/sh
# The Python package (pyproject.toml, python/): built and installed by pip from the repository
# into $B/python/site, then its pytest suite (python/tests) checks it against the tentou
# command's outputs bit for bit -- falls, evolutions, the Gymnasium environments, the FMU.
# Under SAN=1 the package is built with ASan/UBSan and Python runs with their runtimes
# preloaded (leak detection off: the interpreter keeps its memory to the end).
# Cost: about 15 s of compiling on a fresh build (2 cores), then about 10 s of tests.
set -u
B=${B:-build}
PY=.venv/bin/python
[ -x "$PY" ] || { echo "FAIL: no Python venv in .venv (scripts/setup.sh makes it)"; exit 1; }
site=$B/python/site
export TENTOU_BUILD_DIR="$B/python" TENTOU_SANITIZE="${SAN:-0}" PYTHONDONTWRITEBYTECODE=1
log=$B/python/pip.log
mkdir -p "$B/python"
if ! CFLAGS="-Werror" "$PY" -m pip install -q --disable-pip-version-check --no-deps \
        --no-build-isolation --no-index --upgrade --target "$site" . >"$log" 2>&1; then
    cat "$log"
    echo "FAIL: pip install . did not build the package"
    exit 1
fi
if [ "${SAN:-0}" = 1 ]; then
    LD_PRELOAD="$(cc -print-file-name=libasan.so) $(cc -print-file-name=libubsan.so)"
    ASAN_OPTIONS=detect_leaks=0
    export LD_PRELOAD ASAN_OPTIONS
fi
PYTHONPATH="$site" TENTOU_SITE="$site" TENTOU_CLI="$B/bin/tentou" \
    "$PY" -m pytest -q -p no:cacheprovider python/tests
