#!/bin/sh
# The sensitivity study's scenarios (models/scenarios/sensitivity/) are the paper's push with
# the one change each names: after their two header lines and the deeper relative paths, each
# differs from paper-push.yaml in at most four lines, loads, and falls with another damage
# under one reflex keyframe (without one, the reflex holds the stance and the onset is moot).
set -u
B=${B:-build}
T=$B/bin/tentou
base=models/scenarios/paper-push.yaml
export TN_PAPER_MPI=0 # its runs as processes (test/mpi.sh tests them as one MPI job)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# under the sanitizers a fall costs ten times as much: there, three variants fall and the
# study runs two variants (the file checks stay whole)
if [ "${SAN:-0}" = 1 ]; then
    falling="onset-150ms kv-half weights-head" studied="stance-shared init-stance"
else
    falling=all studied="baseline push-low stance-shared init-stance"
fi

printf 'keyframe:\n  r_hip_y: {kp: 300, target: 60}\n  l_hip_y: {kp: 300, target: 60}\n' > "$tmp/k.yaml"
$T fall $base --keyframe "$tmp/k.yaml" -o "$tmp/base" > "$tmp/base.out" || fail "the baseline fall failed"
d0=$(sed -n 's/^damage: \([0-9.]*\).*/\1/p' "$tmp/base/report.yaml")
n=0
for v in models/scenarios/sensitivity/*.yaml; do
    name=$(basename "$v" .yaml)
    head -1 "$v" | grep -q "^# Sensitivity variant '$name' of the paper's push: " ||
        fail "$v: the first line does not say which variant it is"
    tail -n +3 "$v" | sed 's@\.\./\.\./@../@' > "$tmp/$name.yaml"
    changed=$(diff "$base" "$tmp/$name.yaml" | grep -c '^>')
    [ "$changed" -ge 1 ] && [ "$changed" -le 4 ] ||
        fail "$v differs from $base in $changed lines (1 to 4 expected)"
    n=$((n + 1))
    [ "$falling" = all ] || echo " $falling " | grep -q " $name " || continue
    $T fall "$v" --keyframe "$tmp/k.yaml" -o "$tmp/$name" > /dev/null || fail "$v does not fall"
    d=$(sed -n 's/^damage: \([0-9.]*\).*/\1/p' "$tmp/$name/report.yaml")
    [ -n "$d" ] && [ "$d" != "$d0" ] || fail "$v: damage $d, the same as the baseline's ($d0)"
done
[ "$n" -ge 10 ] || fail "only $n variants"

# the shared stance: the adult table's ranges with the elderly table's start angles
a=models/ranges/adult-30-50.yaml e=models/ranges/elderly-65-85.yaml
x=models/ranges/adult-30-50-elderly-stance.yaml
[ "$(grep -E '^ +(min|max):' $x)" = "$(grep -E '^ +(min|max):' $a)" ] || fail "$x: ranges differ from $a"
[ "$(grep -E '^ +start:' $x | awk '{print $2}')" = "$(grep -E '^ +start:' $e | awk '{print $2}')" ] ||
    fail "$x: start angles differ from $e"

# the study's runner and report, tiny: the baseline and two variants, 2 seeds x 2 generations
for v in $studied; do
    sh scripts/sensitivity.sh --seeds 2 --gens 2 --pop 6 --jobs 2 --only $v -o "$tmp/study" \
        > "$tmp/study-$v.out" 2>&1 || { tail -5 "$tmp/study-$v.out"; fail "sensitivity.sh --only $v"; }
done
rows=$(grep -c '^| \*\*' "$tmp/study/sensitivity.md")
[ "$rows" -eq "$(echo $studied | wc -w)" ] || fail "sensitivity.md has $rows rows, expected $(echo $studied | wc -w)"
grep -q 'init_spread: 0.1}' "$tmp/study/init-stance/runs/adult-30-50/seed1/summary.yaml" ||
    fail "init-stance did not run with the near-stance GA file"
grep -q 'adult-30-50-elderly-stance,' "$tmp/study/stance-shared/data/runs.csv" ||
    fail "stance-shared did not run the adults from the elderly stance"
grep -q '^| \*\*init-stance\*\*: the initial population near the stance' "$tmp/study/sensitivity.md" ||
    fail "sensitivity.md does not describe init-stance"
grep -Eq '\| \*\*(holds|fails|not shown)\*\*; start: [^|]*; end: [^|]*\|$' "$tmp/study/sensitivity.md" || fail "no verdict"
sh scripts/sensitivity.sh --only nope -o "$tmp/study" > "$tmp/nope.out" 2>&1 && fail "--only nope accepted"
grep -q "no variant 'nope'" "$tmp/nope.out" || fail "no message for --only nope"
echo "$n sensitivity variants: each the paper's push with one change, each falling differently; the study runs"
