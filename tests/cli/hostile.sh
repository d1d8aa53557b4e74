#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Hostile command lines (the audit's classes): each ends with the expected exit code (1 or 2)
# within 60 s and 4 GB, names the flag, file or pointer in its message, and writes nothing.
# Usage: hostile.sh CRAWLSIM SOURCE_DIR [--no-memory-limit] (sanitizer builds reserve huge
# virtual memory, so they run without the 4 GB limit).
set -u
bin=$(realpath "$1"); src=$2; limit_mem=1; [ "${3:-}" = "--no-memory-limit" ] && limit_mem=0
fails=0; count=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
"$bin" simulate --speed 0.3 --duration 2 --out "$tmp/run" -q || { echo "FAIL: cannot make a run folder"; exit 1; }
mkdir -p "$tmp/in" "$tmp/w"
listing() { (cd "$tmp" && find . -type f | grep -v '^./w/' | sort); }
case_() {  # case_ EXIT FRAGMENT ARGS...  (OUT in ARGS is the folder that must stay unwritten)
  local want=$1 fragment=$2; shift 2
  count=$((count + 1))
  local args=() a
  for a in "$@"; do args+=("${a//OUT/$tmp/w/out}"); done
  local before; before=$(listing)
  local err rc
  err=$(cd "$tmp/w" && if [ "$limit_mem" = 1 ]; then ulimit -v 4194304; fi; timeout 60 "$bin" "${args[@]}" 2>&1 >/dev/null); rc=$?
  [ "$rc" -eq "$want" ] || { echo "FAIL [$*]: exit $rc, expected $want: $err"; fails=$((fails + 1)); }
  case "$err" in *"$fragment"*) ;; *) echo "FAIL [$*]: message '$err' lacks '$fragment'"; fails=$((fails + 1));; esac
  [ -z "$(ls -A "$tmp/w")" ] || { echo "FAIL [$*]: wrote $(ls -A "$tmp/w")"; fails=$((fails + 1)); rm -rf "${tmp:?}/w/"*; }
  [ "$(listing)" = "$before" ] || { echo "FAIL [$*]: changed the files it read"; fails=$((fails + 1)); }
}
R=$tmp/run
# finite values that used to reach an exact conversion as inf/NaN
case_ 2 "--speed must be between" simulate --speed 1e-300 --out OUT
case_ 2 "--crab-angle: the angle must be between -360deg and 360deg" simulate --crab-angle 1e308deg --out OUT
case_ 2 "--crab-angle: expected an angle" simulate --crab-angle 0x10deg --out OUT
case_ 2 "--crab-angle: the angle must be between" simulate --crab-angle 1e6 --out OUT
case_ 2 "--radius must be between" simulate --motion turn --radius 1e-300 --out OUT
# hangs and unbounded memory
case_ 2 "--duration must be between" simulate --duration 1e9 --out OUT
case_ 2 "--duration must be" sweep --motion crab --duration inf --out OUT
case_ 2 "--sample-period must be between" simulate --sample-period 1e-9 --out OUT
case_ 2 "timeline rows, more than" simulate --sample-period 1e-4 --duration 3600 --out OUT
case_ 2 "more than 1000000" sweep --motion crab --angles 0:359deg:0.01deg --speeds 0.001:10:0.001 --out OUT
case_ 2 "more than 100000 grid values" sweep --motion crab --angles 0:1:1e-9 --out OUT
case_ 2 "--jobs must be from 1 to 256" sweep --motion crab --jobs 100000 --out OUT
case_ 2 "--speeds: speeds must be between" sweep --motion crab --speeds 0:1:0.5 --out OUT
# written before validated
case_ 2 "--radii: radii must be between" reproduce --out OUT --radii 0:1:0.5
case_ 2 "--duration must be" reproduce --out OUT --duration 1e9
# garbage silently accepted
case_ 2 "--shard: expected K/N" sweep --motion crab --shard 1x/2 --out OUT
case_ 2 "--shard: expected K/N" sweep --motion crab --shard 0/2 --out OUT
case_ 2 "--direction applies to turns" sweep --motion crab --direction both --out OUT
case_ 2 "too many positional" simulate stray --out OUT
case_ 2 "too many positional" vmax 0.5
case_ 2 "--decision and --time are alternatives" explain --run "$R" --decision 1 --time 10 --out OUT
case_ 2 "--decision: N counts from 1" explain --run "$R" --decision 0 --out OUT
case_ 2 "--robot goes with --state" explain --run "$R" --decision 1 --robot "$src/configs/robots/dresscher2014.json" --out OUT
case_ 2 "--a must be smaller than --l-step" vmax --a 1 --l-step 0.5
case_ 2 "a (the paper's 0.08 m; give --a or --d) must be smaller than --l-step" vmax --l-step 0
case_ 2 "--l-step must be between" vmax --l-step 1e308 --d 1e308
case_ 2 "--t-step must be between" vmax --t-step 1e-300
# messages
case_ 2 "'walk' is neither a motion (crab, turn, crab-turn)" simulate --motion walk --out OUT
case_ 2 "'trot' is neither a gait (wave, random, periodic" simulate --gait trot --out OUT
case_ 2 "--motion: expected crab, turn or crab-turn" sweep --motion walk --out OUT
case_ 2 "is a directory, expected a file" simulate --robot "$src/configs" --out OUT
case_ 2 "missing.json: cannot open file" simulate --robot "$tmp/in/missing.json" --out OUT
case_ 2 "holds no sweep results" report "$tmp/in"
# found by a hostile user after the merge of issues 9, 11 and 12
"$bin" sweep --motion crab --angles 0:15deg:15deg --speeds 0.1:0.1:0.1 --gait wave --shard 1/2 --jobs 1 -q --out "$tmp/shard1" \
  >/dev/null 2>&1 || { echo "FAIL: cannot make a shard"; fails=$((fails + 1)); }
