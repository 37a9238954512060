#!/bin/sh
# A robot through a scenario: test/data/talos-push.yaml names PAL's Talos by its URDF (the
# example-robot-data package, scripts/setup.sh) with `urdf:`. `tentou fall` balances, settles
# and pushes it: it falls backward, its head hits the floor, the report and trajectory name
# the URDF, `tentou bvh` and the trajectory loader read the robot back; `tentou evolve` runs a
# generation on it; MuJoCo's accelerations on its MJCF equal tentou's to 1e-9 (100 states). A scenario naming both a body and a URDF, and a broken URDF, are refused
# with file:line:col. About 4 s (12 s under the sanitizers).
set -u
B=${B:-build}
T=$B/bin/tentou
PY=${TN_PYTHON:-.venv/bin/python}
robots=""
[ -x "$PY" ] && robots=$("$PY" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])' \
    2>/dev/null)/cmeel.prefix/share/example-robot-data/robots
if [ ! -f "$robots/talos_data/robots/talos_reduced.urdf" ] || ! "$PY" -c "import mujoco" 2>/dev/null; then
    echo "skipped: no example-robot-data or mujoco in .venv (run scripts/setup.sh)"
    exit 77
fi
dir=$(mktemp -d "${TMPDIR:-/tmp}/tn_urdf_fall.XXXXXX") || exit 1
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
sed "s#@ROBOTS@#$robots#" test/data/talos-push.yaml > "$dir/talos.yaml" || fail "scenario"

"$T" fall "$dir/talos.yaml" -o "$dir/fall" > "$dir/out" 2> "$dir/err" || fail "fall: $(cat "$dir/err")"
cat "$dir/out"
grep -q "talos_reduced.urdf: 27 fixed joints merged" "$dir/err" || fail "no note: $(cat "$dir/err")"
grep -q "^body: .*talos_reduced.urdf$" "$dir/fall/report.yaml" || fail "the report's body"
head_hit=$(awk '/^  head_2_link:$/ { on = 1 } on && /first_impact:/ { print $2; exit }' \
    "$dir/fall/report.yaml")
pelvis_x=$(tail -n 1 "$dir/fall/trajectory.csv" | cut -d, -f2)
echo "talos: head first hits the floor at $head_hit s; the base ends at x = $pelvis_x m"
case $head_hit in null|"") fail "the head never hit the floor" ;; esac
awk -v x="$pelvis_x" 'BEGIN { exit !(x < -0.3) }' || fail "did not fall backward (x = $pelvis_x)"
"$T" bvh "$dir/fall/trajectory.csv" -o "$dir/fall.bvh" 2> "$dir/err" || fail "bvh: $(cat "$dir/err")"
grep -q "ROOT base_link" "$dir/fall.bvh" || fail "the BVH's root"

"$T" evolve "$dir/talos.yaml" --pop 4 --gens 1 --seed 1 --threads 1 -o "$dir/evolve" \
    > "$dir/out" 2> "$dir/err" || fail "evolve: $(cat "$dir/err")"
[ "$(wc -l < "$dir/evolve/fitness.csv")" -eq 3 ] || fail "fitness.csv: $(cat "$dir/evolve/fitness.csv")"
grep -q "leg_left_4_joint:" "$dir/evolve/best.yaml" || fail "best.yaml names the robot's joints"

# the robot as MJCF: MuJoCo's accelerations equal tentou's (test/crosscheck_mjcf.c, .py)
san=""
[ "${SAN:-0}" = 1 ] && san="-fsanitize=address,undefined -fno-omit-frame-pointer"
# shellcheck disable=SC2086
${CC:-cc} -std=c99 -Wall -Wextra -pedantic -Werror -D_POSIX_C_SOURCE=200809L -Iinclude -Itest \
    -O2 $san -o "$dir/crosscheck_mjcf" test/crosscheck_mjcf.c "$B/lib/libtentou.a" \
    $(pkg-config --libs yaml-0.1 expat 2>/dev/null || echo -lyaml -lexpat) -lpthread -lm \
    || fail "build"
"$dir/crosscheck_mjcf" "$dir/talos.yaml" "$dir/talos.xml" 100 20261215 > "$dir/talos.jsonl" \
    2> "$dir/err" || fail "mjcf dump: $(cat "$dir/err")"
"$PY" test/crosscheck_mjcf.py "$dir/talos.xml" "$dir/talos.jsonl" --tol 1e-9 > "$dir/xc" 2>&1
st=$?
sed "s#$dir/##" "$dir/xc"
[ $st -eq 0 ] || fail "MuJoCo differs on Talos"

# both a body and a URDF; a URDF that is not well-formed
{ echo "body: ../humanoid.yaml"; cat "$dir/talos.yaml"; } > "$dir/both.yaml"
"$T" fall "$dir/both.yaml" -o "$dir/x" 2> "$dir/err" && fail "both accepted"
grep -q "both.yaml:7:7: error: a scenario names a 'body' or a 'urdf', not both" "$dir/err" \
    || fail "both: $(cat "$dir/err")"
sed "s#^urdf: .*#urdf: $PWD/test/data/urdf/bad-xml.urdf#" "$dir/talos.yaml" > "$dir/bad.yaml"
"$T" fall "$dir/bad.yaml" -o "$dir/x" 2> "$dir/err" && fail "a bad URDF accepted"
grep -q "bad-xml.urdf:4:5: error: not well-formed XML: mismatched tag" "$dir/err" \
    || fail "bad URDF: $(cat "$dir/err")"
[ ! -e "$dir/x" ] || fail "a refused scenario left output"
echo "urdf_fall: ok"
exit 0
