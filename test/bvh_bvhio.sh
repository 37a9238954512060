#!/bin/sh
# The BVH export read back by bvhio, an independent Python reader: joint count, frame count,
# three rotation channels per joint, and every joint's world position against tentou's own
# kinematics, for (1) the test model's tumbling motion (positions.csv written beside it by the
# test program) and (2) a simulated fall of models/humanoid.yaml exported by `tentou bvh`
# (against the link columns of its trajectory CSV).
B=${B:-build}
PY=.venv/bin/python
if [ ! -x "$PY" ] || ! "$PY" -c 'import bvhio' 2>/dev/null; then
    echo "skipped: bvhio not installed"
    exit 77
fi
dir=$(mktemp -d "${TMPDIR:-/tmp}/tentou-bvhio-XXXXXX") || exit 1
trap 'rm -rf "$dir"' EXIT

"$B/test/test_bvh" --fixture "$dir" || { echo "could not write the fixture"; exit 1; }
"$PY" test/bvh/check_bvhio.py "$dir/fall.bvh" "$dir/positions.csv" 15 101 || exit 1

"$B/bin/tentou" fall models/scenarios/paper-push.yaml -o "$dir/fall" >/dev/null || exit 1
# the recording rate, so every BVH frame is a recorded one
rate=$(awk -F, '!/^#/ && n < 3 { n++; if (n == 2) t0 = $1; if (n == 3) printf "%.6g", 1 / ($1 - t0) }' \
    "$dir/fall/trajectory.csv")
"$B/bin/tentou" bvh "$dir/fall/trajectory.csv" -o "$dir/humanoid.bvh" --fps "$rate" || exit 1
"$PY" test/bvh/check_bvhio.py "$dir/humanoid.bvh" "$dir/fall/trajectory.csv" 15 auto
