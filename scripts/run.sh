#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs what is missing, builds crawlsim (Release) and runs the main job on the embedded
# default robot: `crawlsim reproduce` (Fig. 13 a-c, both gaits, eq. 5) into results/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
cmake --preset release -DCRAWLSIM_BUILD_TESTS=OFF >/dev/null
cmake --build --preset release --target crawlsim
bin=build/release/crawlsim
"$bin" vmax
resume=()
[ -f results/crab/sweep-spec.json ] && resume=(--resume)
"$bin" reproduce --out results "${resume[@]}" "$@"
echo "open $(pwd)/results/report.html"
