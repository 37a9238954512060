#!/bin/sh
# `tentou urdf`: stdout and -o agree, --ranges sets the joint limits (degrees in the table,
# radians in the URDF), bad input exits non-zero with a message and leaves no file; a robot
# with a massless link is refused, and --bound-mass/--bound-inertia raise it, named.
set -u
B=${B:-build}
T=$B/bin/tentou
dir=$(mktemp -d "${TMPDIR:-/tmp}/tn_urdf_cli.XXXXXX") || exit 1
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$T" urdf models/humanoid.yaml > "$dir/stdout.urdf" || fail "urdf to stdout"
"$T" urdf models/humanoid.yaml -o "$dir/file.urdf" || fail "urdf -o"
cmp -s "$dir/stdout.urdf" "$dir/file.urdf" || fail "stdout and -o differ"
[ "$(ls "$dir")" = "file.urdf
stdout.urdf" ] || fail "a temporary file was left: $(ls "$dir")"
n=$(grep -c 'type="revolute"' "$dir/file.urdf")
[ "$n" -eq 21 ] || fail "21 revolute joints expected, got $n"
grep -q '<joint name="r_knee_y" type="revolute">' "$dir/file.urdf" \
    || fail "joint names are DOF names"
[ "$(grep -c '<link ' "$dir/file.urdf")" -gt 15 ] || fail "intermediate links missing"
tail -n 1 "$dir/file.urdf" | grep -qx '</robot>' || fail "document not closed"
# the file says what it is for, and that MuJoCo wants `tentou mjcf` instead
grep -q "For kinematics and dynamics tools" "$dir/file.urdf" || fail "no note of its purpose"
grep -q "For MuJoCo write MJCF with .tentou mjcf." "$dir/file.urdf" || fail "no MuJoCo note"

# the elderly table: waist_y from -13 to -1 degrees
table=models/ranges/elderly-65-85.yaml
"$T" urdf models/humanoid.yaml --ranges $table -o "$dir/old.urdf" \
    || fail "urdf --ranges"
awk '/<joint name="waist_y"/ { on = 1 } on && /<limit/ { print; exit }' "$dir/old.urdf" \
    > "$dir/limit.txt"
lo=$(sed 's/.*lower="\([^"]*\)".*/\1/' "$dir/limit.txt")
hi=$(sed 's/.*upper="\([^"]*\)".*/\1/' "$dir/limit.txt")
want_lo=$(grep -A3 '^  waist_y:' $table | sed -n 's/^ *min: *\([-0-9.]*\).*/\1/p')
want_hi=$(grep -A3 '^  waist_y:' $table | sed -n 's/^ *max: *\([-0-9.]*\).*/\1/p')
awk -v a="$lo" -v b="$hi" -v x="$want_lo" -v y="$want_hi" 'BEGIN {
    d = 3.14159265358979323846 / 180
    if (x == "" || y == "" || (a - x * d) ^ 2 > 1e-24 || (b - y * d) ^ 2 > 1e-24) exit 1 }' \
    || fail "waist_y limits $lo $hi, expected $want_lo $want_hi degrees"

# bad input: exit codes and messages, no output file
"$T" urdf "$dir/missing.yaml" -o "$dir/bad.urdf" 2> "$dir/err.txt"
[ $? -eq 1 ] || fail "missing body: exit 1 expected"
grep -q 'missing.yaml' "$dir/err.txt" || fail "the error names the file"
[ ! -e "$dir/bad.urdf" ] || fail "output written for a bad body"
"$T" urdf 2> /dev/null; [ $? -eq 2 ] || fail "no argument: exit 2 expected"
"$T" urdf models/humanoid.yaml --bogus 2> /dev/null; [ $? -eq 2 ] || fail "unknown option: exit 2"
"$T" urdf models/humanoid.yaml -o 2> /dev/null; [ $? -eq 2 ] || fail "-o without a file: exit 2"
"$T" urdf models/humanoid.yaml -o /nonexistent-dir/x.urdf 2> "$dir/err.txt"
[ $? -eq 1 ] || fail "unwritable output: exit 1 expected"
grep -q 'nonexistent-dir' "$dir/err.txt" || fail "the error names the output"
"$T" urdf --help | grep -q 'usage: tentou urdf' || fail "--help"
"$T" urdf --help | grep -q -- '--bound-mass KG' || fail "--help names --bound-mass"

# a robot with a massless hand (test/data/urdf/massless-leaf.urdf): refused with the DOF named
# and the remedy, no file; --bound-mass and --bound-inertia raise it, and the notes name it
leaf=test/data/urdf/massless-leaf.urdf
"$T" urdf $leaf -o "$dir/leaf.urdf" 2> "$dir/err.txt"
[ $? -eq 1 ] || fail "massless hand: exit 1 expected"
grep -q "massless-leaf.urdf: error: link 'hand' and every link below it have no mass or no inertia about the axis of DOF 'wrist': the mass matrix is singular; give them mass and inertia (tentou urdf --bound-mass KG --bound-inertia KGM2)" "$dir/err.txt" \
    || fail "massless hand: $(cat "$dir/err.txt")"
[ ! -e "$dir/leaf.urdf" ] || fail "output written for a refused robot"
"$T" urdf $leaf --bound-mass 0.01 --bound-inertia 1e-6 -o "$dir/leaf.urdf" 2> "$dir/err.txt" \
    || fail "bounded hand: $(cat "$dir/err.txt")"
grep -qx "tentou urdf: $leaf: 0 fixed joints merged into their parents; no collision geometry: no link touches the floor; the mass of 1 link raised to 0.01 kg; principal inertias of 1 link raised to 1e-06 kg m^2" "$dir/err.txt" \
    || fail "the bounds' note: $(cat "$dir/err.txt")"
grep -qx "tentou urdf: $leaf: mass raised to 0.01 kg: hand" "$dir/err.txt" \
    || fail "the link whose mass was raised: $(cat "$dir/err.txt")"
grep -qx "tentou urdf: $leaf: principal inertia raised to 1e-06 kg m^2: hand" "$dir/err.txt" \
    || fail "the link whose inertia was raised: $(cat "$dir/err.txt")"
grep -A3 '<link name="hand">' "$dir/leaf.urdf" | grep -q '<mass value="0.01"/>' \
    || fail "the hand's mass in the URDF written"
"$T" urdf "$dir/leaf.urdf" -o "$dir/again.urdf" 2> "$dir/err.txt" \
    || fail "the bounded robot read back: $(cat "$dir/err.txt")"
grep -q "raised" "$dir/err.txt" && fail "a bound reported without bounds: $(cat "$dir/err.txt")"
"$T" urdf models/humanoid.yaml --bound-mass 0.01 2> "$dir/err.txt"
[ $? -eq 2 ] || fail "--bound-mass on a body file: exit 2 expected"
grep -q "apply to a robot's URDF" "$dir/err.txt" || fail "bounds on a body: $(cat "$dir/err.txt")"
"$T" urdf $leaf --bound-mass -1 2> /dev/null; [ $? -eq 2 ] || fail "--bound-mass -1: exit 2"
echo "tentou urdf: stdout = -o, 21 joints, ranges applied, bad input rejected, massless links bounded"
exit 0
