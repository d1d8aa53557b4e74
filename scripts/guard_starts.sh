#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The guard's random-start figures (docs/model.md, "Body-motion planner"): runs the 16 random
# starts (simulate --start K --seed 1, K = 0..15, default robot, wave gait) of a commanded
# segments motion from rest and prints per start whether it failed (and how), whether it reached
# the command's end, its mean speed, its peak speed and its planner events; then the totals.
#
#   scripts/guard_starts.sh BIN SPEED CRAB_DEG [DURATION_S] [OUT]
#   scripts/guard_starts.sh build/release/crawlsim 0.4 45      # the 45-degree target
#   scripts/guard_starts.sh build/release/crawlsim 0.5 0       # forward
set -u
bin=${1:?usage: guard_starts.sh BIN SPEED CRAB_DEG [DURATION_S] [OUT]}
speed=${2:?speed}
crab=${3:?crab angle [deg]}
duration=${4:-25}
out=${5:-$(mktemp -d)}
starts=${STARTS:-16}
mkdir -p "$out"
motion="$out/motion.json"
printf '{"type":"segments","segments":[{"speed":%s,"crab_angle_deg":%s,"duration_s":%s}]}\n' \
  "$speed" "$crab" "$duration" >"$motion"
for ((k = 0; k < starts; ++k)); do
  "$bin" simulate --motion "$motion" --start "$k" --seed 1 -q --out "$out/s$k" >/dev/null 2>&1
  echo $? >"$out/s$k/rc"
done
python3 - "$out" "$starts" "$speed" <<'PY'
import json, sys
out, n, speed = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
fails = ends = reached = 0
print(f"{'start':>5} {'failed':<44} {'end':<4} {'mean':>6} {'peak':>6} {'stops':>5} {'shifts':>6} {'events':>6}")
for k in range(n):
    d = f"{out}/s{k}"
    s = json.load(open(f"{d}/summary.json"))
    c = s["command"]
    ev = [json.loads(l) for l in open(f"{d}/events.jsonl")]
    pl = [e for e in ev if e.get("event") == "planner"]
    stops = sum(e["action"] == "stop" for e in pl)
    peak = 0.0
    with open(f"{d}/timeline.csv") as f:
        head = f.readline().strip().split(",")
        ix, iy = head.index("vx"), head.index("vy")
        for line in f:
            r = line.split(",")
            peak = max(peak, (float(r[ix]) ** 2 + float(r[iy]) ** 2) ** 0.5)
    fail = "-"
    if not s["success"]:
        fails += 1
        fail = f'{s["failure"]["reason"][:30]} {s["failure"]["leg"]} {s["failure"]["time"]:.2f}s'
    ends += bool(c["reached_end"])
    reached += bool(c["reached_end"]) and peak >= speed * 0.99
    print(f"{k:>5} {fail:<44} {'yes' if c['reached_end'] else 'no':<4} {c['mean_speed_mps']:6.3f} {peak:6.3f}"
          f" {stops:>5} {c['body_shifts']:>6} {len(pl):>6}")
print(f"falls {fails}/{n}, reached the end {ends}/{n}, reached the end at full speed {reached}/{n}")
PY