case_ 2 "is one of the shard folders" merge "$tmp/shard1" --out "$tmp/shard1"
mkdir -p "$tmp/rep/crab"
printf 'motion,gait,crab_angle_rad,crab_angle_deg,direction,max_success_speed_mps,max_contiguous_speed_mps,first_failure_speed_mps,first_failure_reason,ratio_to_vmax,vmax_eq4_mps\n' \
  > "$tmp/rep/crab/max_velocity.csv"
case_ 2 "no rows after the header" report "$tmp/rep"
case_ 2 "is not a regular file or a pipe" vmax --robot /dev/zero
case_ 2 "--mass must be between" actuators --mass 1e7 --out OUT
case_ 2 "nothing to resume (no reproduce-options.json" reproduce --out OUT --resume
case_ 2 "--radius applies to turns" simulate --motion crab --radius 3 --out OUT
case_ 2 "--direction applies to turns" simulate --direction right --out OUT
case_ 2 "--out is empty" simulate --out ''
case_ 2 "--robot is empty" simulate --robot '' --out OUT
printf '{"t": 0, "lt": "LF", "feet": {"LF": [0.6, 0.55], "RF": [5, -5], "RR": [-0.4, -0.55], "LR": [-0.4, 0.55]}}\n' > "$tmp/in/far.json"
case_ 2 "/feet/RF: the foot is outside RF's reachable area" explain --state "$tmp/in/far.json" --out OUT
printf '{"t": 0, "lt": "LF", "feet": {"LF": [0.6, 0.55], "RF": [0.6, -0.55], "RR": [-0.4, -0.55], "LR": [-0.4, 0.55]}}\n' > "$tmp/in/ok.json"
case_ 2 "the periodic gait has no foothold search" explain --state "$tmp/in/ok.json" --gait periodic --out OUT
# the outside audit (a hostile new user)
big=$src/tests/data/robots/big-reach.json
case_ 2 "--terrain-cell: cells of 0.01 m are too small for this robot's reach" sweep --motion crab --angles 0 --speeds 0.1 --robot "$big" --terrain-density 0.3 --terrain-cell 0.01 --out OUT
case_ 2 "--terrain-cell: cells of 0.01 m are too small" reproduce --robot "$big" --terrain-density 0.3 --terrain-cell 0.01 --out OUT
case_ 2 "--cell: cells of 0.01 m are too small" terrain --density 0.3 --cell 0.01 --robot "$big" --out OUT/t.json
case_ 2 "unrecognised option '--dur' (options are not abbreviated: did you mean --duration?)" simulate --dur 1 --out OUT
case_ 2 "unrecognised option '--ter' (options are not abbreviated: did you mean --terrain" sweep --motion crab --ter x --out OUT
case_ 2 "unrecognised option '--spe'" reproduce --spe 0.1:0.2:0.1 --out OUT
case_ 2 "unrecognised option '--dens'" terrain --dens 0.1 --out OUT/t.json
case_ 2 "--duration must be between 0.001 and 3600" commands --duration 1e300 --out OUT/s.csv
case_ 2 "--seed" commands --seed -1 --out OUT/s.csv
case_ 2 "--out FILE.csv is required" commands --seed 1
case_ 2 "--check reads a file; drop --out" commands --check "$src/configs/motions/mission.json" --out OUT/s.csv
case_ 2 "--perturb must be more than 0 and at most 100 m" sweep --motion crab --starts 2 --perturb 0 --out OUT
case_ 2 "--perturb must be more than 0 and at most 100 m" simulate --start 1 --perturb 0 --out OUT
case_ 2 "--perturb must be more than 0 and at most 100 m" simulate --start 1 --perturb -1 --out OUT
"$bin" sweep --motion crab --angles 0 --speeds 0.1 --gait wave --duration 0.5 --jobs 1 -q --out "$tmp/done" \
  >/dev/null 2>&1 || { echo "FAIL: cannot make a sweep"; fails=$((fails + 1)); }
