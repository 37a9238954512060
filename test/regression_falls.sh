#!/bin/sh
# REGRESSION VALUES, not independent ones: D, the head's HIC15 and every link's peak vertical
# floor force of the paper's push (models/scenarios/paper-push.yaml) on each of the three range
# tables (the paper's elderly Table 1, adult variants A and B), against the values pinned in test/ref/regression-falls.txt, to a relative
# 1e-6 (a fall repeats bit for bit; the margin only absorbs the report's printed digits). They
# say the physics did not move, not that it is right: the analytic tests say that. Regenerate
# them only for a change meant to alter results, with the reason in the commit:
#   sh test/regression_falls.sh --write
set -u
B=${B:-build}
T=$B/bin/tentou
REF=test/ref/regression-falls.txt
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# the pinned quantities of one report.yaml, one "table quantity value" line each
values() { # table report.yaml
    awk -v t="$1" '
        /^damage:/ { print t, "D", $2 }
        /^  hic15:/ { print t, "hic15", $2 }
        /^links:/ { on = 1 }
        on && /^  [a-z_]+:$/ { link = substr($1, 1, length($1) - 1) }
        on && /^    peak_force:/ { print t, "peak_force." link, $2 }' "$2"
}

for r in models/ranges/elderly-65-85.yaml models/ranges/adult-30-50.yaml models/ranges/adult-30-50-b.yaml; do
    name=$(basename "$r" .yaml)
    "$T" fall models/scenarios/paper-push.yaml --ranges "$r" -o "$tmp/$name" >/dev/null \
        || { echo "FAIL: the fall on $r failed"; exit 1; }
    values "$name" "$tmp/$name/report.yaml"
done > "$tmp/now.txt"

if [ "${1:-}" = --write ]; then
    { echo "# REGRESSION VALUES (what the code gave, not independent truths): written by"; echo "# sh test/regression_falls.sh --write, which says when they may be regenerated"; cat "$tmp/now.txt"; } > "$REF"
    echo "wrote $REF"; exit 0
fi
[ "$(wc -l < "$tmp/now.txt")" -eq "$(grep -vc '^#' "$REF")" ] \
    || { echo "FAIL: $(wc -l < "$tmp/now.txt") values now, $(grep -vc '^#' "$REF") pinned"; exit 1; }
awk 'NR == FNR { if ($0 !~ /^#/) pinned[$1 " " $2] = $3; next }
     { key = $1 " " $2; n++
       if (!(key in pinned)) { print "FAIL: " key " is not pinned"; bad++; next }
       p = pinned[key]; d = $3 - p; if (d < 0) d = -d; s = p < 0 ? -p : p
       if (d > 1e-6 * s + 1e-6) { print "FAIL: " key " = " $3 ", pinned " p; bad++ } }
     END { if (bad) exit 1; print "regression values: " n " of D, HIC15 and peak forces as pinned" }' \
    "$REF" "$tmp/now.txt"
