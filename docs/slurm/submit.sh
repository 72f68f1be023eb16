#!/bin/bash
# Submit a campaign to Slurm: SHARDS array tasks, then the merge once all of them succeeded.
#   bash submit.sh SCENARIO.yaml RUNS SHARDS OUT_ROOT [auvcampaign flags...]
# Prints the array job id and the merge job id. auvcampaign is taken from PATH, or from
# $AUVCAMPAIGN; job logs go to OUT_ROOT/logs/. See docs/slurm.md.
set -euo pipefail
if [ $# -lt 4 ]; then
  echo "usage: bash submit.sh SCENARIO.yaml RUNS SHARDS OUT_ROOT [auvcampaign flags...]" >&2
  exit 2
fi
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
scenario=$(realpath "$1") runs=$2 shards=$3 root=$(realpath -m "$4")
shift 4
mkdir -p "$root/logs"
array=$(sbatch --parsable --array="0-$((shards - 1))" --output="$root/logs/shard_%a.out" \
          "$here/campaign_shard.sbatch" "$scenario" "$runs" "$root" "$@")
array=${array%%;*}
merge=$(sbatch --parsable --dependency="afterok:$array" --kill-on-invalid-dep=yes \
          --output="$root/logs/merge.out" "$here/campaign_merge.sbatch" "$root")
echo "array $array"
echo "merge ${merge%%;*}"
