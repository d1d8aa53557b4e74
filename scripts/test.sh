#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs what is missing, then (CI runs exactly this):
#   1. the sanitize preset (clang-14, ASan + UBSan): build, and ctest of the tests labelled
#      "sanitize" (unit tests and the bad-input corpus);
#   2. a bounded libFuzzer run of every reader (scripts/fuzz.sh, FUZZ_SECONDS per target, 45 s);
#   3. the release build and the whole test suite with ctest (the last line is ctest's).
# CRAWLSIM_SKIP_SANITIZE=1 skips steps 1 and 2 (a quick local check).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
if [ "${CRAWLSIM_SKIP_SANITIZE:-0}" != 1 ]; then
  cmake --preset sanitize >/dev/null
  cmake --build --preset sanitize
  ctest --preset sanitize -j 2
  bash scripts/fuzz.sh "${FUZZ_SECONDS:-45}"
fi
cmake --preset release >/dev/null
cmake --build --preset release
ctest --preset release -j 2
