#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Sweeps with many starts: a start's stance and every result are byte-identical across --jobs 1
# and 2, three shards merged, and a run resumed after SIGKILL; simulate --start K --seed S
# reproduces the sweep's row; --perturb, bad values, and the report's bands and table.
set -u
bin=$1; fails=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/common.sh"
args=(--motion crab --angles 0:90deg:45deg --speeds 0.2:0.8:0.3 --duration 5 --gait all --starts 5 --seed 42 --quiet)
"$bin" sweep "${args[@]}" --jobs 1 --out "$tmp/j1" || { echo "FAIL: sweep --starts"; exit 1; }
"$bin" sweep "${args[@]}" --jobs 2 --out "$tmp/j2" || fail "sweep --jobs 2"
same "$tmp/j1" "$tmp/j2"
# rows: (wave 5 + random 5 + periodic 1 starts) × 3 angles × 3 speeds
[ "$(tail -n +2 "$tmp/j1/runs.csv" | wc -l)" -eq $(((5 + 5 + 1) * 3 * 3)) ] || fail "runs.csv row count"
[ "$(tail -n +2 "$tmp/j1/starts.csv" | wc -l)" -eq 5 ] || fail "starts.csv lists 5 starts"
head -1 "$tmp/j1/max_velocity.csv" | grep -q ",samples,max_success_speed_min_mps,max_success_speed_q1_mps,max_success_speed_median_mps," ||
  fail "max_velocity.csv lacks the distribution columns"

for k in 1 2 3; do "$bin" sweep "${args[@]}" --jobs 1 --shard $k/3 --out "$tmp/s$k" || fail "shard $k/3"; done
"$bin" merge "$tmp/s1" "$tmp/s2" "$tmp/s3" --out "$tmp/merged" || fail "merge"
same "$tmp/j1" "$tmp/merged"

setsid "$bin" sweep "${args[@]}" --jobs 2 --out "$tmp/killed" & pid=$!
for _ in $(seq 1 400); do [ -f "$tmp/killed/checkpoint.jsonl" ] && [ "$(wc -l < "$tmp/killed/checkpoint.jsonl")" -ge 10 ] && break; sleep 0.02; done
kill -9 "$pid" 2>/dev/null; wait "$pid" 2>/dev/null
for _ in $(seq 1 100); do  # the workers die with their parent (PR_SET_PDEATHSIG) and release the folder's lock
  [ -z "$(ps -eo sid=,stat= | awk -v s="$pid" '$1 == s && $2 !~ /^Z/')" ] && break; sleep 0.05
done
"$bin" sweep --out "$tmp/killed" --resume --quiet || fail "resume from the folder"
same "$tmp/j1" "$tmp/killed"

# simulate --start K --seed S reproduces the sweep's row (success, end time, transfers, distance).
checked=0
while IFS=, read -r id motion gait angle dir start speed ok end reason leg transfers distance margin; do
  "$bin" simulate --motion crab --gait "$gait" --crab-angle "$angle" --speed "$speed" --duration 5 --start "$start" --seed 42 \
    --quiet --out "$tmp/sim$id"
  got=$(python3 -c 'import json,sys; s=json.load(open(sys.argv[1])); print("%d %.17g %d %.17g" % (s["success"], s["end_time"], s["transfers"], s["distance"]))' "$tmp/sim$id/summary.json")
  want=$(python3 -c 'import sys; print("%d %.17g %d %.17g" % (int(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])))' "$ok" "$end" "$transfers" "$distance")
  [ "$got" = "$want" ] || fail "simulate --start $start reproduces run $id ($gait, $angle rad, $speed m/s): $got vs $want"
  checked=$((checked + 1))
done < <(grep -E '^[0-9]+,crab,(wave|random),[^,]*,left,[34],' "$tmp/j1/runs.csv" | head -6)
[ "$checked" -eq 6 ] || fail "only $checked sweep rows were rerun with simulate --start"

# --perturb: the config's stance with each foot moved by at most E.
"$bin" sweep --motion crab --angles 45deg --speeds 0.3 --duration 3 --gait wave --starts 4 --perturb 0.001 --quiet --out "$tmp/pert" ||
  fail "sweep --perturb"
python3 - "$tmp/pert/starts.csv" <<'PY' || fail "perturbed feet within 1 mm of start 0"
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
base = rows[0]
assert [r["kind"] for r in rows] == ["config", "perturbed", "perturbed", "perturbed"], rows
for r in rows[1:]:
    for leg in ("LF", "RF", "RR", "LR"):
        d = math.hypot(float(r[leg + "_x_B_m"]) - float(base[leg + "_x_B_m"]), float(r[leg + "_y_B_m"]) - float(base[leg + "_y_B_m"]))
        assert 0 < d <= 0.001 * (1 + 1e-12), (leg, d)
PY

