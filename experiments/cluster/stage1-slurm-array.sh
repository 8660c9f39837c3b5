#!/usr/bin/env bash
# The paper's stage 1 (experiments/paper/stage1-3069.toml: 400 repeats x 40 generations x 200
# organisms) as a SLURM job array of 144 single-core tasks, each evolving its shard of the
# repeats (r mod 144 == task) into its own store; then one merge gives the store a single
# process would have written (docs/scale-out.md). Submit from the repository's top folder:
#   sbatch experiments/cluster/stage1-slurm-array.sh
#   # when every task has ended:
#   forage merge --db stage1.db shards/stage1-*.db && forage verify --db stage1.db
# Measured here: about 0.083 s per evaluation on one core of a 2-core machine (generation 9
# of a stage-1 run: 40 evaluations in 3.34 s), so 3.2 million evaluations take about 74
# CPU-hours: about 33 minutes on 144 cores (112 tasks get 3 repeats, 32 get 2: the longest
# does 24,000 evaluations, 2,000 s), plus queueing. A killed task resumes by resubmitting it.
#SBATCH --job-name=forage-stage1
#SBATCH --array=0-143
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=04:00:00
#SBATCH --output=shards/stage1-%a.log
set -euo pipefail
mkdir -p shards
db=shards/stage1-${SLURM_ARRAY_TASK_ID}.db
if [ -e "$db" ]; then
  exec forage resume --db "$db" --threads 1
fi
exec forage evolve --config experiments/paper/stage1-3069.toml --shard "${SLURM_ARRAY_TASK_ID}/144" \
  --db "$db" --threads 1
