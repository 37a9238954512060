#!/bin/sh
# Cross-check of tentou's ABA, CRBA and RNEA against MuJoCo on the exported URDF, at random
# states (test/crosscheck_dump.c prints tentou's side, test/crosscheck.py compares).
# Needs .venv/bin/python with numpy and mujoco (scripts/setup.sh); TN_PYTHON overrides the path.
# MuJoCo sees the massless links between the DOFs of a joint at the URDF's bound mass (see
# tentou/urdf.h), hence ABA is checked through MuJoCo's inverse dynamics. Exit 0 pass, 77 skipped, 1 fail.
set -u
B=${B:-build}
PY=${TN_PYTHON:-.venv/bin/python}
ENGINE=mujoco
if [ ! -x "$PY" ] || ! "$PY" -c "import numpy, $ENGINE" 2>/dev/null; then
    echo "skipped: $PY cannot import numpy and $ENGINE (run scripts/setup.sh)"
    exit 77
fi
dir=$B/crosscheck
mkdir -p "$dir" || exit 1
san=""
[ "${SAN:-0}" = 1 ] && san="-fsanitize=address,undefined -fno-omit-frame-pointer"
# shellcheck disable=SC2086
${CC:-cc} -std=c99 -Wall -Wextra -pedantic -Werror -D_POSIX_C_SOURCE=200809L -Iinclude -Itest \
    -O2 $san -o "$dir/crosscheck_dump" test/crosscheck_dump.c "$B/lib/libtentou.a" \
    $(pkg-config --libs yaml-0.1 2>/dev/null || echo -lyaml) -lpthread -lm || exit 1
status=0
"$dir/crosscheck_dump" "$dir/$ENGINE.urdf" 200 20240611 > "$dir/$ENGINE.jsonl" || exit 1
"$PY" test/crosscheck.py $ENGINE "$dir/$ENGINE.urdf" "$dir/$ENGINE.jsonl" --tol 1e-8 || status=1
exit $status
