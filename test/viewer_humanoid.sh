#!/bin/sh
# The viewer on the real body: the DOF sheet of models/humanoid.yaml (which fails when a DOF at
# +20 degrees moves nothing visible), a fall simulated by `tentou fall` drawn as frames and a
# filmstrip, and the demo trajectory refused for the humanoid (its columns do not match).
B=${B:-build}
V=$B/bin/tentou-view
[ -x "$V" ] || { echo "viewer_humanoid: $V was not built"; exit 77; }
[ -f models/humanoid.yaml ] || { echo "viewer_humanoid: no models/humanoid.yaml"; exit 77; }
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$(pwd)/test/lsan.supp:print_suppressions=0}
fail=0
"$V" --dof-sheet "$T/sheet.png" --model models/humanoid.yaml --size 120x120 || fail=1
[ -s "$T/sheet.png" ] || { echo "no DOF sheet"; fail=1; }
if [ -x "$B/bin/tentou" ] && [ -f models/scenarios/paper-push.yaml ]; then
    "$B/bin/tentou" fall models/scenarios/paper-push.yaml -o "$T/fall" >/dev/null || fail=1
    "$V" --offscreen "$T/fall/trajectory.csv" -o "$T/frames" --size 96x72 --fps 10 || fail=1
    n=$(ls "$T/frames" | grep -c '^frame_[0-9]*\.png$')
    [ "$n" -ge 10 ] || { echo "expected at least 10 frames, got $n"; fail=1; }
    "$V" --offscreen "$T/fall/trajectory.csv" --filmstrip "$T/strip.png" --every 500 \
        --size 100x120 || fail=1
fi
"$V" --demo-trajectory "$T/demo.csv" >/dev/null || fail=1
if "$V" --offscreen "$T/demo.csv" --model models/humanoid.yaml -o "$T/x" 2>"$T/err"; then
    echo "the demo trajectory was accepted for the humanoid"; fail=1
fi
grep -q "does not match" "$T/err" || { echo "no mismatch message:"; cat "$T/err"; fail=1; }
exit $fail
