#!/usr/bin/env bash
# The README's first command: install what is missing, build the release preset, fly
# scenarios/three_wp.yaml with auvsim into out/three_wp/ (CSV log, summary) and draw the plots.
# Usage: bash cmake/demo.sh        (build tree: $AUVLOS_BUILD_ROOT/release, default build/)
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
BUILD_ROOT=${AUVLOS_BUILD_ROOT:-build}
JOBS=${AUVLOS_JOBS:-2}

bash cmake/deps.sh build plots
cmake --preset release -B "$BUILD_ROOT/release" >/dev/null
cmake --build "$BUILD_ROOT/release" -j"$JOBS"

auvsim="$BUILD_ROOT/release/apps/auvsim/auvsim"
if [ ! -x "$auvsim" ]; then
  echo "demo: the build is done; auvsim is not part of this version yet, nothing to fly" >&2
  exit 0
fi
mkdir -p out/three_wp
"$auvsim" scenarios/three_wp.yaml
# auvsim draws the run figures into out/three_wp/ itself (apps/auvsim/plot_run.py); the seed's
# field figures (Fig. 1-4) go into out/fields/.
auvfields="$BUILD_ROOT/release/apps/fields/auvfields"
if [ -x "$auvfields" ]; then
  "$auvfields" out/fields && /usr/bin/python3 apps/fields/plot_fields.py out/fields
fi
