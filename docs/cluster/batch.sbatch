#!/bin/sh
# A Slurm batch script for many independent runs as one job (docs/mpi.md): by default the
# paper's group x seed grid (20 seeds x 2 groups x 500 generations), or any list of tentou runs
# (LIST=FILE). Submit from the repository's folder, on a file system every node sees:
#   sbatch docs/cluster/batch.sbatch
# Each task is one MPI rank and takes whole runs of the list (the k-th run on rank k mod N),
# running each with the task's cores as threads; nothing is sent between the runs. The grid's
# list is written anew at every submission: a finished run is left out, one cut by the time
# limit resumes from its checkpoint, so resubmitting continues the grid.
#SBATCH --job-name=tentou-batch
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=4
#SBATCH --cpus-per-task=4
#SBATCH --time=04:00:00
#SBATCH --output=tentou-batch-%j.log
set -eu
# build once on the login node first: make MPI=1 (with the cluster's MPI module loaded)
T=$SLURM_CPUS_PER_TASK
if [ -z "${LIST:-}" ]; then
    OUT=out/paper/runs
    LIST=$OUT/batch.list
    mkdir -p "$OUT/elderly-65-85" "$OUT/adult-30-50"
    for s in $(seq 1 20); do
        for g in elderly-65-85 adult-30-50; do
            d=$OUT/$g/seed$s
            if grep -qx "generations: 500" "$d/summary.yaml" 2>/dev/null; then
                continue
            elif [ -f "$d/checkpoint.ga" ]; then
                echo "evolve --resume $d --gens 500 --threads $T >> $d.log"
            else
                rm -rf "$d"
                echo "evolve models/scenarios/paper-push.yaml --ranges models/ranges/$g.yaml" \
                    "--gens 500 --seed $s --threads $T -o $d > $d.log"
            fi
        done
    done > "$LIST"
    [ -s "$LIST" ] || { echo "every run of the grid is done: make paper ARGS='--full --seeds 20' reports"; exit 0; }
fi
exec srun build-mpi/bin/tentou batch "$LIST"
