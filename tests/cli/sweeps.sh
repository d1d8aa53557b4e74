#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Sweep results are byte-identical whatever the execution: --jobs 1 vs 2, sharded + merged,
# GNU-parallel fan-out, and resumed after SIGKILL (with a torn checkpoint line).
set -u
bin=$1; src=$2; fails=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
args=(--motion crab --angles 0:90deg:45deg --speeds 0.1:0.7:0.15 --duration 6 --quiet)
same() {  # same DIR_A DIR_B: results identical
  for f in runs.csv max_velocity.csv sweep.json sweep-spec.json; do
    if ! cmp -s "$1/$f" "$2/$f"; then echo "FAIL: $1/$f differs from $2/$f"; fails=$((fails + 1)); fi
  done
}
"$bin" sweep "${args[@]}" --jobs 1 --out "$tmp/j1" || { echo "FAIL: sweep --jobs 1"; exit 1; }
"$bin" sweep "${args[@]}" --jobs 2 --out "$tmp/j2" || { echo "FAIL: sweep --jobs 2"; exit 1; }
same "$tmp/j1" "$tmp/j2"
[ "$(wc -l < "$tmp/j1/runs.csv")" -eq $((3 * 3 * 5 + 1)) ] || { echo "FAIL: runs.csv row count"; fails=$((fails + 1)); }

for k in 1 2 3; do "$bin" sweep "${args[@]}" --jobs 1 --shard $k/3 --out "$tmp/s$k" || fails=$((fails + 1)); done
"$bin" merge "$tmp/s1" "$tmp/s2" "$tmp/s3" --out "$tmp/merged" || { echo "FAIL: merge"; fails=$((fails + 1)); }
same "$tmp/j1" "$tmp/merged"
"$bin" merge "$tmp/s1" "$tmp/s2" --out "$tmp/bad" >/dev/null 2>&1; [ $? -eq 2 ] || { echo "FAIL: merge of incomplete shards must exit 2"; fails=$((fails + 1)); }

if command -v parallel >/dev/null; then
  CRAWLSIM=$bin bash "$src/scripts/sweep-parallel.sh" 3 "$tmp/par" "${args[@]}" >/dev/null || { echo "FAIL: sweep-parallel.sh"; fails=$((fails + 1)); }
  same "$tmp/j1" "$tmp/par"
else
  echo "FAIL: GNU parallel not installed"; fails=$((fails + 1))
fi

setsid "$bin" sweep "${args[@]}" --jobs 2 --out "$tmp/killed" & pid=$!
for _ in $(seq 1 200); do
  [ -f "$tmp/killed/checkpoint.jsonl" ] && [ "$(wc -l < "$tmp/killed/checkpoint.jsonl")" -ge 4 ] && break
  sleep 0.05
done
kill -9 -- -"$pid" 2>/dev/null; wait "$pid" 2>/dev/null
lines=$(wc -l < "$tmp/killed/checkpoint.jsonl")
if [ -f "$tmp/killed/runs.csv" ]; then echo "note: sweep finished before the kill"; fi
printf '{"id": 7, "succ' >> "$tmp/killed/checkpoint.jsonl"
"$bin" sweep "${args[@]}" --jobs 2 --out "$tmp/killed" --resume || { echo "FAIL: resume"; fails=$((fails + 1)); }
same "$tmp/j1" "$tmp/killed"
resumed=$(grep -o '"runs_resumed": [0-9]*' "$tmp/killed/provenance.json" | grep -o '[0-9]*$')
[ "${resumed:-0}" -ge 1 ] || { echo "FAIL: nothing was resumed (checkpoint had $lines lines)"; fails=$((fails + 1)); }
"$bin" sweep "${args[@]}" --out "$tmp/j1" >/dev/null 2>&1; [ $? -eq 2 ] || { echo "FAIL: sweep into a used folder without --resume must exit 2"; fails=$((fails + 1)); }
echo "sweeps: $fails problems (killed after $lines finished runs, resumed $resumed)"
[ "$fails" -eq 0 ]