case_ 2 "--speeds given without --motion: --resume alone continues the sweep of $tmp/done/sweep-spec.json" sweep --resume --speeds 0.2 --out "$tmp/done"
count=$((count + 1))
for c in simulate sweep reproduce; do
  "$bin" $c --help | grep -E -- "--(seed|start-margin|terrain-seed|terrain-seeds|terrain-cell|terrain-clearance) .*\(=" \
    && { echo "FAIL [$c --help]: shows a default that is refused without --start(s)/--terrain-density"; fails=$((fails + 1)); }
done
for c in merge report draw; do "$bin" $c --help | grep -q -- "--dir" && { echo "FAIL [$c --help]: lists --dir/--dirs"; fails=$((fails + 1)); }; done
count=$((count + 1))
"$bin" vmax --robot "$src/configs/robots/square-diagonal.json" >"$tmp/vsq.txt"
grep -q "^  (2)+(4) .* n/a$" "$tmp/vsq.txt" && ! grep -q "1.2245" "$tmp/vsq.txt" || { echo "FAIL [vmax square]: prints a bound that does not apply"; fails=$((fails + 1)); }
"$bin" vmax --robot "$src/configs/robots/square-diagonal.json" --format json | python3 -c 'import json,sys; j=json.load(sys.stdin); sys.exit(0 if j["V"] is None and j["equations"][-1]["V"] is None and j["t_step"] == 0.14 else 1)' \
  || { echo "FAIL [vmax square --format json]: a number for the bound that does not apply, or t_step with rounding noise"; fails=$((fails + 1)); }
"$bin" vmax --crab-angle 90deg --format json | grep -q '"l_step": 0.3,' || { echo "FAIL [vmax --crab-angle 90deg]: l_step printed with rounding noise"; fails=$((fails + 1)); }
"$bin" terrain --help | grep -q -- "--clearance 0.001\]" || { echo "FAIL [terrain --help]: usage omits --clearance"; fails=$((fails + 1)); }
# names the file system refuses: the folders made for them are removed again, exit 2 (not 3)
long=$(printf 't%.0s' $(seq 256))
case_ 2 "File name too long" terrain --density 0.1 --out "OUT/a/b/$long.json"
case_ 2 "File name too long" simulate --duration 1 --out "OUT/a/$long/run"
# a robot file far larger than any robot (parsed JSON takes ~30 times its text) is refused unread
python3 -c 'import sys; open(sys.argv[1], "w").write("{\"zzz\": [" + ",".join(["{}"] * 2200000) + "]}")' "$tmp/in/huge-robot.json"
case_ 2 "huge-robot.json: file is larger than 4 MiB" vmax --robot "$tmp/in/huge-robot.json"
# an input that is a FIFO nobody writes to reads as empty (no hang); a pipe with a writer is read
mkfifo "$tmp/in/robot-fifo.json"
case_ 2 "robot-fifo.json: malformed JSON" vmax --robot "$tmp/in/robot-fifo.json"
count=$((count + 1))
"$bin" vmax --robot <(cat "$src/configs/robots/dresscher2014.json") >/dev/null || { echo "FAIL [vmax --robot <(cat ...)]"; fails=$((fails + 1)); }
# explain --run rebuilds the stance from the run's files: a foot edited out of reach is refused
cp -r "$R" "$tmp/in/edited-start"
python3 - "$tmp/in/edited-start/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
s["config"]["start"] = {"kind": "random", "feet_B": {"LF": [1.7e308, 1.7e308], "RF": [0.6, -0.55], "RR": [-0.4, -0.55], "LR": [-0.4, 0.55]}}
json.dump(s, open(sys.argv[1], "w"))
PY
case_ 2 "feet_B/LF: the foot is outside LF's reachable area" explain --run "$tmp/in/edited-start" --decision 1 --out OUT
cp -r "$R" "$tmp/in/edited-touchdown"
python3 - "$tmp/in/edited-touchdown/events.jsonl" <<'PY'
import json, sys
lines = [json.loads(l) for l in open(sys.argv[1])]
for e in lines:
    if e["event"] == "touchdown":
        e["at"] = [99999, -99999]
        break
