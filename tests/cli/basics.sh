#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# CLI behaviour a user relies on: --version, --help per subcommand, exit codes, vmax values.
set -u
bin=$1; src=$2; fails=0
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
check() { if ! eval "$2"; then echo "FAIL: $1"; fails=$((fails + 1)); fi; }
check "--version" '"$bin" --version | grep -q "^crawlsim [0-9]"'
for c in vmax simulate; do check "$c --help has examples" '"$bin" $c --help | grep -q "examples:"'; done
for c in vmax simulate sweep merge reproduce report explain draw; do
  check "$c --help lists exit codes 0-3" '"$bin" $c --help | grep -q "exit codes: 0 ok, 1 .*2 bad" && "$bin" $c --help | grep -q "3 internal error"'
done
check "crawlsim --help lists exit code 3" '"$bin" --help | grep -q "3 internal error"'
check "unknown command exits 2" '"$bin" frobnicate >/dev/null 2>&1; [ $? -eq 2 ]'
check "unknown option exits 2" '"$bin" vmax --bogus >/dev/null 2>&1; [ $? -eq 2 ]'
check "vmax prints eq. (5)" '"$bin" vmax | grep -q "1.0238"'
check "vmax --robot json" '"$bin" vmax --robot "$src/configs/robots/dresscher2014.json" --format json | grep -q "\"V\": 1.0204"'
tmp=$(mktemp -d)
check "simulate writes three files" '"$bin" simulate --speed 0.3 --duration 2 --out "$tmp/a" -q && [ -s "$tmp/a/timeline.csv" ] && [ -s "$tmp/a/summary.json" ] && [ -s "$tmp/a/events.jsonl" ]'
check "simulate is byte-identical on rerun" '"$bin" simulate --speed 0.3 --duration 2 --out "$tmp/b" -q && cmp -s "$tmp/a/timeline.csv" "$tmp/b/timeline.csv" && cmp -s "$tmp/a/events.jsonl" "$tmp/b/events.jsonl" && cmp -s "$tmp/a/summary.json" "$tmp/b/summary.json"'
check "failed run exits 1" '"$bin" simulate --speed 1.5 --duration 2 --out "$tmp/c" -q; [ $? -eq 1 ]'
check "sweep --gait both runs the wave and random gaits only" '"$bin" sweep --motion crab --angles 0 --speeds 0.1 --duration 1 --gait both --quiet --out "$tmp/both" && [ "$(cut -d, -f3 "$tmp/both/runs.csv" | tail -n +2 | tr "\n" " ")" = "wave random " ]'
check_no_temporaries "$tmp"
rm -rf "$tmp"
echo "cli basics: $fails problems"
[ "$fails" -eq 0 ]
