#!/bin/sh
# tentou fall from the command line: the outputs, and clear errors with nothing half-written.
set -u
B=${B:-build}
T=$B/bin/tentou
S=models/scenarios/paper-push.yaml
tmp=$(mktemp -d)
trap 'chmod -R u+w "$tmp"; rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# a fall writes its two files and a one-line summary naming the floor
out=$($T fall $S -o "$tmp/ok") || fail "fall failed"
echo "$out" | grep -q "D = .* floor k = 50000 N/m, c = 150 N s/m" || fail "summary: $out"
[ -s "$tmp/ok/trajectory.csv" ] && [ -s "$tmp/ok/report.yaml" ] || fail "outputs missing"
head -5 "$tmp/ok/trajectory.csv" | grep -q "^time,root_x,root_y,root_z,root_qw" || fail "trajectory header"
head -5 "$tmp/ok/trajectory.csv" | grep -q "r_knee_y" || fail "no DOF columns"
head -5 "$tmp/ok/trajectory.csv" | grep -q "head_x,head_y,head_z" || fail "no link columns"
grep -q "^damage: " "$tmp/ok/report.yaml" && grep -q "hic15:" "$tmp/ok/report.yaml" || fail "report"
ls "$tmp/ok" | grep -q tmp && fail "a temp file was left"

# a keyframe changes the fall
printf 'keyframe:\n  r_hip_y: {kp: 300, target: 60}\n  l_hip_y: {kp: 300, target: 60}\n' > "$tmp/k.yaml"
$T fall $S --keyframe "$tmp/k.yaml" -o "$tmp/kf" > /dev/null || fail "keyframe fall failed"
cmp -s "$tmp/ok/report.yaml" "$tmp/kf/report.yaml" && fail "the keyframe changed nothing"

expect_error() { # expected-text, then the command
    want=$1; shift
    msg=$("$@" 2>&1 >/dev/null); rc=$?
    [ $rc -ne 0 ] || fail "exit 0 for: $*"
    echo "$msg" | grep -q -- "$want" || fail "for '$*' expected '$want', got: $msg"
    echo "ok   $want"
}
expect_error "unknown option '--color'" $T fall $S --color -o "$tmp/x"
expect_error "needs an output folder" $T fall $S
expect_error "needs a SCENARIO" $T fall -o "$tmp/x"
expect_error "option --ranges needs a value" $T fall $S -o "$tmp/x" --ranges
expect_error "nope.yaml: error: cannot open" $T fall "$tmp/nope.yaml" -o "$tmp/x"
printf 'dofs:\n  r_knee_y: {min: -10, max: 0, start: -5}\n' > "$tmp/short.yaml"
expect_error "short.yaml" $T fall $S --ranges "$tmp/short.yaml" -o "$tmp/x"
printf 'keyframe:\n  r_tail: {kp: 1, target: 0}\n' > "$tmp/badk.yaml"
expect_error "badk.yaml:2:3: error: the body has no DOF 'r_tail'" $T fall $S --keyframe "$tmp/badk.yaml" -o "$tmp/x"
[ -e "$tmp/x" ] && fail "a failed fall created its output folder"
mkdir "$tmp/ro" && chmod a-w "$tmp/ro"
if [ "$(id -u)" -ne 0 ]; then
    expect_error "not writable" $T fall $S -o "$tmp/ro"
fi
: > "$tmp/file"
expect_error "not a folder" $T fall $S -o "$tmp/file"
# an existing good result is not touched by a failing run
cp "$tmp/ok/report.yaml" "$tmp/before"
$T fall $S --keyframe "$tmp/badk.yaml" -o "$tmp/ok" 2>/dev/null && fail "bad keyframe accepted"
cmp -s "$tmp/before" "$tmp/ok/report.yaml" || fail "a failing run changed the previous report"
exit 0
