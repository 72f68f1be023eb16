#!/bin/bash
# The merge of a campaign's shards (docs/slurm.md), once every shard task has ended well:
#   sbatch --dependency=afterok:ARRAY_JOB_ID campaign_merge.sbatch OUT_ROOT
# Writes OUT_ROOT/merged/ (kpi.csv, summary.json, campaign.json, histograms.png), byte for
# byte what one unsharded run writes.
#SBATCH --job-name=auvcampaign-merge
#SBATCH --cpus-per-task=1
#SBATCH --time=00:10:00
set -euo pipefail
root=$1
exec "${AUVCAMPAIGN:-auvcampaign}" merge "$root"/shard_* --out "$root/merged"
