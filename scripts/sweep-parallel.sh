#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Fans a sweep out over N shards with GNU parallel (Debian package `parallel`), then merges
# them into OUT with the same files an unsharded sweep writes.
#   scripts/sweep-parallel.sh N OUT [sweep options...]
#   scripts/sweep-parallel.sh 4 sweeps/crab --motion crab --speeds 0.05:1.1:0.05
# CRAWLSIM=path/to/crawlsim overrides the binary (default build/release/crawlsim);
# PARALLEL_JOBS sets how many shards run at once (default: all cores).
set -euo pipefail
if [ $# -lt 2 ]; then sed -n '3,8p' "$0" >&2; exit 2; fi
n=$1; out=$2; shift 2
here=$(cd "$(dirname "$0")/.." && pwd)
bin=${CRAWLSIM:-$here/build/release/crawlsim}
command -v parallel >/dev/null || { echo "GNU parallel is missing: apt-get install parallel" >&2; exit 1; }
seq 1 "$n" | parallel -q --halt now,fail=1 ${PARALLEL_JOBS:+-j "$PARALLEL_JOBS"} \
  "$bin" sweep "$@" --jobs 1 --shard {}/"$n" --out "$out/shards/{}" $( [ "${RESUME:-0}" = 1 ] && echo --resume )
dirs=()
for k in $(seq 1 "$n"); do dirs+=("$out/shards/$k"); done
"$bin" merge "${dirs[@]}" --out "$out"
echo "merged $n shards into $out"
