#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs what is missing, builds crawlsim (Release) and runs the main job on the embedded
# default robot: the paper's theoretical V_max (eq. 5) and the bound from the robot geometry.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
cmake --preset release -DCRAWLSIM_BUILD_TESTS=OFF >/dev/null
cmake --build --preset release --target crawlsim
bin=build/release/crawlsim
"$bin" vmax
echo
"$bin" vmax --robot configs/robots/dresscher2014.json
