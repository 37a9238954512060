#!/bin/sh
# Results that no refactoring may change: the paper's push on the elderly table (report.yaml),
# and a short fixed evolution of each group (fitness.csv without its wall-clock column), byte
# for byte against the files kept in test/ref/ (made before the lanes handed a generation's
# last falls to narrower lanes, so they hold that path to the old one's bits too). Regenerate them only for a change meant to alter
# results, and say why in the commit.
set -u
B=${B:-build}
T=$B/bin/tentou
S=models/scenarios/paper-push.yaml
R=models/ranges/elderly-65-85.yaml
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

$T fall $S --ranges $R -o "$tmp/fall" > /dev/null || fail "fall failed"
cmp "$tmp/fall/report.yaml" test/ref/fall-elderly-report.yaml || {
    diff "$tmp/fall/report.yaml" test/ref/fall-elderly-report.yaml | head -20
    fail "the fall's report.yaml changed"
}
for group in elderly-65-85 adult-30-50; do
    ref=test/ref/evolve-${group%%-*}-fitness.csv
    for threads in 1 2; do
        out="$tmp/evo-$group-$threads"
        $T evolve $S --ranges models/ranges/$group.yaml --gens 3 --pop 8 --seed 7 \
            --threads $threads -o "$out" > /dev/null 2>&1 ||
            fail "evolve failed ($group, $threads threads)"
        cut -d, -f1-6 "$out/fitness.csv" > "$out.csv"
        cmp "$out.csv" "$ref" || {
            diff "$out.csv" "$ref" | head -20
            fail "the evolution's fitness.csv changed ($group, $threads threads)"
        }
    done
done
echo "report.yaml and fitness.csv match test/ref/"
