#!/bin/bash
# One shard of an auvcampaign campaign, as one task of a Slurm job array (docs/slurm.md).
#   sbatch --array=0-3 campaign_shard.sbatch SCENARIO.yaml RUNS OUT_ROOT [auvcampaign flags...]
# Task K of N runs shard K/N into OUT_ROOT/shard_K. A shard requeued or resubmitted after its
# time limit continues where it stopped (--resume keeps the runs it finished).
#SBATCH --job-name=auvcampaign
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
#SBATCH --requeue
set -euo pipefail
scenario=$1 runs=$2 root=$3
shift 3
exec "${AUVCAMPAIGN:-auvcampaign}" "$scenario" --runs "$runs" \
  --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" --out "$root/shard_$SLURM_ARRAY_TASK_ID" \
  --resume --no-plots "$@"
