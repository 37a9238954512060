#!/bin/sh
# `tentou sweep` on a 12-fall study: the table, its schema and the IMU files are the same bytes
# on 1 and 2 threads, one by one (--lanes 1) and side by side in the lanes, and after a SIGKILL
# mid-study resumed with --resume; a used folder and a changed study are refused. About 4 s
# (about 25 s under the sanitizers).
B=${B:-build}
T="$B/bin/tentou"
S=test/data/study/small.yaml
dir=$(mktemp -d "${TMPDIR:-/tmp}/tentou-sweep-XXXXXX") || exit 1
trap 'rm -rf "$dir"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

"$T" sweep "$S" -o "$dir/a" --threads 1 >"$dir/a.out" 2>"$dir/a.err" || { cat "$dir/a.err"; exit 1; }
[ "$(grep -vc '^#' "$dir/a/falls.csv")" = 13 ] || fail "falls.csv has not 12 rows and a header"
[ "$(ls "$dir/a/imu" | wc -l)" = 12 ] || fail "not one IMU file per fall"
[ -f "$dir/a/falls/000005/report.yaml" ] && [ -f "$dir/a/falls/000005/trajectory.bvh" ] ||
    fail "the per-fall report and BVH are missing"
grep -q '^# head_p_ais3: ' "$dir/a/falls.csv" || fail "the header comments lack a column"
# every column of the header row is in the schema, in order
hdr=$(grep -v '^#' "$dir/a/falls.csv" | head -1)
sch=$(sed -n 's/.*"name": "\([^"]*\)".*/\1/p' "$dir/a/falls.schema.json" | paste -sd, -)
[ "$hdr" = "$sch" ] || fail "the schema's columns differ from the table's"
# each row has every column, and the labels a value
awk -F, '!/^#/ { if (!n) n = NF; else if (NF != n) bad = 1 } END { exit bad }' \
    "$dir/a/falls.csv" || fail "rows of different widths"

"$T" sweep "$S" -o "$dir/b" --threads 2 >"$dir/b.out" 2>"$dir/b.err" || { cat "$dir/b.err"; exit 1; }
cmp "$dir/a/falls.csv" "$dir/b/falls.csv" || fail "2 threads give another table"
diff -r "$dir/a/imu" "$dir/b/imu" >/dev/null || fail "2 threads give other IMU files"

# one by one, the same bytes as side by side in the lanes: the table, IMU, reports and BVH
"$T" sweep "$S" -o "$dir/o" --threads 1 --lanes 1 >"$dir/o.out" 2>"$dir/o.err" ||
    { cat "$dir/o.err"; exit 1; }
cmp "$dir/a/falls.csv" "$dir/o/falls.csv" || fail "one by one gives another table"
diff -r "$dir/a/imu" "$dir/o/imu" >/dev/null || fail "one by one gives other IMU files"
diff -r "$dir/a/falls" "$dir/o/falls" >/dev/null || fail "one by one gives other reports or BVH"
# ... also for falls that blow up (10 kN pushes far off the links): rows saying so, no IMU file
printf 'scenario: ../../../models/scenarios/paper-push.yaml\ndesign: grid\nduration: 1.5\nvariables:\n  push:\n    magnitude: 10000\n    duration: [0.5, 2]\n    azimuth: [0, 180]\n    height: [-2, 2]\nimu:\n  rate: 100\n  sites:\n    - {name: waist, link: pelvis, offset: [0, 0, 0]}\n' \
    >"test/data/study/.blowup-$$.yaml"
"$T" sweep "test/data/study/.blowup-$$.yaml" -o "$dir/n1" --lanes 1 >/dev/null 2>&1 &&
    "$T" sweep "test/data/study/.blowup-$$.yaml" -o "$dir/n8" >/dev/null 2>&1 || fail "the blow-up study failed"
rm -f "test/data/study/.blowup-$$.yaml"
grep -q '^[0-9]*,nonfinite,' "$dir/n8/falls.csv" || fail "no fall of the blow-up study blew up"
diff -r "$dir/n1" "$dir/n8" >/dev/null || fail "one by one and the lanes differ on falls that blow up"

