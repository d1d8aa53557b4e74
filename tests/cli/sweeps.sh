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
"$bin" sweep --motion crab --angles 0 --speeds 0.1 --duration 1 --quiet --out "$tmp/other" || fails=$((fails + 1))
"$bin" merge "$tmp/s1" "$tmp/s2" "$tmp/s3" --out "$tmp/other" >/dev/null 2>&1; [ $? -eq 2 ] || { echo "FAIL: merge over a different sweep must exit 2"; fails=$((fails + 1)); }
[ "$(wc -l < "$tmp/other/runs.csv")" -eq 4 ] || { echo "FAIL: merge over a different sweep changed it"; fails=$((fails + 1)); }

if command -v parallel >/dev/null; then
  CRAWLSIM=$bin bash "$src/scripts/sweep-parallel.sh" 3 "$tmp/par" "${args[@]}" >/dev/null || { echo "FAIL: sweep-parallel.sh"; fails=$((fails + 1)); }
  same "$tmp/j1" "$tmp/par"
else
  echo "FAIL: GNU parallel not installed"; fails=$((fails + 1))
fi

started() {  # started DIR N: waits until DIR/checkpoint.jsonl has N lines
  for _ in $(seq 1 400); do
    [ -f "$1/checkpoint.jsonl" ] && [ "$(wc -l < "$1/checkpoint.jsonl")" -ge "$2" ] && return 0
    sleep 0.05
  done
}
in_session() { ps -eo sid=,pid=,stat= | awk -v s="$1" '$1 == s && $3 !~ /^Z/ {print $2}'; }  # running (not zombie)
# SIGKILL of the parent alone: its workers must die with it (none running one second later).
setsid "$bin" sweep "${args[@]}" --jobs 2 --out "$tmp/killed" & pid=$!
started "$tmp/killed" 4
kill -9 "$pid" 2>/dev/null; wait "$pid" 2>/dev/null
sleep 1
left=$(in_session "$pid")
[ -z "$left" ] || { echo "FAIL: workers $left still run 1 s after kill -9 of the sweep's parent"; fails=$((fails + 1)); kill -9 $left 2>/dev/null; }
lines=$(wc -l < "$tmp/killed/checkpoint.jsonl")
if [ -f "$tmp/killed/runs.csv" ]; then echo "note: sweep finished before the kill"; fi
printf '{"id": 7, "succ' >> "$tmp/killed/checkpoint.jsonl"
"$bin" sweep "${args[@]}" --jobs 2 --out "$tmp/killed" --resume || { echo "FAIL: resume"; fails=$((fails + 1)); }
same "$tmp/j1" "$tmp/killed"
resumed=$(grep -o '"runs_resumed": [0-9]*' "$tmp/killed/provenance.json" | grep -o '[0-9]*$')
[ "${resumed:-0}" -ge 1 ] || { echo "FAIL: nothing was resumed (checkpoint had $lines lines)"; fails=$((fails + 1)); }
"$bin" sweep "${args[@]}" --out "$tmp/j1" >/dev/null 2>&1; [ $? -eq 2 ] || { echo "FAIL: sweep into a used folder without --resume must exit 2"; fails=$((fails + 1)); }

# SIGTERM (and SIGINT) stop a sweep cleanly: workers stopped, every checkpoint line whole, resumable.
for sig in TERM INT; do
  d=$tmp/stopped-$sig
  setsid "$bin" sweep "${args[@]}" --jobs 2 --out "$d" 2>"$d.err" & pid=$!
  started "$d" 2
  kill -"$sig" "$pid"; wait "$pid"; rc=$?
  [ -z "$(in_session "$pid")" ] || { echo "FAIL: workers left after SIG$sig"; fails=$((fails + 1)); }
  if [ -f "$d/runs.csv" ]; then echo "note: sweep finished before SIG$sig"; else
    [ "$rc" -gt 128 ] || { echo "FAIL: SIG$sig: exit status $rc, expected death by the signal"; fails=$((fails + 1)); }
    grep -q "continue with --resume" "$d.err" || { echo "FAIL: SIG$sig message: $(cat "$d.err")"; fails=$((fails + 1)); }
  fi
  bad=$(grep -cv '^{.*}$' "$d/checkpoint.jsonl")
  [ "$bad" -eq 0 ] || { echo "FAIL: SIG$sig left $bad torn checkpoint lines"; fails=$((fails + 1)); }
  "$bin" sweep --resume --out "$d" --quiet || { echo "FAIL: resume after SIG$sig (spec from the folder)"; fails=$((fails + 1)); }
  same "$tmp/j1" "$d"
