#!/bin/sh
# tentou evolve over MPI (make MPI=1, Open MPI from Debian): 1, 2 and 3 ranks give the
# fitness.csv and best.yaml of the program built without MPI, bit for bit; a rank killed with
# SIGKILL ends the job with an error and a valid checkpoint, and --resume on another rank count
# finishes exactly as a run never interrupted; the commands that do not share work refuse
# several ranks.
set -u
B=${B:-build}
MB=$B-mpi
T=$B/bin/tentou
S=models/scenarios/paper-push.yaml
command -v mpicc >/dev/null && command -v mpirun >/dev/null ||
    { echo "skipped: Open MPI is not installed (scripts/setup.sh installs openmpi-bin, libopenmpi-dev)"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# root may run the ranks here (a CI container); --oversubscribe: more ranks than cores
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
# Open MPI's own allocations outlive MPI_Finalize: not ours to report
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"

make -s --no-print-directory MPI=1 SAN="${SAN:-}" "$MB/bin/tentou" >"$tmp/build.log" 2>&1 ||
    { tail -20 "$tmp/build.log"; fail "make MPI=1 failed"; }
M=$MB/bin/tentou
$M --version | grep -q "built with MPI" || fail "the MPI build does not say so"

if [ "${SAN:-0}" = 1 ]; then gens=2 pop=8; else gens=4 pop=12; fi
args="$S --gens $gens --pop $pop --seed 3 --threads 1"
same() { # folder, reference: the same results (fitness.csv less its wall-clock column, the
         # best fall's report less its input paths, which a resume gives in full)
    cut -d, -f1-6 "$1/fitness.csv" > "$tmp/a.csv"; cut -d, -f1-6 "$2/fitness.csv" > "$tmp/b.csv"
    grep -Ev '^(scenario|body|ranges):' "$1/best/report.yaml" > "$tmp/a.yaml"
    grep -Ev '^(scenario|body|ranges):' "$2/best/report.yaml" > "$tmp/b.yaml"
    cmp -s "$tmp/a.csv" "$tmp/b.csv" && cmp -s "$1/best.yaml" "$2/best.yaml" &&
        cmp -s "$tmp/a.yaml" "$tmp/b.yaml"
}
$T evolve $args -o "$tmp/ref" > /dev/null 2>&1 || fail "the reference run failed"
for n in 1 2 3; do
    mpirun -n $n $M evolve $args -o "$tmp/r$n" > "$tmp/r$n.log" 2>&1 ||
        { tail -5 "$tmp/r$n.log"; fail "mpirun -n $n failed"; }
    same "$tmp/r$n" "$tmp/ref" || fail "$n ranks differ from the program without MPI"
done
grep -q "3 MPI ranks share every generation" "$tmp/r3.log" || fail "the run does not name its ranks"

# a rank killed mid-run: the job fails, the checkpoint stays valid, a resume on 3 ranks finishes
# as the run never interrupted
long="$S --gens 12 --pop $pop --seed 5 --threads 1"
$T evolve $long -o "$tmp/long-ref" > /dev/null 2>&1 || fail "the long reference failed"
mpirun -n 2 $M evolve $long -o "$tmp/killed" > "$tmp/killed.log" 2>&1 &
job=$!
n=0
while [ "$({ wc -l < "$tmp/killed/fitness.csv"; } 2>/dev/null || echo 0)" -lt 4 ] && [ $n -lt 1200 ]; do
    sleep 0.05; n=$((n + 1))
done
victim=$(pgrep -f "$M evolve $long -o $tmp/killed" | tail -1)
[ -n "$victim" ] || fail "no rank to kill"
kill -KILL "$victim"
wait $job && fail "the job succeeded with a rank killed"
grep -q "rank [0-9]* .*signal 9" "$tmp/killed.log" || fail "mpirun did not say which rank died: $(cat "$tmp/killed.log")"
[ -f "$tmp/killed/checkpoint.ga" ] || fail "no checkpoint after the kill"
ls "$tmp/killed" | grep -q '\.tmp' && fail "a temporary file was left"
mpirun -n 3 $M evolve --resume "$tmp/killed" > "$tmp/resume.log" 2>&1 ||
    { tail -5 "$tmp/resume.log"; fail "the resume on 3 ranks failed"; }
grep -q "resuming" "$tmp/resume.log" || fail "the resume did not resume"
same "$tmp/killed" "$tmp/long-ref" || fail "killed + resumed differs from the run never interrupted"

# the commands that run on one rank say so
mpirun -n 2 $M fall $S -o "$tmp/fall" > "$tmp/fall.log" 2>&1 && fail "fall ran on 2 ranks"
grep -q "runs on one MPI rank, not 2" "$tmp/fall.log" || fail "no message for fall on 2 ranks"
echo "evolve on 1, 2, 3 ranks = without MPI; a killed rank leaves a checkpoint that resumes exactly"
