#!/usr/bin/env bash
# The paper's stage 1 under MPI: one job of N ranks (144 by default, the paper's cluster);
# rank 0 writes the store, every rank evaluates with its threads. The store is the same, row
# for row, as one process's (docs/scale-out.md). As a batch script (SLURM shown; PBS alike):
#   sbatch --ntasks=144 --cpus-per-task=1 experiments/cluster/stage1-mpirun.sh
# or directly: experiments/cluster/stage1-mpirun.sh 144
# Measured here: about 0.083 s per evaluation on one core, 3.2 million evaluations, so about
# 74 CPU-hours: some 33 minutes on 144 ranks at the 0.92 efficiency measured for 2 ranks
# (bench/scale_out.sh), rank 0 spending about 11 ms of bookkeeping and commit per 200-organism
# generation. Killed (any rank, or mpirun): run it again, it resumes to the same store.
set -euo pipefail
ranks=${1:-${SLURM_NTASKS:-144}}
db=${FORAGE_DB:-stage1.db}
if [ -e "$db" ]; then
  exec mpirun -np "$ranks" forage resume --db "$db" --threads 1
fi
exec mpirun -np "$ranks" forage evolve --config experiments/paper/stage1-3069.toml --db "$db" --threads 1