done

# --resume without grid options takes the sweep from the folder; a folder in use is refused.
"$bin" sweep --motion crab --resume --out "$tmp/j1" --quiet || { echo "FAIL: resume of a finished sweep from its folder"; fails=$((fails + 1)); }
[ "$("$bin" sweep --motion crab --angles 0:360deg:90deg --speeds 0.1 --duration 1 --gait wave -q --out "$tmp/full" && cut -d, -f4 "$tmp/full/runs.csv" | tail -n +2 | tr '\n' ' ')" = "0 1.5707963267948966 3.141592653589793 4.71238898038469 " ] \
  || { echo "FAIL: 0:360deg:90deg must run each direction once"; fails=$((fails + 1)); }
# A reproduction with its own grid, killed and resumed with --resume alone, gives the same sweeps.
rargs=(--speeds 0.05:1.1:0.05 --angles 0:315deg:45deg --radii 0.5:2:0.5 --duration 20 --quiet)
setsid "$bin" reproduce "${rargs[@]}" --jobs 2 --out "$tmp/rk" >/dev/null & pid=$!
started "$tmp/rk/crab" 8
kill -9 "$pid" 2>/dev/null; wait "$pid" 2>/dev/null; sleep 0.2
"$bin" reproduce --out "$tmp/rk" --resume --quiet >/dev/null || { echo "FAIL: reproduce --resume alone"; fails=$((fails + 1)); }
"$bin" reproduce "${rargs[@]}" --jobs 2 --out "$tmp/ru" >/dev/null || { echo "FAIL: reproduce"; fails=$((fails + 1)); }
for m in crab turn crab-turn; do same "$tmp/ru/$m" "$tmp/rk/$m"; done
# a checkpoint line repeated or naming a run outside the sweep is ignored with a warning
cp -r "$tmp/j1" "$tmp/dup"
head -1 "$tmp/dup/checkpoint.jsonl" >> "$tmp/dup/checkpoint.jsonl"
head -1 "$tmp/dup/checkpoint.jsonl" | sed 's/"id":[0-9]*/"id":9999/' >> "$tmp/dup/checkpoint.jsonl"
warn=$("$bin" sweep "${args[@]}" --resume --out "$tmp/dup" 2>&1 >/dev/null)
case "$warn" in *"2 line(s) name a run id outside this sweep"*) ;; *) echo "FAIL: no warning for repeated/foreign checkpoint lines: $warn"; fails=$((fails + 1));; esac
same "$tmp/j1" "$tmp/dup"
# the outside audit: a worker killed from outside is reported as such (exit 1, not 3), resumable
setsid "$bin" sweep "${args[@]}" --jobs 2 --out "$tmp/wk" 2>"$tmp/wk.err" & pid=$!
started "$tmp/wk" 2
worker=$(pgrep -P "$pid" | head -1)
if [ -n "$worker" ] && [ ! -f "$tmp/wk/runs.csv" ]; then
  kill -9 "$worker"; wait "$pid"; rc=$?
  [ "$rc" -eq 1 ] || { echo "FAIL: a killed worker: exit $rc, expected 1: $(cat "$tmp/wk.err")"; fails=$((fails + 1)); }
  grep -q "sweep worker $worker was killed by signal 9 (Killed) from outside crawlsim: .*continue with --resume" "$tmp/wk.err" \
    || { echo "FAIL: killed worker message: $(cat "$tmp/wk.err")"; fails=$((fails + 1)); }
  "$bin" sweep --resume --out "$tmp/wk" --quiet || { echo "FAIL: resume after a killed worker"; fails=$((fails + 1)); }
  same "$tmp/j1" "$tmp/wk"
