#!/bin/sh
# `tentou bvh` from the command line: the default rate, the body taken from the trajectory's
# header, and bad input (missing files, a trajectory of another body, bad --fps, no -o, an
# unwritable place): a clear message, a non-zero exit, and the output file left as it was.
B=${B:-build}
T="$B/bin/tentou"
dir=$(mktemp -d "${TMPDIR:-/tmp}/tentou-bvhcli-XXXXXX") || exit 1
trap 'rm -rf "$dir"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

"$T" fall models/scenarios/paper-push.yaml -o "$dir/fall" >/dev/null || { echo "tentou fall failed"; exit 1; }
traj="$dir/fall/trajectory.csv"

# success: the body from the header, 30 fps by default
"$T" bvh "$traj" -o "$dir/a.bvh" >"$dir/out" 2>&1 || fail "default export: $(cat "$dir/out")"
head -1 "$dir/a.bvh" | grep -qx HIERARCHY || fail "no HIERARCHY line"
grep -qx 'Frame Time: 0.033333333' "$dir/a.bvh" || fail "default frame time is not 1/30 s"
span=$(awk -F, '!/^#/ && n++ > 0 { if (t0 == "") t0 = $1; t = $1 } END { print t - t0 }' "$traj")
want=$(awk -v s="$span" 'BEGIN { printf "%d", 1 + int(s * 30 + 1e-6) }')
grep -qx "Frames: $want" "$dir/a.bvh" || fail "expected $want frames at 30 fps over $span s"
# every JOINT has 3 rotation channels, the ROOT 6
[ "$(grep -c 'CHANNELS 3 Zrotation Xrotation Yrotation' "$dir/a.bvh")" = 14 ] || fail "JOINT channels"
[ "$(grep -c 'CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation' "$dir/a.bvh")" = 1 ] \
    || fail "ROOT channels"
# --model and --ranges given explicitly give the same file
"$T" bvh "$traj" --model models/humanoid.yaml --ranges models/ranges/elderly-65-85.yaml \
    -o "$dir/b.bvh" >/dev/null 2>&1 || fail "explicit --model"
cmp -s "$dir/a.bvh" "$dir/b.bvh" || fail "explicit --model gives another file"

# bad input: message on stderr, non-zero exit, the old file untouched, no temp file left
echo old >"$dir/keep.bvh"
expect_error() { # pattern, then the arguments
    pat=$1; shift
    if "$T" bvh "$@" >"$dir/out" 2>"$dir/err"; then
        fail "exit 0 for: $*"
    elif ! grep -qi -- "$pat" "$dir/err"; then
        fail "no '$pat' in the message for: $* ($(cat "$dir/err"))"
    fi
    [ "$(cat "$dir/keep.bvh")" = old ] || fail "keep.bvh changed by: $*"
    [ ! -e "$dir/keep.bvh.tmp" ] || fail "temp file left by: $*"
}
expect_error "cannot open" "$dir/none.csv" -o "$dir/keep.bvh"
expect_error "cannot open" "$traj" --model "$dir/none.yaml" -o "$dir/keep.bvh"
expect_error "fps" "$traj" -o "$dir/keep.bvh" --fps 0
expect_error "fps" "$traj" -o "$dir/keep.bvh" --fps -30
expect_error "fps" "$traj" -o "$dir/keep.bvh" --fps abc
expect_error "fps" "$traj" -o "$dir/keep.bvh" --fps 1e9
expect_error "fps" "$traj" -o "$dir/keep.bvh" --fps nan
expect_error "needs a value" "$traj" -o "$dir/keep.bvh" --fps
expect_error "-o" "$traj"
expect_error "unknown option" "$traj" -o "$dir/keep.bvh" --frobnicate
# a trajectory of another body: the test program's model, columns that do not match
"$B/test/test_bvh" --fixture "$dir" >/dev/null || fail "fixture"
expect_error "names no body" "$dir/trajectory.csv" -o "$dir/keep.bvh"
expect_error "expects" "$dir/trajectory.csv" --model models/humanoid.yaml -o "$dir/keep.bvh"
# not a trajectory at all
expect_error "not a tentou trajectory" models/humanoid.yaml -o "$dir/keep.bvh"
# endless or huge input is refused at its bounds, not read into memory
expect_error "line longer than 65535 bytes" /dev/zero -o "$dir/keep.bvh"
{ head -n 4 "$traj"; head -c 70000 /dev/zero | tr '\0' 1; } >"$dir/longline.csv"
expect_error "longline.csv:5: error: line longer" "$dir/longline.csv" -o "$dir/keep.bvh"
truncate -s 300M "$dir/huge.csv" # sparse: costs no disk
expect_error "larger than 268435456 bytes" "$dir/huge.csv" -o "$dir/keep.bvh"
rm -f "$dir/huge.csv"
# an unwritable place
expect_error "cannot create a file in its folder" "$traj" -o "$dir/no/such/dir/x.bvh"

[ "$fails" -eq 0 ] && echo "bvh command: all cases behave" 
[ "$fails" -eq 0 ]
