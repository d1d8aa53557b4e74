#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Bounded libFuzzer runs of every reader (built by the sanitize preset), seeded with configs/ and
# tests/data/bad/. A crash (any exception that is not a refusal of bad input, or a sanitizer
# report) fails the script; the crashing input is left in build/sanitize/fuzz-crashes/ — add it
# to tests/data/bad/ as a regression case.
#   scripts/fuzz.sh [SECONDS_PER_TARGET]     (default 45; FUZZ_TARGETS="fuzz_robot ..." to choose)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-45}
bin=build/sanitize/fuzz
targets=${FUZZ_TARGETS:-fuzz_robot fuzz_motion fuzz_gait fuzz_sweep_spec fuzz_csv fuzz_events fuzz_terrain fuzz_commands fuzz_envelope fuzz_urdf}
crashes=build/sanitize/fuzz-crashes
mkdir -p "$crashes"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
seeds() {  # seeds TARGET DIR: the seed corpus of one target (file names prefixed by their folder)
  local files
  case $1 in
    fuzz_robot) files=(configs/robots/*.json tests/data/bad/*.json) ;;
    fuzz_motion) files=(configs/motions/*.json tests/data/bad/motion/*.json) ;;
    fuzz_gait) files=(configs/gaits/*.json tests/data/bad/gait/*.json) ;;
    fuzz_sweep_spec) files=(tests/data/fuzz-seeds/sweep-spec*.json tests/data/bad/sweep-spec/*.json) ;;
    fuzz_csv) files=(tests/data/fuzz-seeds/*.csv tests/data/bad/max_velocity/*.csv tests/data/bad/success_rate/*.csv
              tests/data/bad/timeline/*.csv) ;;
    fuzz_terrain) files=(configs/terrains/*.json tests/data/fuzz-seeds/terrain-cells.json tests/data/bad/terrain/*.json) ;;
    fuzz_commands) files=(configs/motions/mission.json configs/motions/*.csv tests/data/bad/commands/*.json tests/data/bad/commands/*.csv) ;;
    fuzz_envelope) files=(tests/data/fuzz-seeds/envelope*.json tests/data/bad/envelope/*.json) ;;
    fuzz_urdf) files=(configs/urdf/*.urdf tests/data/urdf/bad/*.urdf tests/data/fuzz-seeds/*.urdf) ;;
    fuzz_events) files=(tests/data/fuzz-seeds/events.jsonl tests/data/bad/events/*.jsonl) ;;
  esac
  for f in "${files[@]}"; do cp "$f" "$2/$(basename "$(dirname "$f")")-$(basename "$f")"; done
}
status=0
for t in $targets; do
  corpus=$work/$t; mkdir -p "$corpus"
  seeds "$t" "$corpus"
  log=$work/$t.log
  per_input=10  # s; an accepted URDF is imported (areas derived, then checked): 40 s and more under ASan
  [ "$t" = fuzz_urdf ] && per_input=300
  if TMPDIR=$work ASAN_OPTIONS=detect_leaks=1 "$bin/$t" -max_total_time="$seconds" -timeout="$per_input" -rss_limit_mb=4096 \
       -max_len=65536 -artifact_prefix="$crashes/$t-" "$corpus" >"$log" 2>&1; then
    echo "$t: $(grep -o 'Done [0-9]* runs' "$log" | tail -1 | grep -o '[0-9]*') executions in ${seconds} s, no crash"
  else
    echo "$t: CRASH (input in $crashes):"; tail -40 "$log"; status=1
  fi
done
exit $status