else
  wait "$pid"; echo "note: no worker to kill (sweep finished first)"
fi
# bad checkpoint lines are counted exactly: 3 complete bad lines (the last one too), a torn end not
cp -r "$tmp/j1" "$tmp/bad3"
{ echo 'garbage'; cat "$tmp/j1/checkpoint.jsonl"; echo '{}'; echo '{"id": 1}'; printf '{"id": 7, "succ'; } > "$tmp/bad3/checkpoint.jsonl"
warn=$("$bin" sweep --resume --out "$tmp/bad3" --quiet 2>&1 >/dev/null)
case "$warn" in *"checkpoint.jsonl: 3 line(s) are not finished runs of this sweep"*) ;; *) echo "FAIL: bad-line count of --resume: $warn"; fails=$((fails + 1));; esac
same "$tmp/j1" "$tmp/bad3"
for k in 1 2 3; do cp -r "$tmp/s$k" "$tmp/b$k"; done
{ echo 'x'; echo 'y'; } >> "$tmp/b2/checkpoint.jsonl"
warn=$("$bin" merge "$tmp/b1" "$tmp/b2" "$tmp/b3" --out "$tmp/bm" 2>&1 >/dev/null)
case "$warn" in *"b2/checkpoint.jsonl: 2 line(s) that are not finished runs of this shard"*) ;; *) echo "FAIL: bad-line count of merge: $warn"; fails=$((fails + 1));; esac
same "$tmp/j1" "$tmp/bm"
# merge of shards of different sweeps names the sweep-spec.json members that differ
"$bin" sweep --motion crab --angles 0:90deg:45deg --speeds 0.1:0.7:0.15 --duration 5 --quiet --jobs 1 --shard 2/3 --out "$tmp/o2" \
  || fails=$((fails + 1))
err=$("$bin" merge "$tmp/s1" "$tmp/o2" "$tmp/s3" --out "$tmp/om" 2>&1); rc=$?
[ "$rc" -eq 2 ] && [ ! -e "$tmp/om" ] || { echo "FAIL: merge of different sweeps: exit $rc"; fails=$((fails + 1)); }
case "$err" in *"o2 belongs to a different sweep than $tmp/s1 (sweep-spec.json differs in /duration)"*) ;; *) echo "FAIL: merge message: $err"; fails=$((fails + 1));; esac
# a resume with nothing left to run records its own wall time and keeps the earlier executions'
cp -r "$tmp/j1" "$tmp/noop"
"$bin" sweep --resume --out "$tmp/noop" --quiet || fails=$((fails + 1))
python3 - "$tmp/j1/provenance.json" "$tmp/noop/provenance.json" <<'PY' || fails=$((fails + 1))
import json, sys
first, now = (json.load(open(p)) for p in sys.argv[1:])
earlier = now["earlier_executions"]
ok = (now["runs_executed"] == 0 and now["wall_time_s"] > 0 and len(earlier) == len(first.get("earlier_executions", [])) + 1
      and earlier[-1]["wall_time_s"] == first["wall_time_s"] and now["all_executions"]["runs_executed"] == 45
      and abs(now["all_executions"]["wall_time_s"] - sum(e["wall_time_s"] for e in earlier) - now["wall_time_s"]) < 1e-9)
sys.exit(0 if ok else print("FAIL: provenance after a no-op resume:", json.dumps(now)) or 1)
PY
echo "sweeps: $fails problems (killed after $lines finished runs, resumed $resumed)"
[ "$fails" -eq 0 ]
