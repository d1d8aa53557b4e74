#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Omni-directional crab motion (docs/model.md, "Known findings"), default robot, wave gait, 25 s,
# speeds 0.05:1.1:0.05: every crab angle of a 15-degree grid walks at least 0.3 m/s; on a 1-degree
# grid from 30 to 60 degrees no angle's maximum is more than 0.1 m/s below the mean of its two
# neighbours; the 4-fold symmetric robot walks exactly along its diagonal (45 degrees) as fast
# as at 44 and 46 degrees (within 0.05 m/s); the wave and random gaits hold the paper's normal
# turn at r = 0.5 m and 0.1 m/s for 25 s, turning left and right, the two turns mirror images
# (the wave gait also with the radius nudged by 1e-15 m, and at every radius of a 5-cm grid
# from 0.5 to 1 m).
set -u
bin=$1; root=$2; fails=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/common.sh"
maxima() { awk -F, 'NR > 1 { print $4, $6 }' "$1/max_velocity.csv"; }
"$bin" sweep --motion crab --angles 0:345deg:15deg --gait wave --jobs 2 -q --out "$tmp/c15" || fail "15-degree sweep"
while read -r deg v; do
  awk -v v="$v" 'BEGIN { exit !(v >= 0.3) }' || fail "crab angle $deg deg walks only $v m/s (< 0.3)"
done < <(maxima "$tmp/c15")
[ "$(maxima "$tmp/c15" | wc -l)" -eq 24 ] || fail "the 15-degree grid has not 24 angles"
"$bin" sweep --motion crab --angles 30deg:60deg:1deg --gait wave --jobs 2 -q --out "$tmp/c1" || fail "1-degree sweep"
dips=$(maxima "$tmp/c1" | awk '{ a[NR] = $1; v[NR] = $2 } END {
  for (i = 2; i < NR; ++i) if (v[i] < (v[i - 1] + v[i + 1]) / 2 - 0.1 - 1e-9) printf "%s:%s ", a[i], v[i] }')
[ -z "$dips" ] || fail "1-degree grid: angles more than 0.1 m/s below their neighbours' mean: $dips"
[ "$(maxima "$tmp/c1" | wc -l)" -eq 31 ] || fail "the 1-degree grid has not 31 angles"
"$bin" sweep --motion crab --robot "$root/configs/robots/square-diagonal.json" --angles 44deg:46deg:1deg --gait wave \
  --jobs 2 -q --out "$tmp/sq" || fail "square-robot sweep"
read -r v44 v45 v46 < <(maxima "$tmp/sq" | awk '{ printf "%s ", $2 }')
awk -v a="$v44" -v b="$v45" -v c="$v46" 'BEGIN { e = 0.05 + 1e-9; exit !(b > 0 && b - a <= e && a - b <= e && b - c <= e && c - b <= e) }' \
  || fail "square robot: 44, 45, 46 deg walk $v44, $v45, $v46 m/s"
for dir in left right; do
  "$bin" simulate --motion turn --radius 0.5 --speed 0.1 --direction "$dir" --gait random -q --out "$tmp/slow-$dir" \
    || fail "random gait: the $dir turn at r = 0.5 m, 0.1 m/s does not hold 25 s"
  "$bin" simulate --motion turn --radius 0.5 --speed 0.15 --direction "$dir" --gait random -q --out "$tmp/fast-$dir" >/dev/null
done
for dir in left right; do
  "$bin" simulate --motion turn --radius 0.5 --speed 0.1 --direction "$dir" -q --out "$tmp/wave-$dir" \
    || fail "wave gait: the $dir turn at r = 0.5 m, 0.1 m/s does not hold 25 s"
  for r in 0.5000000000000001 0.4999999999999999; do
    "$bin" simulate --motion turn --radius "$r" --speed 0.1 --direction "$dir" -q --out "$tmp/nudged" \
      || fail "wave gait: the $dir turn at r = $r m, 0.1 m/s does not hold 25 s"
  done
done
"$bin" sweep --motion turn --radii 0.5:1:0.05 --speeds 0.1 --gait wave --quiet --out "$tmp/radii" \
  || fail "wave gait: the radius sweep did not run"
held=$(awk -F, 'NR > 1 && $8 == 1' "$tmp/radii/runs.csv" | wc -l)
[ "$held" -eq 11 ] || fail "wave gait: only $held of 11 radii from 0.5 to 1 m hold 0.1 m/s for 25 s"
# Left and right turns are mirror images: the same transfers and margins, the legs' sides swapped.
mirror() { python3 -c 'import json, sys; s = json.load(open(sys.argv[1])); m = {"LF": "RF", "RF": "LF", "LR": "RR", "RR": "LR"}
seq = s["leg_sequence"].split(); seq = [m[l] for l in seq] if sys.argv[2] == "1" else seq
print(s["success"], repr(s["end_time"]), s["transfers"], repr(s["min_stability_margin"]), " ".join(seq))' "$1" "$2"; }
for run in slow fast wave; do
  [ "$(mirror "$tmp/$run-left/summary.json" 0)" = "$(mirror "$tmp/$run-right/summary.json" 1)" ] \
    || fail "the left and right $run turns at r = 0.5 m are not mirror images"
done
[ $fails -eq 0 ] && echo "omni: all checks passed"
exit $((fails > 0))
