#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# explain and draw: valid SVG with the expected layers; explain.json carries exactly the decision
# the simulator made (same P, same vertex count of the combined area: the same code path).
set -u
bin=$1; fails=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
"$bin" simulate --speed 0.3 --duration 3 --out "$tmp/fwd" --svg -q || fail "simulate --svg"
"$bin" explain --run "$tmp/fwd" --decision 1 --out "$tmp/ex1" >/dev/null || fail "explain decision 1 should find a foothold (exit 0)"
for f in "$tmp/ex1/explain.svg" "$tmp/fwd/run.svg" "$tmp/fwd/gait.svg"; do
  xmllint --noout "$f" || fail "$f is not valid XML"
done
for id in area-O area-D area-A area-B area-C combined chosen support com-path legend reach-LF foot-LF km-RR scale-bar; do
  grep -q "id=\"$id\"" "$tmp/ex1/explain.svg" || fail "explain.svg lacks layer $id"
done
for id in support-patterns com-path footprints-LF footprints-RR legend; do
  grep -q "id=\"$id\"" "$tmp/fwd/run.svg" || fail "run.svg lacks layer $id"
done
for id in gait-diagram stability-margin kinematic-margins; do
  grep -q "id=\"$id\"" "$tmp/fwd/gait.svg" || fail "gait.svg lacks layer $id"
done
first=$(grep '"event":"decision"' "$tmp/fwd/events.jsonl" | head -1)
p_event=$(echo "$first" | grep -o '"P":\[[^]]*\]' | tr -d ' ')
p_explain=$(tr -d ' \n' < "$tmp/ex1/explain.json" | grep -o '"P":\[[^]]*\]')
[ -n "$p_event" ] && [ "$p_event" = "$p_explain" ] || fail "explain P $p_explain differs from the simulator's $p_event"
v_event=$(echo "$first" | grep -o '"rejected":"","vertices":[0-9]*' | grep -o '[0-9]*$')
v_explain=$(tr -d ' \n' < "$tmp/ex1/explain.json" | sed 's/.*"combined":\[//; s/\],"pieces".*//' | grep -o '"exact"' | wc -l)
[ "$v_event" = "$v_explain" ] || fail "combined area has $v_explain vertices in explain.json, $v_event in events.jsonl"
# A run whose initial stance turns with the motion (the default robot at 90 deg): the first
# decisions, made before every foot has stepped, are the simulator's.
"$bin" simulate --crab-angle 90deg --speed 0.3 --duration 2 --out "$tmp/c90" -q || fail "simulate at 90 deg"
for n in 1 2 3; do
  "$bin" explain --run "$tmp/c90" --decision $n --out "$tmp/x90-$n" >/dev/null || fail "explain decision $n at 90 deg"
  p_event=$(grep '"event":"decision"' "$tmp/c90/events.jsonl" | sed -n ${n}p | grep -o '"P":\[[^]]*\]' | tr -d ' ')
  p_explain=$(tr -d ' \n' < "$tmp/x90-$n/explain.json" | grep -o '"P":\[[^]]*\]')
  [ -n "$p_event" ] && [ "$p_event" = "$p_explain" ] || fail "90 deg, decision $n: explain P $p_explain, simulator $p_event"
done
"$bin" simulate --speed 1.0 --duration 8 --out "$tmp/c45" -q
n=$(grep '"event":"decision"' "$tmp/c45/events.jsonl" | grep -n '"found":false' | head -1 | cut -d: -f1)
if [ -n "$n" ]; then
  "$bin" explain --run "$tmp/c45" --decision "$n" --out "$tmp/ex2" >/dev/null; [ $? -eq 1 ] || fail "a failing decision exits 1"
  grep -q "why: " "$tmp/ex2/explain.svg" || fail "failing decision's figure says why"
  grep -q '"found": false' "$tmp/ex2/explain.json" || fail "explain.json of a failing decision"
else
  fail "the 1.0 m/s run had no failing decision"
fi
"$bin" explain --run "$tmp/fwd" --decision 100000 --out "$tmp/ex3" >/dev/null 2>&1; [ $? -eq 2 ] || fail "a missing decision exits 2"
# README's and explain --help's "why none was found" example really finds none.
"$bin" simulate --speed 1.0 --out "$tmp/fast" -q
"$bin" explain --run "$tmp/fast" --decision 5 --out "$tmp/ex4" >/dev/null; [ $? -eq 1 ] || fail "the README's 'why none was found' example found a foothold"
# simulate without --svg into a folder with an older --svg run leaves no stale drawing.
"$bin" simulate --speed 0.2 --duration 1 --out "$tmp/fwd" -q || fail "simulate into a used folder"
[ ! -e "$tmp/fwd/run.svg" ] && [ ! -e "$tmp/fwd/gait.svg" ] || fail "stale run.svg/gait.svg of the older --svg run left in the folder"
echo "explain: $fails problems"
[ "$fails" -eq 0 ]
