#!/bin/sh
# tentou evolve and sweep over MPI (make MPI=1, Open MPI from Debian): 1, 2 and 3 ranks give
# the fitness.csv and best.yaml, or the dataset folder (table, schema, rows, IMU and per-fall
# files), of the program built without MPI, bit for bit; a rank killed with SIGKILL ends the
# job with an error and a valid checkpoint (or rows), and --resume on another rank count
# finishes exactly as a run never interrupted; TENTOU_MPI_STATS counts the messages; the paper's
# grid as one MPI job (tentou batch) gives the runs of the program without MPI; the commands
# that do not share work refuse several ranks; a sweep's filmstrips are drawn by rank 0 alone,
# the same as without MPI. About 45-70 s here under load (18 s of CPU), most
# of it the evolutions and mpirun's starts (the sweeps of 72 short falls take a second each).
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
    TENTOU_MPI_STATS=$((n == 2)) mpirun -n $n $M evolve $args -o "$tmp/r$n" > "$tmp/r$n.log" 2>&1 ||
        { tail -5 "$tmp/r$n.log"; fail "mpirun -n $n failed"; }
    same "$tmp/r$n" "$tmp/ref" || fail "$n ranks differ from the program without MPI"
done
grep -q "3 MPI ranks share every generation" "$tmp/r3.log" || fail "the run does not name its ranks"
cp "$tmp/r2.log" "$tmp/stats.log"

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

# the communication counted: per generation one allreduce of the population's fitness (pop
# doubles) and one of the stop (an int), 2(N-1) messages each (docs/mpi.md)
grep -q "^mpi: 2 ranks, $((gens + 1)) generations: per generation 2.00 collectives, 4.00 messages, $((2 * 8 * pop + 8)) bytes;" "$tmp/stats.log" ||
    fail "no message counts for evolve: $(cat "$tmp/stats.log")"

# sweep: a study of 72 short falls (IMU, extra files for four of them) on 1, 2 and 3 ranks, each
# rank's part through the lanes, is the folder of the program without MPI running them one by
# one, and the other ranks leave no scratch behind
st=test/data/study/mpi.yaml
export TMPDIR="$tmp/scratch"
mkdir -p "$TMPDIR"
$T sweep $st --threads 1 --lanes 1 -o "$tmp/sweep-ref" > /dev/null 2>&1 || fail "the reference sweep failed"
for n in 1 2 3; do
    TENTOU_MPI_STATS=1 mpirun -n $n $M sweep $st --threads 1 -o "$tmp/sweep$n" > "$tmp/sweep$n.log" 2>&1 ||
        { tail -5 "$tmp/sweep$n.log"; fail "sweep on $n ranks failed"; }
    diff -r "$tmp/sweep-ref" "$tmp/sweep$n" > /dev/null || fail "sweep on $n ranks differs from the program without MPI"
done
[ -z "$(ls "$TMPDIR")" ] || fail "scratch left behind: $(ls "$TMPDIR")"
# the per-fall filmstrips: drawn by rank 0 after the sweep from the trajectories it then holds
# (fall 1 ran on rank 1, fall 2 on rank 0), the same files as without MPI; in lanes of 4 as
# one by one (tentou-view of the plain build, beside neither program)
[ -x "$B/bin/tentou-view" ] || fail "$B/bin/tentou-view was not built"
ms=test/data/study/.mpi-media-$$.yaml
printf 'scenario: ../../../models/scenarios/paper-push.yaml\ndesign: grid\nduration: 0.3\nvariables:\n  push:\n    azimuth: [90, 180, 270, 0, 45, 135]\noutputs: {files: [filmstrip], falls: [1, 2]}\n' > "$ms"
export GALLIUM_DRIVER=${GALLIUM_DRIVER:-llvmpipe}
PATH="$B/bin:$PATH" $T sweep "$ms" --threads 1 -o "$tmp/media-ref" > "$tmp/media-ref.log" 2>&1 ||
    { rm -f "$ms"; tail -5 "$tmp/media-ref.log"; fail "the reference sweep with filmstrips failed"; }
PATH="$B/bin:$PATH" mpirun -n 2 $M sweep "$ms" --threads 1 --lanes 4 -o "$tmp/media2" > "$tmp/media2.log" 2>&1 ||
    { rm -f "$ms"; tail -5 "$tmp/media2.log"; fail "the sweep with filmstrips on 2 ranks failed"; }
rm -f "$ms"
for i in 000001 000002; do
    [ "$(head -c 8 "$tmp/media2/falls/$i/filmstrip.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] ||
        fail "2 ranks: fall $i has no filmstrip.png"
done
diff -r "$tmp/media-ref" "$tmp/media2" > /dev/null || fail "the sweep with filmstrips on 2 ranks differs from the program without MPI"
[ "$(grep -c "drew 2 filmstrip" "$tmp/media2.log")" = 1 ] || fail "the filmstrips were not drawn once, by rank 0: $(cat "$tmp/media2.log")"
[ -z "$(ls "$TMPDIR")" ] || fail "scratch left behind by the sweep with filmstrips: $(ls "$TMPDIR")"
# 72 falls on 1 thread a rank are one window (3 ranks x up to 128 falls a thread) of 4
# collectives, plus 7 at the start and the end, each of 2 messages
grep -q "^mpi: 3 ranks, 1 window: per window 11.00 collectives, 22.00 messages, " "$tmp/sweep3.log" ||
    fail "no message counts for sweep: $(cat "$tmp/sweep3.log")"

