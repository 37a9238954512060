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
hdr=$(grep -m1 "^time," "$tmp/ok/trajectory.csv")
echo "$hdr" | grep -q "^time,root_x,root_y,root_z,root_qw" || fail "trajectory header"
echo "$hdr" | grep -q "r_knee_y" || fail "no DOF columns"
echo "$hdr" | grep -q "head_x,head_y,head_z" || fail "no link columns"
# the header comments say what each column is and its unit
grep -q "^# column time: simulated time (s)$" "$tmp/ok/trajectory.csv" || fail "no unit of time"
grep -q "^# column root_x,root_y,root_z: .*(m; z up)$" "$tmp/ok/trajectory.csv" || fail "no unit of the root position"
grep -q "^# column root_qw,.*quaternion" "$tmp/ok/trajectory.csv" || fail "no note on the quaternion"
grep -q "^# column waist_y .. l_ankle_y: the 21 joint angles.*(rad)$" "$tmp/ok/trajectory.csv" || fail "no unit of the angles"
grep -q "^# column pelvis_x,pelvis_y,pelvis_z .. l_foot_z: .*(m)$" "$tmp/ok/trajectory.csv" || fail "no unit of the link positions"
# the report names files by clean paths, and no peak time for a link that never touched
grep -qx "body: models/humanoid.yaml" "$tmp/ok/report.yaml" || fail "body path: $(grep body: "$tmp/ok/report.yaml")"
$T fall ./models/../models/scenarios/paper-push.yaml -o "$tmp/detour" > /dev/null || fail "fall by a detour"
grep -qx "scenario: models/scenarios/paper-push.yaml" "$tmp/detour/report.yaml" || fail "scenario path not clean"
grep -qx "# scenario: models/scenarios/paper-push.yaml" "$tmp/detour/trajectory.csv" || fail "header path not clean"
grep -qx "# body: models/humanoid.yaml" "$tmp/ok/trajectory.csv" || fail "trajectory body path"
awk '/^  [a-z_]+:$/{l=$1} /first_impact: null/{n[l]=1} /peak_time: null/{p[l]=1}
     END{for(k in n) if(!p[k]) exit 1; for(k in p) if(!n[k]) exit 1; exit length(n) ? 0 : 1}' \
    "$tmp/ok/report.yaml" || fail "peak_time is not null exactly for the links that never touched"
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
expect_error "tentou fall: error: unknown option '--color'" $T fall $S --color -o "$tmp/x"
expect_error "(see 'tentou fall --help')" $T fall $S --color -o "$tmp/x"
expect_error "needs an output folder" $T fall $S
expect_error "needs a SCENARIO" $T fall -o "$tmp/x"
expect_error "option --ranges needs a value" $T fall $S -o "$tmp/x" --ranges
expect_error "tentou fall: $tmp/nope.yaml: error: cannot open.*: No such file or directory" $T fall "$tmp/nope.yaml" -o "$tmp/x"
# another kind of file in the scenario's place says what it is
expect_error "elderly-65-85.yaml:[0-9]*:1: error: this is a joint-range table (top-level 'dofs'), not a scenario; give it with --ranges" \
    $T fall models/ranges/elderly-65-85.yaml -o "$tmp/x"
expect_error "humanoid.yaml:[0-9]*:1: error: this is a body file" $T fall models/humanoid.yaml -o "$tmp/x"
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
# a folder that holds anything is refused, unless --force
cp "$tmp/ok/report.yaml" "$tmp/before"
expect_error "tentou fall: $tmp/ok: error: the folder is not empty; give --force" $T fall $S -o "$tmp/ok"
cmp -s "$tmp/before" "$tmp/ok/report.yaml" || fail "a refused run changed the previous report"
$T fall $S --keyframe "$tmp/k.yaml" -o "$tmp/ok" --force > /dev/null || fail "--force was refused"
cmp -s "$tmp/kf/report.yaml" "$tmp/ok/report.yaml" || fail "--force did not write the new fall"
cp "$tmp/ok/report.yaml" "$tmp/before"
# an existing good result is not touched by a failing run
$T fall $S --keyframe "$tmp/badk.yaml" -o "$tmp/ok" --force 2>/dev/null && fail "bad keyframe accepted"
cmp -s "$tmp/before" "$tmp/ok/report.yaml" || fail "a failing run changed the previous report"
exit 0
