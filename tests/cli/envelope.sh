#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The velocity limiter (docs/model.md, "Velocity limiter"): crawlsim envelope builds the same
# bytes twice from tests/data/envelope/reproduce, and an envelope from a real sweep and a real
# reproduce folder (never writing over a sweep file); simulate --envelope with a commanded
# motion (the mission, a joystick stream, a path) counts clamps > 0 in summary.json#/command,
# records the envelope in config, and its reference speed (timeline ref_vx, ref_vy) never exceeds
# the envelope (a constant 0.15 m/s); without --envelope the same run's reference is faster.
set -u
bin=$1; root=$2; fails=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/common.sh"
"$bin" envelope "$root/tests/data/envelope/reproduce" --out "$tmp/a.json" >/dev/null || fail "envelope of the fixture"
"$bin" envelope "$root/tests/data/envelope/reproduce" --out "$tmp/b.json" >/dev/null || fail "envelope of the fixture, again"
cmp -s "$tmp/a.json" "$tmp/b.json" || fail "the same sweeps give different envelope files"
"$bin" sweep --motion crab --angles 0:270deg:90deg --speeds 0.1:0.3:0.1 --duration 2 --gait wave --jobs 2 -q --out "$tmp/sw" \
  || fail "crab sweep"
"$bin" envelope "$tmp/sw" --quantile 0.5 --out "$tmp/sw.json" >/dev/null || fail "envelope of a sweep"
python3 - "$tmp/sw.json" <<'PY' || fail "the sweep's envelope"
import json, sys
e = json.load(open(sys.argv[1]))
t = e["tables"]
assert e["quantile"] == 0.5 and [x["gait"] for x in t] == ["wave"], e
assert t[0]["crab_angles_deg"] == [0, 90, 180, 270] and t[0]["curvatures_per_m"] == [0], t
assert all(0 <= r[0] <= 0.3 for r in t[0]["speeds_mps"]), t
PY
"$bin" reproduce --out "$tmp/rep" --angles 0:270deg:90deg --radii 0.5:1:0.5 --speeds 0.1:0.3:0.1 --duration 2 --gait both \
  --starts 2 --seed 1 --jobs 2 >/dev/null 2>&1 || fail "reproduce"
"$bin" envelope "$tmp/rep" --out "$tmp/rep.json" >/dev/null || fail "envelope of a reproduce folder"
python3 - "$tmp/rep.json" <<'PY' || fail "the reproduce folder's envelope"
import json, sys
e = json.load(open(sys.argv[1]))
assert [t["gait"] for t in e["tables"]] == ["wave", "random"], e
for t in e["tables"]:  # crab angles of the crab sweep; curvatures 0 (crab) and 1/r of the turn and crab-turn sweeps
    assert t["crab_angles_deg"] == [0, 90, 180, 270] and t["curvatures_per_m"] == [0, 1, 2], t
    assert all(0 <= v <= 0.3 for row in t["speeds_mps"] for v in row), t
PY
cp "$tmp/rep/crab/max_velocity.csv" "$tmp/before.csv"
"$bin" envelope "$tmp/rep" --out "$tmp/rep/crab/max_velocity.csv" >/dev/null 2>&1 && fail "envelope --out over a sweep file"
cmp -s "$tmp/before.csv" "$tmp/rep/crab/max_velocity.csv" || fail "envelope --out overwrote a sweep file"
cp "$tmp/rep/crab/sweep.json" "$tmp/before.json"
"$bin" envelope "$tmp/rep" --out "$tmp/rep/crab/sweep.json" >/dev/null 2>&1 && fail "envelope --out over the sweep's sweep.json"
cmp -s "$tmp/before.json" "$tmp/rep/crab/sweep.json" || fail "envelope --out overwrote sweep.json"
"$bin" envelope "$tmp/rep" --out "$tmp/e.txt" >/dev/null 2>&1 && fail "envelope --out to a file that is not .json"
[ -e "$tmp/e.txt" ] && fail "envelope --out e.txt was written"
cat > "$tmp/slow.json" <<'JSON'
{"$schema": "configs/schema/envelope.schema.json", "source": "by hand", "quantile": 0.25,
 "tables": [{"gait": "wave", "crab_angles_deg": [0, 180], "curvatures_per_m": [-1, 1], "speeds_mps": [[0.15, 0.15], [0.15, 0.15]]}]}
JSON
check_run() {  # check_run NAME MOTION CLAMPS: clamps as given, reference at most 0.15 m/s, envelope in config
  "$bin" simulate --motion "$2" --envelope "$tmp/slow.json" --planner none --duration 12 --out "$tmp/$1" -q 2>/dev/null
  "$bin" simulate --motion "$2" --planner none --duration 12 --out "$tmp/$1-free" -q 2>/dev/null
  python3 - "$tmp/$1" "$tmp/$1-free" "$3" <<'PY' || fail "simulate --envelope, $1"
import csv, json, math, sys
run, free, clamps = sys.argv[1], sys.argv[2], sys.argv[3]
s = json.load(open(run + "/summary.json"))
assert s["command"]["clamps"] > 0 and (clamps == "any" or s["command"]["clamps"] == int(clamps)), s["command"]
assert s["config"]["envelope"]["tables"][0]["gait"] == "wave" and s["config"]["envelope_file"].endswith("slow.json"), s["config"]
assert json.load(open(free + "/summary.json"))["command"]["clamps"] == 0
def top(folder):
    return max(math.hypot(float(r["ref_vx"]), float(r["ref_vy"])) for r in csv.DictReader(open(folder + "/timeline.csv")))
assert top(run) <= 0.15 + 1e-12, top(run)
assert top(free) > 0.2, top(free)
PY
}
check_run mission "$root/configs/motions/mission.json" 4
check_run stream "$root/configs/motions/joystick-seed1.csv" any
check_run path "$root/configs/motions/path-square.json" any
echo "envelope: $fails problems"
[ "$fails" -eq 0 ]
