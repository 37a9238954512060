#!/bin/sh
# A Slurm batch script for one evolution spread over a cluster's nodes (docs/mpi.md).
# Submit from the repository's folder, on a file system every node sees:
#   sbatch docs/cluster/evolve.sbatch
# Each task is one MPI rank; each rank evaluates its share of every generation with its own
# threads (and SIMD lanes), so give every task the cores it should use.
#SBATCH --job-name=tentou-evolve
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=16
#SBATCH --time=02:00:00
#SBATCH --output=tentou-evolve-%j.log
set -eu
# build once on the login node first: make MPI=1 (with the cluster's MPI module loaded)
OUT=${OUT:-out/evolve/elderly-cluster}
if [ -f "$OUT/checkpoint.ga" ]; then
    # a job that ran out of time or lost a node resumes here, on any number of tasks
    exec srun build-mpi/bin/tentou evolve --resume "$OUT" --threads "$SLURM_CPUS_PER_TASK"
fi
exec srun build-mpi/bin/tentou evolve models/scenarios/paper-push.yaml \
    --ranges models/ranges/elderly-65-85.yaml --gens 500 --seed 1 \
    --threads "$SLURM_CPUS_PER_TASK" -o "$OUT"
