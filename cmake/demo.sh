#!/usr/bin/env bash
# The README's first command: install what is missing, build the release preset's tools
# (auvsim, auvcampaign, auvreplay, auvfields and the C API library auvlos::c, so that
# `cmake --install build/release --prefix DIR` works right after), fly
# scenarios/three_wp.yaml with auvsim into out/three_wp/ (CSV log, summary, plots) and draw
# the seed's field figures (Fig. 1-4) into out/fields/.
# Usage: bash cmake/demo.sh        (build tree: $AUVLOS_BUILD_ROOT/release, default build/)
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
BUILD_ROOT=${AUVLOS_BUILD_ROOT:-build}
JOBS=${AUVLOS_JOBS:-2}

bash cmake/deps.sh build plots
cmake --preset release -B "$BUILD_ROOT/release" >/dev/null
cmake --build "$BUILD_ROOT/release" -j"$JOBS" --target auvsim auvcampaign auvreplay auvfields auvlos_c

# auvsim prints the summary, writes out/three_wp/{log.csv,summary.json}, draws the run's
# figures there (apps/auvsim/plot_run.py) and its page view.html (apps/view/auvview.py); its
# exit code is the mission's (0 = completed).
"$BUILD_ROOT/release/apps/auvsim/auvsim" scenarios/three_wp.yaml --out out/three_wp
"$BUILD_ROOT/release/apps/fields/auvfields" out/fields
/usr/bin/python3 apps/fields/plot_fields.py out/fields
echo "demo: run log, summary, plots and the page view.html in out/three_wp/, field figures in out/fields/"