open(sys.argv[1], "w").write("".join(json.dumps(e) + "\n" for e in lines))
PY
case_ 2 "outside its reachable area at this decision" explain --run "$tmp/in/edited-touchdown" --decision 3 --out OUT
# an output path that is a FIFO (or device, or a link to one) is refused, and stays what it was
mkfifo "$tmp/in/pipe"
count=$((count + 1))
err=$(timeout 60 "$bin" terrain --density 0.1 --out "$tmp/in/pipe" 2>&1 >/dev/null); rc=$?
[ "$rc" -eq 2 ] && [ -p "$tmp/in/pipe" ] || { echo "FAIL [terrain --out FIFO]: exit $rc, $err"; fails=$((fails + 1)); }
case "$err" in *"is not a regular file"*) ;; *) echo "FAIL [terrain --out FIFO]: message '$err'"; fails=$((fails + 1));; esac
# a sweep folder whose checkpoint is a FIFO: refused at once (it blocked in open), nothing written
mkdir -p "$tmp/in/fifo-sweep" && mkfifo "$tmp/in/fifo-sweep/checkpoint.jsonl"
count=$((count + 1))
err=$(timeout 60 "$bin" sweep --motion crab --angles 0 --speeds 0.1 --gait wave --duration 1 --jobs 1 -q --out "$tmp/in/fifo-sweep" 2>&1); rc=$?
[ "$rc" -eq 2 ] && [ "$(ls "$tmp/in/fifo-sweep")" = "checkpoint.jsonl" ] || { echo "FAIL [sweep, FIFO checkpoint]: exit $rc, $err, left $(ls "$tmp/in/fifo-sweep")"; fails=$((fails + 1)); }
# a run folder cut short is refused by draw and explain, and nothing is drawn into it
for cut in timeline events empty-events; do
  mkdir -p "$tmp/in/cut-$cut" && cp "$R"/timeline.csv "$R"/events.jsonl "$R"/summary.json "$tmp/in/cut-$cut/"
