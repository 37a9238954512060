#!/bin/sh
# Results that no refactoring may change: the paper's push on the elderly table (report.yaml),
# and a short fixed evolution (fitness.csv without its wall-clock column), byte for byte
# against the files kept in test/ref/. Regenerate them only for a change meant to alter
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
for threads in 1 2; do
    $T evolve $S --ranges $R --gens 3 --pop 8 --seed 7 --threads $threads -o "$tmp/evo$threads" \
        > /dev/null 2>&1 || fail "evolve failed ($threads threads)"
    cut -d, -f1-6 "$tmp/evo$threads/fitness.csv" > "$tmp/fitness$threads.csv"
    cmp "$tmp/fitness$threads.csv" test/ref/evolve-elderly-fitness.csv || {
        diff "$tmp/fitness$threads.csv" test/ref/evolve-elderly-fitness.csv | head -20
        fail "the evolution's fitness.csv changed ($threads threads)"
    }
done
echo "report.yaml and fitness.csv match test/ref/"
