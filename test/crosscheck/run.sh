#!/bin/sh
# Cross-check of tentou's ABA, CRBA and RNEA against ENGINE (pinocchio or mujoco) on the
# exported URDF, at 200 random states of the builder's test body (test/crosscheck_model.h: 1-,
# 2- and 3-DOF joints, offsets, full inertias), of models/humanoid.yaml, and of the humanoid
# with three prismatic DOFs added (a slide along Z at the right knee, along Y and X at the
# elbows: written here from models/humanoid.yaml), held to 1e-12 against Pinocchio.
# test/crosscheck_dump.c prints tentou's side, test/crosscheck.py compares. Needs
# .venv/bin/python with numpy and the engine (scripts/setup.sh); TN_PYTHON overrides the path.
# MuJoCo sees the massless links between the DOFs of a joint at the URDF's bound mass
# (tentou/urdf.h), so there ABA is checked through MuJoCo's inverse dynamics.
#   sh test/crosscheck/run.sh ENGINE      exit 0 pass, 77 skipped, 1 fail (a missing body or an
#   empty dump fails: nothing compared is not a pass)
set -u
B=${B:-build}
PY=${TN_PYTHON:-.venv/bin/python}
ENGINE=${1:?usage: run.sh pinocchio|mujoco}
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
    $(pkg-config --libs yaml-0.1 expat 2>/dev/null || echo -lyaml -lexpat) -lpthread -lm || exit 1
status=0
awk '
/^      - name: r_knee_y$/ { print "      - name: r_knee_slide\n        type: prismatic\n        axis: Z\n        sign: +1\n        motion: compression\n        range: [-0.05, 0.05]" }
/^      - name: r_elbow_y$/ { print "      - name: r_elbow_slide\n        type: prismatic\n        axis: Y\n        sign: +1\n        motion: lateral\n        range: [-0.03, 0.03]" }
/^      - name: l_elbow_y$/ { print "      - name: l_elbow_slide\n        type: prismatic\n        axis: X\n        sign: -1\n        motion: forward\n        range: [-0.03, 0.03]" }
{ print }' models/humanoid.yaml > "$dir/prismatic.yaml"
[ "$(grep -c 'type: prismatic' "$dir/prismatic.yaml")" = 3 ] ||
    { echo "FAIL: the prismatic body lost its slides (models/humanoid.yaml changed?)"; status=1; }
for body in builtin models/humanoid.yaml "$dir/prismatic.yaml"; do
    name=$(basename "$body" .yaml)
    arg=$body
    [ "$body" = builtin ] && arg=""
    [ -z "$arg" ] || [ -f "$arg" ] || { echo "FAIL: $body is missing"; status=1; continue; }
    tol=1e-8
    [ "$name" = prismatic ] && [ "$ENGINE" = pinocchio ] && tol=1e-12
    # shellcheck disable=SC2086
    "$dir/crosscheck_dump" "$dir/$ENGINE-$name.urdf" 200 20240611 $arg \
        > "$dir/$ENGINE-$name.jsonl" || { echo "FAIL: crosscheck_dump on $body"; status=1; continue; }
    if [ "$name" = prismatic ] && [ "$(grep -c 'type="prismatic"' "$dir/$ENGINE-$name.urdf")" != 3 ]; then
        echo "FAIL: the URDF of $body does not have its 3 prismatic joints"; status=1
    fi
    "$PY" test/crosscheck.py $ENGINE "$dir/$ENGINE-$name.urdf" "$dir/$ENGINE-$name.jsonl" \
        --tol $tol || status=1
done
# the comparison itself fails on a dump with nothing to compare (here, the header alone)
head -n 1 "$dir/$ENGINE-humanoid.jsonl" > "$dir/$ENGINE-empty.jsonl"
if "$PY" test/crosscheck.py $ENGINE "$dir/$ENGINE-humanoid.urdf" "$dir/$ENGINE-empty.jsonl" >/dev/null; then
    echo "FAIL: crosscheck.py passed a dump without states"; status=1
fi
exit $status
