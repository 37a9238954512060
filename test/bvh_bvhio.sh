#!/bin/sh
# The BVH export read back by bvhio, an independent Python reader: joint count, frame count,
# three rotation channels per joint, and every joint's world position against tentou's own
# kinematics (positions.csv, written by the test program beside the file).
B=${B:-build}
PY=.venv/bin/python
if [ ! -x "$PY" ] || ! "$PY" -c 'import bvhio' 2>/dev/null; then
    echo "skipped: bvhio not installed"
    exit 77
fi
dir=$(mktemp -d "${TMPDIR:-/tmp}/tentou-bvhio-XXXXXX") || exit 1
trap 'rm -rf "$dir"' EXIT
"$B/test/test_bvh" --fixture "$dir" || { echo "could not write the fixture"; exit 1; }
"$PY" test/bvh/check_bvhio.py "$dir/fall.bvh" "$dir/positions.csv" 15 101
