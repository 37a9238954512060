#!/bin/sh
# make paper's script (scripts/paper.sh) end to end on a tiny experiment: runs at once on shared
# lanes (tentou batch --shared), the report and its figures; a signal to the script stops every
# run at a checkpoint (exit 130), and a second call resumes them and ends with the fitness.csv
# and best.yaml of a call never interrupted; --processes (runs side by side as processes) gives
# the same files. (SIGTERM here: a background job of a non-interactive shell, as this one
# is, starts with SIGINT ignored, and Ctrl-C in a terminal reaches the runs directly anyway.)
B=${B:-build}
export B
command -v gnuplot >/dev/null || { echo "skipped: gnuplot is missing"; exit 77; }
command -v python3 >/dev/null || { echo "skipped: python3 is missing"; exit 77; }
dir=$(mktemp -d "${TMPDIR:-/tmp}/tentou-paper-XXXXXX") || exit 1
trap 'rm -rf "$dir"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
# every run of the paper folder $1 ends with the fitness.csv (but for its timing column) and
# best.yaml of the uninterrupted call's ($dir/a); $2 says how $1 was made
same_as_a() {
    for g in elderly-65-85 adult-30-50; do
        for s in 1 2; do
            cut -d, -f1-6 "$dir/a/runs/$g/seed$s/fitness.csv" >"$dir/fa"
            cut -d, -f1-6 "$1/runs/$g/seed$s/fitness.csv" >"$dir/fb"
            cmp -s "$dir/fa" "$dir/fb" || fail "$g seed $s: fitness.csv differs $2"
            cmp -s "$dir/a/runs/$g/seed$s/best.yaml" "$1/runs/$g/seed$s/best.yaml" ||
                fail "$g seed $s: best.yaml differs $2"
        done
    done
}
if [ "${SAN:-0}" = 1 ]; then gens=4; else gens=10; fi
args="--seeds 2 --pop 8 --jobs 2 --no-mpi" # on shared lanes (test/mpi.sh: one MPI job)

# bad options: a clear error, nothing started
# shellcheck disable=SC2086
sh scripts/paper.sh $args --jobs 0 -o "$dir/bad" >"$dir/bad.out" 2>&1 && fail "--jobs 0 accepted"
grep -q "jobs must be at least 1" "$dir/bad.out" ||
    fail "no message for --jobs 0: $(cat "$dir/bad.out")"
[ -d "$dir/bad/runs" ] && fail "--jobs 0 started runs"

# never interrupted
# shellcheck disable=SC2086
sh scripts/paper.sh $args --gens "$gens" -o "$dir/a" >"$dir/a.out" 2>&1 ||
    { cat "$dir/a.out"; fail "the uninterrupted call failed"; }
for f in report.md fig2-damage.png fig3-head.png data/runs.csv; do
    [ -s "$dir/a/$f" ] || fail "no $f"
done
grep -q "^## 1. The GA lowers the damage" "$dir/a/report.md" || fail "report.md lacks section 1"
grep -q "the runs at once on 2 shared worker thread(s)" "$dir/a/report.md" ||
    fail "report.md does not say the runs shared their lanes"
grep -q "the 4 runs at once on 2 shared worker threads" "$dir/a.out" ||
    fail "paper.sh does not say the runs share their lanes: $(cat "$dir/a.out")"
[ "$(grep -c "evolving 8 x $gens" "$dir/a.out")" = 4 ] ||
    fail "not 4 runs started: $(cat "$dir/a.out")"

# the same as processes side by side
# shellcheck disable=SC2086
sh scripts/paper.sh $args --processes --gens "$gens" -o "$dir/p" >"$dir/p.out" 2>&1 ||
    { cat "$dir/p.out"; fail "the call with --processes failed"; }
grep -q "2 run(s) side by side" "$dir/p/report.md" ||
    fail "report.md does not say the runs went side by side"
same_as_a "$dir/p" "with --processes"

# interrupted once the first two runs have checkpoints, then resumed by a second call
# shellcheck disable=SC2086
sh scripts/paper.sh $args --gens 300 -o "$dir/b" >"$dir/b.out" 2>&1 &
pid=$!
n=0
until [ -f "$dir/b/runs/elderly-65-85/seed1/checkpoint.ga" ] &&
      [ -f "$dir/b/runs/adult-30-50/seed1/checkpoint.ga" ]; do
    kill -0 "$pid" 2>/dev/null || break
    n=$((n + 1)); [ "$n" -gt 3000 ] && break
    sleep 0.02
done
kill -TERM "$pid"
wait "$pid"
rc=$?
[ "$rc" = 130 ] || fail "an interrupted call exits $rc, not 130: $(cat "$dir/b.out")"
grep -q "run again to resume" "$dir/b.out" || fail "no word on resuming: $(cat "$dir/b.out")"
for g in elderly-65-85 adult-30-50; do
    grep -q "checkpoint is saved" "$dir/b/runs/$g/seed1.log" || fail "$g seed 1 did not save"
    c=$(sed -n 's/^generation \([0-9]*\)$/\1/p' "$dir/b/runs/$g/seed1/checkpoint.ga")
    echo "$g seed 1 stopped at generation $c"
    [ "${c:-99}" -lt "$gens" ] || fail "$g stopped too late ($c) for the test"
done
saved=$(ls "$dir"/b/runs/*/seed*/checkpoint.ga | wc -l) # on shared lanes: all four started
# shellcheck disable=SC2086
sh scripts/paper.sh $args --gens "$gens" -o "$dir/b" >"$dir/b2.out" 2>&1 ||
    { cat "$dir/b2.out"; fail "the resuming call failed"; }
[ "$(grep -c "resuming to $gens generations" "$dir/b2.out")" = "$saved" ] ||
    fail "not the $saved runs with a checkpoint resumed: $(cat "$dir/b2.out")"
same_as_a "$dir/b" "after the resume"
[ -s "$dir/b/report.md" ] || fail "no report after the resume"
[ "$fails" = 0 ] || exit 1
echo "4 runs on shared lanes = side by side; interrupted and resumed = never interrupted"
