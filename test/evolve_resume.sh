#!/bin/sh
# `tentou evolve` killed with SIGKILL mid-run and resumed ends byte-identical to a run that was
# never interrupted (fitness.csv without its timing column, best.yaml, the best fall); the
# uninterrupted run uses 1 thread and the killed one 2, so this also checks thread-count
# independence. A row written after the last checkpoint (a kill between the two) is dropped.
B=${B:-build}
T="$B/bin/tentou"
dir=$(mktemp -d "${TMPDIR:-/tmp}/tentou-evolve-XXXXXX") || exit 1
trap 'rm -rf "$dir"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
# the sanitizer build is several times slower: fewer generations
if [ "${SAN:-0}" = 1 ]; then gens=5; killat=2; else gens=10; killat=4; fi
args="models/scenarios/paper-push.yaml --ranges models/ranges/adult-30-50.yaml --pop 6 --gens $gens --seed 11"

# shellcheck disable=SC2086
"$T" evolve $args --threads 1 -o "$dir/a" >"$dir/a.out" 2>"$dir/a.err" || { cat "$dir/a.err"; exit 1; }

# the same run on 2 threads, killed once $killat generations are in fitness.csv
# shellcheck disable=SC2086
"$T" evolve $args --threads 2 -o "$dir/b" >"$dir/b.out" 2>"$dir/b.err" &
pid=$!
n=0
while :; do
    rows=0
    [ -f "$dir/b/fitness.csv" ] && rows=$(($(wc -l <"$dir/b/fitness.csv") - 1))
    [ "$rows" -ge "$killat" ] && break
    kill -0 "$pid" 2>/dev/null || break
    n=$((n + 1)); [ "$n" -gt 6000 ] && break
    sleep 0.02
done
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
[ -f "$dir/b/summary.yaml" ] && fail "the run ended before it was killed (test too fast?)"
[ -f "$dir/b/checkpoint.ga" ] || fail "no checkpoint after $killat generations"
g=$(sed -n 's/^generation \([0-9]*\)$/\1/p' "$dir/b/checkpoint.ga")
echo "killed at checkpoint generation $g of $gens"
# a row past the checkpoint, as if killed between the row and the checkpoint
echo "$((g + 1)),1,2,3,4,5,6" >>"$dir/b/fitness.csv"

"$T" evolve --resume "$dir/b" >"$dir/r.out" 2>"$dir/r.err" || fail "resume failed: $(cat "$dir/r.err")"
grep -q "resuming .* at generation $g" "$dir/r.err" || fail "no 'resuming' message: $(cat "$dir/r.err")"

cut -d, -f1-6 "$dir/a/fitness.csv" >"$dir/a.csv"
cut -d, -f1-6 "$dir/b/fitness.csv" >"$dir/b.csv"
[ "$(wc -l <"$dir/a.csv")" -eq $((gens + 2)) ] || fail "fitness.csv of the full run has $(wc -l <"$dir/a.csv") lines"
cmp -s "$dir/a.csv" "$dir/b.csv" || { fail "fitness.csv differs"; diff "$dir/a.csv" "$dir/b.csv"; }
cmp -s "$dir/a/best.yaml" "$dir/b/best.yaml" || fail "best.yaml differs"
cmp -s "$dir/a/initial-best.yaml" "$dir/b/initial-best.yaml" || fail "initial-best.yaml differs"
for f in best/trajectory.csv initial-best/trajectory.csv best/trajectory.bvh; do
    grep -v '^#' "$dir/a/$f" >"$dir/x"; grep -v '^#' "$dir/b/$f" >"$dir/y"
    cmp -s "$dir/x" "$dir/y" || fail "$f differs"
done
for k in initial_damage final_damage reduction_percent evaluations; do
    [ "$(grep "^$k:" "$dir/a/summary.yaml")" = "$(grep "^$k:" "$dir/b/summary.yaml")" ] ||
        fail "summary.yaml's $k differs"
done

# independent checks of the outputs: the best row is the lowest so far and never rises;
# best.yaml replayed by 'tentou fall' gives the summary's final damage; D fell or held
awk -F, 'NR > 1 { if (NR > 2 && $2 > prev) bad = 1; prev = $2; if ($2 > $4 || $3 < $2) bad = 1 }
         END { exit bad }' "$dir/a/fitness.csv" || fail "best rises or exceeds mean/worst"
final=$(sed -n 's/^final_damage: \([^ ]*\).*/\1/p' "$dir/a/summary.yaml")
init=$(sed -n 's/^initial_damage: \([^ ]*\).*/\1/p' "$dir/a/summary.yaml")
last=$(tail -1 "$dir/a/fitness.csv" | cut -d, -f2)
first=$(sed -n 2p "$dir/a/fitness.csv" | cut -d, -f2)
[ "$final" = "$last" ] || fail "final_damage $final is not the last row's best $last"
[ "$init" = "$first" ] || fail "initial_damage $init is not generation 0's best $first"
"$T" fall models/scenarios/paper-push.yaml --ranges models/ranges/adult-30-50.yaml \
    --keyframe "$dir/a/best.yaml" -o "$dir/replay" >/dev/null || fail "tentou fall --keyframe best.yaml"
replay=$(sed -n 's/^damage: \([^ ]*\).*/\1/p' "$dir/replay/report.yaml")
awk -v a="$replay" -v b="$final" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 1e-6 * b) }' ||
    fail "best.yaml replays to D = $replay, the GA found $final"
grep -q "^    head: {weight: 3, peak_force: " "$dir/a/summary.yaml" || fail "no per-link peaks in summary.yaml"
[ -s "$dir/a/best/report.yaml" ] && [ -s "$dir/a/initial-best/trajectory.bvh" ] || fail "fall files missing"
echo "D $init -> $final over $gens generations; kill + resume and 1 vs 2 threads identical"
[ "$fails" -eq 0 ]
