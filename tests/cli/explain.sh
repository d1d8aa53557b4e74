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
# Labels do not overlap, on terrain too (every decision of a run): each <text>'s box is measured
# as the figure places it (src/report/label_placer.cpp: DejaVu Sans advance widths of ASCII
# characters, 1 em for others; 0.8 em above the baseline, 0.2 below).
widths="$(dirname "$0")/../../src/report/label_placer.cpp"
labels_overlap() {
  python3 - "$1" "$widths" <<'PY'
import html, re, sys
src = open(sys.argv[2], encoding="utf-8").read()
table = {name: [int(v) for v in body.replace("\n", " ").split(",")]
         for name, body in re.findall(r"std::uint16_t, 95> (kRegular|kBold)\{([^}]*)\}", src)}
assert len(table.get("kRegular", [])) == 95 and len(table.get("kBold", [])) == 95, "width tables not found"
def width(s, bold):
    t = table["kBold" if bold else "kRegular"]
    return sum(t[ord(c) - 32] / 1000 if 32 <= ord(c) <= 126 else 1.0 for c in s)
boxes = []
for m in re.finditer(r'<text ([^>]*)>([^<]*)</text>', open(sys.argv[1], encoding="utf-8").read()):
    a = dict(re.findall(r'([\w-]+)="([^"]*)"', m.group(1)))
    if "transform" in a:
        continue
    s, size = html.unescape(m.group(2)), float(a["font-size"])
    w = width(s, a.get("font-weight") == "bold") * size
    x, y, anchor = float(a["x"]), float(a["y"]), a.get("text-anchor", "start")
    x0 = x - w / 2 if anchor == "middle" else x - w if anchor == "end" else x
    boxes.append((x0 + 1e-6, y - 0.8 * size + 1e-6, x0 + w - 1e-6, y + 0.2 * size - 1e-6, s))
bad = [(p[4], q[4]) for i, p in enumerate(boxes) for q in boxes[i + 1:]
       if p[0] < q[2] and q[0] < p[2] and p[1] < q[3] and q[1] < p[3]]
print("; ".join("%r over %r" % b for b in bad))
sys.exit(1 if bad else 0)
PY
}
"$bin" terrain --density 0.2 --seed 7 --out "$tmp/d20.json" >/dev/null || fail "terrain for the label check"
"$bin" simulate --terrain "$tmp/d20.json" --speed 0.2 --duration 6 --out "$tmp/d20" -q || fail "simulate on terrain for the label check"
decisions=$(grep -c '"event":"decision"' "$tmp/d20/events.jsonl")
[ "$decisions" -ge 8 ] || fail "the terrain run has only $decisions decisions"
for n in $(seq 1 "$decisions"); do
  "$bin" explain --run "$tmp/d20" --decision "$n" --out "$tmp/lbl" >/dev/null
  why=$(labels_overlap "$tmp/lbl/explain.svg") || fail "explain.svg of terrain decision $n has overlapping labels: $why"
done
# --time past the run's end explains the last decision and says so (stderr and explain.json).
end=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["end_time"])' "$tmp/c45/summary.json")
last=$(grep '"event":"decision"' "$tmp/c45/events.jsonl" | tail -1 | grep -o '"t":[0-9.e-]*' | cut -d: -f2)
"$bin" explain --run "$tmp/c45" --time 25 --out "$tmp/late" >/dev/null 2>"$tmp/late.err"
grep -q "past the run's end" "$tmp/late.err" || fail "explain --time 25 past the run's end ($end s) says nothing on stderr"
python3 - "$tmp/late/explain.json" "$end" "$last" <<'PY' || fail "explain.json of --time 25 past the run's end does not say so"
import json, sys
j = json.load(open(sys.argv[1]))
r = j.get("time_request", {})
assert r.get("past_run_end") is True and r.get("t") == 25 and abs(r.get("run_end_time", -1) - float(sys.argv[2])) < 1e-12, r
assert "past the run's end" in r.get("note", "") and abs(j["t"] - float(sys.argv[3])) < 1e-12, j["t"]
PY
"$bin" explain --run "$tmp/c45" --time 0.3 --out "$tmp/early" >/dev/null 2>"$tmp/early.err"
! grep -q "past the run's end" "$tmp/early.err" && grep -q '"past_run_end": false' "$tmp/early/explain.json" ||
  fail "explain --time inside the run notes a past end"
"$bin" explain --run "$tmp/fwd" --decision 100000 --out "$tmp/ex3" >/dev/null 2>&1; [ $? -eq 2 ] || fail "a missing decision exits 2"
# README's and explain --help's "why none was found" example really finds none.
"$bin" simulate --speed 1.0 --out "$tmp/fast" -q
"$bin" explain --run "$tmp/fast" --decision 5 --out "$tmp/ex4" >/dev/null; [ $? -eq 1 ] || fail "the README's 'why none was found' example found a foothold"
# simulate without --svg into a folder with an older --svg run leaves no stale drawing.
"$bin" simulate --speed 0.2 --duration 1 --out "$tmp/fwd" -q || fail "simulate into a used folder"
[ ! -e "$tmp/fwd/run.svg" ] && [ ! -e "$tmp/fwd/gait.svg" ] || fail "stale run.svg/gait.svg of the older --svg run left in the folder"
echo "explain: $fails problems"
[ "$fails" -eq 0 ]