# killed with SIGKILL once a few falls are done, then resumed
"$T" sweep "$S" -o "$dir/c" --threads 1 >"$dir/c.out" 2>"$dir/c.err" &
pid=$!
n=0
while :; do
    rows=$(ls "$dir/c/rows" 2>/dev/null | grep -vc '\.tmp\.')
    [ "$rows" -ge 3 ] && break
    kill -0 "$pid" 2>/dev/null || break
    n=$((n + 1)); [ "$n" -gt 3000 ] && break
    sleep 0.02
done
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
[ -f "$dir/c/falls.csv" ] && fail "the sweep ended before it was killed (test too fast?)"
echo "killed after $(ls "$dir/c/rows" | grep -vc '\.tmp\.') of 12 falls"
"$T" sweep "$S" -o "$dir/c" --threads 2 --resume >"$dir/c2.out" 2>"$dir/c2.err" ||
    { cat "$dir/c2.err"; fail "the resume failed"; }
cmp "$dir/a/falls.csv" "$dir/c/falls.csv" || fail "the resumed table differs"
diff -r "$dir/a/imu" "$dir/c/imu" >/dev/null || fail "the resumed IMU files differ"
ls "$dir/c/rows" "$dir/c/imu" | grep -q '\.tmp\.' && fail "temporaries left behind"

# a used folder without --resume, and a resume with another study, are refused
"$T" sweep "$S" -o "$dir/a" >/dev/null 2>"$dir/e1" && fail "a used folder was accepted"
grep -q "holds a study already" "$dir/e1" || { cat "$dir/e1"; fail "no reason for the used folder"; }
sed 's/700, 1000/700, 900/' "$S" >"test/data/study/.changed-$$.yaml"
"$T" sweep "test/data/study/.changed-$$.yaml" -o "$dir/a" --resume >/dev/null 2>"$dir/e2" &&
    fail "a changed study was resumed"
rm -f "test/data/study/.changed-$$.yaml"
grep -q "differs from the one" "$dir/e2" || { cat "$dir/e2"; fail "no reason for the changed study"; }

# a study that changes nothing is the scenario's own fall: the same D and HIC15 as tentou fall
printf 'scenario: ../../../models/scenarios/paper-push.yaml\ndesign: grid\nvariables:\n  onset: 0\n' \
    >"test/data/study/.base-$$.yaml"
"$T" sweep "test/data/study/.base-$$.yaml" -o "$dir/d" >/dev/null 2>&1 || fail "the one-fall study failed"
rm -f "test/data/study/.base-$$.yaml"
"$T" fall models/scenarios/paper-push.yaml -o "$dir/f" >/dev/null || fail "tentou fall failed"
want=$(sed -n 's/^damage: \([0-9.e+-]*\).*/\1/p' "$dir/f/report.yaml")
got=$(grep -v '^#' "$dir/d/falls.csv" | awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "damage") c = i } NR == 2 { print $c }')
awk -v a="$want" -v b="$got" 'BEGIN { exit !(a > 0 && (a - b) < 1e-6 * a && (b - a) < 1e-6 * a) }' ||
    fail "the study's fall has D = $got, tentou fall D = $want"

# a body the scenario's step cannot integrate (a 40 kg, 1.45 m female: a too light hand for the
# floor) is a row of its own, status unstable, not a failed sweep
printf 'scenario: ../../../models/scenarios/paper-push.yaml\ndesign: grid\nvariables:\n  body: {sex: female, stature: 1.45, mass: 40}\n' \
    >"test/data/study/.light-$$.yaml"
"$T" sweep "test/data/study/.light-$$.yaml" -o "$dir/l" >/dev/null 2>&1 || fail "the light body failed the sweep"
rm -f "test/data/study/.light-$$.yaml"
grep -q '^0,unstable,' "$dir/l/falls.csv" || fail "the light body's row is not marked unstable"

[ "$fails" -eq 0 ] || exit 1
echo "sweep: identical on 1 and 2 threads, one by one and in lanes, and after kill + resume"
