#!/bin/sh
# Evaluations per second of tentou evolve on 1 and 2 MPI ranks (make MPI=1) against 1 and 2
# threads in one process, on the same search (the paper's push, population 30, 8 generations,
# seed 1); the median of 3 runs each, from each run's summary.yaml (evaluations / search time).
# Rows: "evolve_<how>  N eval/s", the ratio of 2 ranks to 2 threads, then what the 2-rank run
# sent (TENTOU_MPI_STATS: messages and bytes per generation, counted, not timed).
#   sh bench/mpi_scaling.sh [--quick]   (--quick: one run of 2 generations each, to check it runs)
B=${B:-build}
T=$B/bin/tentou
M=$B-mpi/bin/tentou
S=models/scenarios/paper-push.yaml
RUNS=3 GENS=8
[ "${1:-}" = --quick ] && RUNS=1 GENS=2
command -v mpirun >/dev/null || { echo "mpi_scaling: skipped: no mpirun (scripts/setup.sh installs Open MPI)"; exit 77; }
make -s --no-print-directory MPI=1 "$M" >/dev/null 2>&1 || { echo "mpi_scaling: make MPI=1 failed"; exit 1; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
rate() { # label, command...: the median evaluations/s of RUNS runs
    label=$1; shift
    k=0
    while [ $k -lt $RUNS ]; do
        rm -rf "$tmp/run"
        "$@" $S --pop 30 --gens $GENS --seed 1 -o "$tmp/run" >/dev/null 2>"$tmp/$label.err" ||
            { echo "mpi_scaling: $label failed"; exit 1; }
        sed -n 's/^evaluations_per_second: \([0-9.]*\).*/\1/p' "$tmp/run/summary.yaml"
        k=$((k + 1))
    done | sort -n | sed -n "$(((RUNS + 1) / 2))p" > "$tmp/$label"
    printf 'evolve_%-10s %8.1f eval/s  (median of %d)\n' "$label" "$(cat "$tmp/$label")" $RUNS
}
rate 1thread $T evolve --threads 1
rate 2threads $T evolve --threads 2
rate 1rank mpirun -n 1 $M evolve --threads 1
TENTOU_MPI_STATS=1 rate 2ranks mpirun -n 2 $M evolve --threads 1
awk -v r="$(cat "$tmp/2ranks")" -v t="$(cat "$tmp/2threads")" \
    'BEGIN { printf "evolve_2ranks_vs_2threads %6.2f  (target >= 0.9)\n", r / t }'
sed -n 's/^mpi: /evolve_2ranks_sent: /p' "$tmp/2ranks.err"
