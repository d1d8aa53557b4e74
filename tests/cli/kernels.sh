#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The filtered kernel (certified intervals, exact fallback) and the exact kernel give
# byte-identical outputs: sweeps of every motion type with the three gaits, a recorded run
# (timeline, events, summary) and the explain output of a few decisions.
set -u
bin=$1; fails=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
sweep_pair() {  # sweep_pair NAME ARGS...: both kernels, identical result files
  local name=$1; shift
  for k in filtered exact; do
    "$bin" sweep "$@" --gait all --duration 6 --jobs 2 --quiet --kernel $k --out "$tmp/$name-$k" || fail "sweep $name --kernel $k"
  done
  for f in runs.csv max_velocity.csv sweep.json; do
    cmp -s "$tmp/$name-filtered/$f" "$tmp/$name-exact/$f" || fail "$name: $f differs between the kernels"
  done
  grep -q '"kernel": "exact"' "$tmp/$name-exact/provenance.json" || fail "$name: provenance does not name the kernel"
}
sweep_pair crab --motion crab --angles 0:360deg:45deg --speeds 0.2:0.8:0.3
sweep_pair turn --motion turn --radii 0.75:1.5:0.75 --speeds 0.1:0.3:0.2
sweep_pair crabturn --motion crab-turn --radii 1:1:1 --speeds 0.1:0.3:0.2

for k in filtered exact; do
  for m in "crab --crab-angle 45deg --speed 0.5 --duration 8" "turn --radius 1 --speed 0.2 --duration 5"; do
    set -- $m
    "$bin" simulate --motion $m --quiet --kernel $k --out "$tmp/sim-$1-$k" >/dev/null
    rc=$?; [ $rc -le 1 ] || fail "simulate --motion $m --kernel $k exited $rc"
  done
done
for m in crab turn; do
  diff -r "$tmp/sim-$m-filtered" "$tmp/sim-$m-exact" >/dev/null || fail "simulate --motion $m: outputs differ between the kernels"
done

for n in 1 3 7; do
  for k in filtered exact; do
    "$bin" explain --run "$tmp/sim-crab-exact" --decision $n --kernel $k --out "$tmp/ex$n-$k" >/dev/null
    rc=$?; [ $rc -le 1 ] || fail "explain --decision $n --kernel $k exited $rc"
  done
  diff -r "$tmp/ex$n-filtered" "$tmp/ex$n-exact" >/dev/null || fail "explain --decision $n differs between the kernels"
done

# A resumed sweep keeps the kernel of its finished runs unless --kernel is given; provenance
# counts the runs, decisions and fallbacks of every kernel that contributed.
rargs=(--motion crab --angles 0:90deg:90deg --speeds 0.2:0.4:0.2 --duration 4 --quiet)
"$bin" sweep "${rargs[@]}" --gait wave --jobs 1 --kernel exact --out "$tmp/res" >/dev/null || fail "sweep --kernel exact for resume"
head -n 2 "$tmp/res/checkpoint.jsonl" > "$tmp/ck" && mv "$tmp/ck" "$tmp/res/checkpoint.jsonl"
"$bin" sweep --out "$tmp/res" --resume --quiet >/dev/null || fail "sweep --resume"
grep -q '"kernel": "exact"' "$tmp/res/provenance.json" || fail "resume did not keep the exact kernel"
grep -q '"runs": 4' "$tmp/res/provenance.json" || fail "provenance does not count all runs by kernel"
head -n 1 "$tmp/res/checkpoint.jsonl" > "$tmp/ck" && mv "$tmp/ck" "$tmp/res/checkpoint.jsonl"
"$bin" sweep --out "$tmp/res" --resume --kernel filtered --quiet >/dev/null || fail "sweep --resume --kernel filtered"
grep -q '"filtered"' "$tmp/res/provenance.json" && grep -q '"exact"' "$tmp/res/provenance.json" ||
  fail "provenance of a mixed resume must name both kernels"
cmp -s "$tmp/res/runs.csv" <("$bin" sweep "${rargs[@]}" --gait wave --jobs 1 --out "$tmp/res2" >/dev/null && cat "$tmp/res2/runs.csv") ||
  fail "a resumed mixed-kernel sweep differs from an uninterrupted one"

"$bin" simulate --kernel fast --out "$tmp/bad" >/dev/null 2>&1; [ $? -eq 2 ] || fail "--kernel fast must exit 2"
[ ! -e "$tmp/bad" ] || fail "a refused --kernel left a folder behind"
[ $fails -eq 0 ] && echo "kernels: all identical" || exit 1
