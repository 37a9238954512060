#!/bin/sh
# `tentou urdf`: stdout and -o agree, --ranges sets the joint limits (degrees in the table,
# radians in the URDF), bad input exits non-zero with a message and leaves no file.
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
echo "tentou urdf: stdout = -o, 21 joints, ranges applied, bad input rejected"
exit 0