done
head -n 50 "$R/timeline.csv" > "$tmp/in/cut-timeline/timeline.csv"
head -n 10 "$R/events.jsonl" > "$tmp/in/cut-events/events.jsonl"
: > "$tmp/in/cut-empty-events/events.jsonl"
case_ 2 "timeline.csv: line 50" draw "$tmp/in/cut-timeline"
case_ 2 "the run's last event is not its end" draw "$tmp/in/cut-events"
case_ 2 "the run's last event is not its end" draw "$tmp/in/cut-empty-events"
case_ 2 "the run's last event is not its end" explain --run "$tmp/in/cut-events" --decision 1 --out OUT
case_ 2 "unexpected argument 'extra'" --version extra
# commanded runs: explain refuses them, commands writes only .csv, simulate never overwrites its inputs
"$bin" simulate --motion "$src/configs/motions/mission.json" --duration 1 --out "$tmp/cmd" -q 2>/dev/null
case_ 2 "is a commanded run (segments); explain replays runs of Fig. 12's motions" explain --run "$tmp/cmd" --decision 1 --out OUT
case_ 2 "--out must end in .csv" commands --seed 1 --out OUT/s.txt
case_ 2 "--planner applies to commanded motions" simulate --planner guard --out OUT
case_ 2 "--speed applies to Fig. 12's motions" simulate --motion "$src/configs/motions/mission.json" --speed 0.3 --out OUT
case_ 2 "needs a motion known in advance" simulate --motion "$src/configs/motions/mission.json" --gait periodic --out OUT
cp "$src/configs/motions/joystick-seed1.csv" "$tmp/cmd/timeline.csv"
case_ 2 "is a file simulate writes into --out" simulate --motion "$tmp/cmd/timeline.csv" --out "$tmp/cmd"
# envelopes: a folder without sweep results, a bad quantile, a malformed max_velocity.csv, a constant motion
mkdir -p "$tmp/in/empty-sweep" "$tmp/in/bad-sweep" "$tmp/in/periodic-sweep"
cp "$src/tests/data/bad/max_velocity/letters.csv" "$tmp/in/bad-sweep/max_velocity.csv"
grep -v ',wave,\|,random,' "$src/tests/data/envelope/reproduce/crab/max_velocity.csv" > "$tmp/in/periodic-sweep/max_velocity.csv"
env_ok=$src/tests/data/envelope/reproduce
mkdir -p "$tmp/in/terrain-sweep"
awk -F, -v OFS=, '{ $5 = $5 OFS (NR == 1 ? "terrain_density" : "0.1"); print }' "$env_ok/crab/max_velocity.csv" > "$tmp/in/terrain-sweep/max_velocity.csv"
case_ 2 "terrain-sweep/max_velocity.csv:1: a terrain sweep" envelope "$tmp/in/terrain-sweep" --out OUT/e.json
case_ 2 "absent-sweep: no such folder" envelope "$tmp/in/absent-sweep" --out OUT/e.json
case_ 2 "empty-sweep/max_velocity.csv: no such file" envelope "$tmp/in/empty-sweep" --out OUT/e.json
case_ 2 "run/max_velocity.csv: no such file" envelope "$R" --out OUT/e.json
case_ 2 "bad-sweep/max_velocity.csv:2: column max_success_speed_mps" envelope "$tmp/in/bad-sweep" --out OUT/e.json
case_ 2 "periodic-sweep/max_velocity.csv: no rows of the wave or random gait" envelope "$tmp/in/periodic-sweep" --out OUT/e.json
case_ 2 "--quantile must be between 0 and 1" envelope "$env_ok" --quantile 1.5 --out OUT/e.json
case_ 2 "--quantile must be between 0 and 1" envelope "$env_ok" --quantile -0.1 --out OUT/e.json
case_ 2 "--out E.json is required" envelope "$env_ok"
case_ 2 "give the sweep or reproduce folder DIR" envelope --out OUT/e.json
case_ 2 "--envelope applies to commanded motions" simulate --envelope "$tmp/in/e.json" --out OUT
case_ 2 "e-missing.json: cannot open file" simulate --motion "$src/configs/motions/mission.json" --envelope "$tmp/in/e-missing.json" --out OUT
# a temporary file that a killed crawlsim left (kill -9 between write and rename) goes at the next write
mkdir -p "$tmp/stale" && "$bin" simulate --speed 0.3 --duration 1 --out "$tmp/stale" -q
stale_pid=999999; while kill -0 "$stale_pid" 2>/dev/null; do stale_pid=$((stale_pid - 1)); done
echo partial > "$tmp/stale/.crawlsim-$stale_pid-0.tmp"; echo mine > "$tmp/stale/.crawlsim-$$-0.tmp"
count=$((count + 1))
"$bin" simulate --speed 0.3 --duration 1 --out "$tmp/stale" -q
[ ! -e "$tmp/stale/.crawlsim-$stale_pid-0.tmp" ] && [ -e "$tmp/stale/.crawlsim-$$-0.tmp" ] ||
  { echo "FAIL [stale temporaries]: $(ls -A "$tmp/stale")"; fails=$((fails + 1)); }
echo "$count hostile command lines checked, $fails problems"
[ "$fails" -eq 0 ]