expect2() {  # expect2 DESCRIPTION ARGS...: exit 2 with a message, no output folder
  local what=$1; shift
  rm -rf "$tmp/bad"
  "$bin" "$@" --out "$tmp/bad" >/dev/null 2>"$tmp/err"; rc=$?
  [ $rc -eq 2 ] && [ -s "$tmp/err" ] && [ ! -e "$tmp/bad" ] || fail "$what: exit $rc (want 2 with a message and no folder): $(cat "$tmp/err")"
}
expect2 "--starts 0" sweep --motion crab --angles 0 --speeds 0.3 --starts 0
expect2 "--starts 1e9" sweep --motion crab --angles 0 --speeds 0.3 --starts 1000000000
expect2 "--seed -1" sweep --motion crab --angles 0 --speeds 0.3 --starts 2 --seed -1
expect2 "--seed 2^53" sweep --motion crab --angles 0 --speeds 0.3 --starts 2 --seed 9007199254740992
expect2 "--perturb -1" sweep --motion crab --angles 0 --speeds 0.3 --starts 2 --perturb -1
expect2 "--start-margin with --perturb" sweep --motion crab --angles 0 --speeds 0.3 --starts 2 --perturb 0.01 --start-margin 0.01
expect2 "--start-margin wider than the areas" sweep --motion crab --angles 0 --speeds 0.3 --starts 2 --start-margin 0.2
expect2 "--seed without --start" simulate --speed 0.3 --seed 4
expect2 "--start -1" simulate --speed 0.3 --start -1
"$bin" sweep --out "$tmp/j1" --resume --starts 6 --quiet >/dev/null 2>&1; [ $? -eq 2 ] || fail "--resume with other --starts must exit 2"

# The report: quartile bands, start 0's curve, the starts table and the success-rate figure.
mkdir -p "$tmp/rep" && cp -r "$tmp/j1" "$tmp/rep/crab"
"$bin" report "$tmp/rep" >/dev/null || fail "report of a sweep with starts"
grep -q "## Starts: capability or luck?" "$tmp/rep/report.md" || fail "report lacks the starts table"
grep -q "^| π/4 | " "$tmp/rep/report.md" || fail "starts table lacks π/4"
grep -q 'fill-rule="evenodd"' "$tmp/rep/fig13a.svg" || fail "fig13a lacks the quartile band"
grep -q 'stroke-dasharray="4,3"' "$tmp/rep/fig13a.svg" || fail "fig13a lacks start 0's curve"
[ -f "$tmp/rep/success_forward.svg" ] || fail "no success-rate figure"
grep -q '<img src="robot.svg"' "$tmp/rep/report.html" || fail "report.html lacks the robot's top view"
grep -q '<code>crab/runs.csv</code>\|href="crab/runs.csv"' "$tmp/rep/report.html" || fail "report.html does not link crab/runs.csv"
grep -q '`' "$tmp/rep/report.html" && fail "report.html shows raw backticks"
grep -q '<table>' "$tmp/rep/report.html" || fail "report.html has no tables"
# Without the forward direction in the sweep there is no forward success-rate figure, nor a link to one.
"$bin" sweep --motion crab --angles 45deg:90deg:45deg --speeds 0.1:0.3:0.2 --duration 2 --starts 2 --seed 1 --quiet \
  --out "$tmp/rep45/crab" || fail "sweep without 0 deg"
"$bin" report "$tmp/rep45" >/dev/null || fail "report of a sweep without 0 deg"
[ ! -e "$tmp/rep45/success_forward.svg" ] || fail "a sweep without 0 deg has a forward success-rate figure"
grep -q "success_forward" "$tmp/rep45/report.md" && fail "report.md links a forward success-rate figure it has not drawn"
# 200 perturbed starts checked along 24 directions on a terrain of 10 000 zones: the zones' bucket
# index answers at once (it took 16 s and more, every zone tested for every foot); the starts
# are those of the shard that runs nothing, so only the drawing and checking is timed
python3 - "$tmp/zones.json" <<'PY'
import json, sys
zones = [{"outer": [[3 + i * 0.5, -25 + j * 0.5], [3.2 + i * 0.5, -25 + j * 0.5], [3.2 + i * 0.5, -24.8 + j * 0.5],
                    [3 + i * 0.5, -24.8 + j * 0.5]]} for i in range(100) for j in range(100)]
json.dump({"name": "many-zones", "zones": zones}, open(sys.argv[1], "w"))
PY
timeout 8 "$bin" sweep --motion crab --angles 0:345deg:15deg --speeds 0.1 --duration 0.5 --gait random --starts 200 --seed 3 \
  --perturb 0.01 --terrain "$tmp/zones.json" --jobs 1 -q --shard 100000/100000 --out "$tmp/zones" \
  || fail "200 starts on a 10 000-zone terrain: not drawn within 8 s (exit $?)"
grep -q '"runs_executed": 0' "$tmp/zones/provenance.json" || fail "200 starts on a 10 000-zone terrain: provenance.json"
[ $fails -eq 0 ] && echo "starts: all checks passed"
exit $((fails > 0))
