#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Terrains: `crawlsim terrain` is byte-identical for a seed; a density sweep is byte-identical
# across --jobs 1/2, three shards merged and --kernel exact; run.svg and explain.svg draw the
# forbidden ground; the periodic gait fails with the terrain named; a stance on forbidden ground
# is refused; the report has the terrain figure.
set -u
bin=$1; fails=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/common.sh"
"$bin" terrain --density 0.25 --seed 9 --out "$tmp/a.json" --svg >/dev/null || fail "crawlsim terrain"
"$bin" terrain --density 0.25 --seed 9 --out "$tmp/b.json" --svg >/dev/null || fail "crawlsim terrain (again)"
cmp -s "$tmp/a.json" "$tmp/b.json" && cmp -s "$tmp/a.svg" "$tmp/b.svg" || fail "the same seed gives different terrain files"
"$bin" terrain --density 0.25 --seed 10 --out "$tmp/c.json" --svg >/dev/null
cmp -s "$tmp/a.svg" "$tmp/c.svg" && fail "seeds 9 and 10 draw the same terrain"
xmllint --noout "$tmp/a.svg" || fail "terrain svg is not XML"
grep -q '"clear": \[' "$tmp/a.json" && grep -E -q '[0-9]{12}' "$tmp/a.json" && fail "terrain file has rounding noise: $(grep -E '[0-9]{12}' "$tmp/a.json")"
# cells larger than the window: the count is of the cells drawn (those meeting the window), not 0 of 0
out7=$("$bin" terrain --density 0.3 --cell 7 --out "$tmp/c7.json" --svg) || fail "terrain --cell 7"
case "$out7" in *" 0 of 0 cells"*) fail "terrain --cell 7 counts no cells: $out7";; *" of 12 cells"*) ;; *) fail "terrain --cell 7: $out7";; esac
grep -q " of 12 cells" "$tmp/c7.svg" || fail "terrain --cell 7: the drawing's count differs from the printed one"

args=(--motion crab --angles 0:90deg:90deg --speeds 0.1:0.5:0.2 --duration 4 --gait all --terrain-density 0:0.4:0.2
      --terrain-seeds 2 --terrain-seed 5 --quiet)
"$bin" sweep "${args[@]}" --jobs 1 --out "$tmp/j1" || { echo "FAIL: density sweep"; exit 1; }
"$bin" sweep "${args[@]}" --jobs 2 --out "$tmp/j2" || fail "density sweep --jobs 2"
same "$tmp/j1" "$tmp/j2"
for k in 1 2 3; do "$bin" sweep "${args[@]}" --jobs 1 --shard $k/3 --out "$tmp/s$k" || fail "shard $k/3"; done
"$bin" merge "$tmp/s1" "$tmp/s2" "$tmp/s3" --out "$tmp/m" || fail "merge"
same "$tmp/j1" "$tmp/m"
"$bin" sweep "${args[@]}" --jobs 2 --kernel exact --out "$tmp/ex" || fail "density sweep --kernel exact"
same "$tmp/j1" "$tmp/ex"
# rows: (wave + random + periodic) × 2 angles × 3 densities × 2 seeds × 3 speeds
[ "$(tail -n +2 "$tmp/j1/runs.csv" | wc -l)" -eq $((3 * 2 * 3 * 2 * 3)) ] || fail "runs.csv row count"
head -1 "$tmp/j1/runs.csv" | grep -q ",direction,terrain_density,terrain_seed,start," || fail "runs.csv lacks terrain columns"
head -1 "$tmp/j1/max_velocity.csv" | grep -q ",direction,terrain_density,.*,samples," || fail "max_velocity.csv lacks density and samples"
grep -q "periodic gait: scheduled foothold in a forbidden zone" "$tmp/j1/runs.csv" || fail "no periodic run failed on forbidden ground"
grep -q "foot landed in a forbidden zone" "$tmp/j1/runs.csv" && fail "a free gait landed on forbidden ground"

"$bin" simulate --terrain "$tmp/a.json" --speed 0.2 --duration 6 --svg --out "$tmp/run" -q || fail "simulate on terrain"
grep -q 'id="terrain"' "$tmp/run/run.svg" || fail "run.svg does not draw the terrain"
"$bin" explain --run "$tmp/run" --decision 8 --out "$tmp/ex8" >/dev/null || fail "explain on terrain"
grep -q 'id="terrain"' "$tmp/ex8/explain.svg" && grep -q 'id="cut-away"' "$tmp/ex8/explain.svg" || fail "explain.svg lacks terrain layers"

printf '{"zones": [{"outer": [[0.5, 0.5], [0.7, 0.5], [0.7, 0.6], [0.5, 0.6]]}]}\n' > "$tmp/under.json"
"$bin" sweep --motion crab --angles 0 --speeds 0.2 --terrain "$tmp/under.json" --quiet --out "$tmp/bad" 2>"$tmp/err"; rc=$?
[ $rc -eq 2 ] && grep -q "on forbidden ground" "$tmp/err" && [ ! -e "$tmp/bad" ] || fail "sweep on a stance over forbidden ground: exit $rc"
"$bin" sweep --motion crab --angles 0 --speeds 0.2 --terrain-seeds 3 --quiet --out "$tmp/bad" 2>/dev/null
[ $? -eq 2 ] && [ ! -e "$tmp/bad" ] || fail "--terrain-seeds without --terrain-density must exit 2"
"$bin" sweep --motion crab --angles 0 --speeds 0.2 --terrain-density 0:2:0.5 --quiet --out "$tmp/bad" 2>/dev/null
[ $? -eq 2 ] && [ ! -e "$tmp/bad" ] || fail "--terrain-density above 0.9 must exit 2"

"$bin" terrain --density 0.5 --extent 0:200:0:200 --svg --out "$tmp/big.json" >/dev/null 2>&1
[ $? -eq 2 ] && [ ! -e "$tmp/big.json" ] && [ ! -e "$tmp/big.svg" ] || fail "terrain --svg of a 4e6-cell window must exit 2 and write nothing"
"$bin" terrain --density 0.2 --clearance 0 --out "$tmp/c0.json" >/dev/null 2>&1
[ $? -eq 2 ] && [ ! -e "$tmp/c0.json" ] || fail "terrain --clearance 0 must exit 2 (zones are closed)"
"$bin" sweep --motion crab --angles 45deg --speeds 0.2 --duration 2 --gait wave --terrain-density 0:0.2:0.2 --quiet --out "$tmp/d45" ||
  fail "density sweep at 45 deg"
mkdir -p "$tmp/rep45" && cp -r "$tmp/d45" "$tmp/rep45/terrain"
"$bin" report "$tmp/rep45" >/dev/null 2>"$tmp/err"; rc=$?
[ $rc -eq 2 ] && grep -q "forward sweep" "$tmp/err" && [ ! -e "$tmp/rep45/report.md" ] || fail "report of a terrain/ folder without crab angle 0: exit $rc"

mkdir -p "$tmp/rep" && cp -r "$tmp/j1" "$tmp/rep/terrain"
"$bin" report "$tmp/rep" >/dev/null || fail "report of a terrain sweep"
[ -f "$tmp/rep/terrain.svg" ] && grep -q "## Terrain" "$tmp/rep/report.md" || fail "report lacks the terrain figure"
[ $fails -eq 0 ] && echo "terrain: all checks passed"
exit $((fails > 0))