# a rank killed mid-sweep: the job fails, the rows written stay whole, and a resume on 2 ranks
# gives the table of the sweep never interrupted
mpirun -n 3 $M sweep $st --threads 1 -o "$tmp/swkilled" > "$tmp/swkilled.log" 2>&1 &
job=$!
n=0
while [ "$(ls "$tmp/swkilled/rows" 2>/dev/null | grep -vc '\.tmp\.')" -lt 1 ] && [ $n -lt 3000 ]; do
    sleep 0.01; n=$((n + 1))
done
victim=$(pgrep -f "$M sweep $st --threads 1 -o $tmp/swkilled" | tail -1)
[ -n "$victim" ] || fail "no rank to kill in the sweep"
kill -KILL "$victim"
wait $job && fail "the sweep succeeded with a rank killed"
grep -q "rank [0-9]* .*signal 9" "$tmp/swkilled.log" || fail "mpirun did not say which rank died: $(cat "$tmp/swkilled.log")"
[ -f "$tmp/swkilled/falls.csv" ] && fail "the sweep ended before the kill (test too fast?)"
echo "sweep killed after $(ls "$tmp/swkilled/rows" | grep -vc '\.tmp\.') of 72 falls"
mpirun -n 2 $M sweep $st --threads 1 -o "$tmp/swkilled" --resume > "$tmp/swresume.log" 2>&1 ||
    { tail -5 "$tmp/swresume.log"; fail "the sweep's resume on 2 ranks failed"; }
cmp -s "$tmp/sweep-ref/falls.csv" "$tmp/swkilled/falls.csv" || fail "killed + resumed sweep: another table"
diff -r "$tmp/sweep-ref/imu" "$tmp/swkilled/imu" > /dev/null || fail "killed + resumed sweep: other IMU files"
diff -r "$tmp/sweep-ref/falls" "$tmp/swkilled/falls" > /dev/null || fail "killed + resumed sweep: other fall files"
unset TMPDIR

# the paper's group x seed grid as one MPI job (scripts/paper.sh -> tentou batch, each rank taking
# whole runs) at 2 seeds x 3 generations on 2 ranks: every run as the program without MPI gives it
# (the command paper.sh runs without MPI, test/paper_script.sh)
command -v gnuplot > /dev/null || fail "gnuplot is missing (scripts/setup.sh installs it)"
sh scripts/paper.sh --seeds 2 --gens 3 --pop 8 --jobs 2 -o "$tmp/paper" > "$tmp/paper.log" 2>&1 ||
    { tail -5 "$tmp/paper.log"; fail "paper.sh over MPI failed"; }
grep -q "the 4 runs as one MPI job: mpirun -n 2 " "$tmp/paper.log" || fail "paper.sh does not say it runs an MPI job"
grep -q "as the ranks of one MPI job" "$tmp/paper/report.md" || fail "the report does not say how the runs went"
mkdir -p "$tmp/paper-ref"
for g in elderly-65-85 adult-30-50; do
    for s in 1 2; do
        $T evolve $S --ranges models/ranges/$g.yaml --pop 8 --gens 3 --seed $s --threads 1 \
            -o "$tmp/paper-ref/$g$s" > /dev/null 2>&1 || fail "the reference run $g seed $s failed"
        same "$tmp/paper/runs/$g/seed$s" "$tmp/paper-ref/$g$s" ||
            fail "the MPI job's $g seed $s differs from the run without MPI"
    done
done
# a bad list is refused at its line, before any run, by the leader alone
printf 'evolve %s --gens 1 -o %s\nbridge --port 1\n' "$S" "$tmp/never" > "$tmp/bad.list"
mpirun -n 2 $M batch "$tmp/bad.list" > "$tmp/bad.log" 2>&1 && fail "a bad list ran"
[ "$(grep -c "bad.list:2:1: error: 'bridge' is not a command a list runs" "$tmp/bad.log")" = 1 ] ||
    fail "no one message for a bad list: $(cat "$tmp/bad.log")"
[ -e "$tmp/never" ] && fail "a run of a bad list started"
# the shared lanes are one process's: refused over ranks, by the leader alone
mpirun -n 2 $M batch --shared "$tmp/bad.list" > "$tmp/shared.log" 2>&1 && fail "--shared ran on 2 ranks"
[ "$(grep -c "error: --shared runs in one process" "$tmp/shared.log")" = 1 ] ||
    fail "no one message for --shared over ranks: $(cat "$tmp/shared.log")"

# the commands that run on one rank say so
mpirun -n 2 $M fall $S -o "$tmp/fall" > "$tmp/fall.log" 2>&1 && fail "fall ran on 2 ranks"
grep -q "runs on one MPI rank, not 2" "$tmp/fall.log" || fail "no message for fall on 2 ranks"
echo "evolve and sweep on 1, 2, 3 ranks and the paper's grid as one job = without MPI; a killed rank leaves a state that resumes exactly"
