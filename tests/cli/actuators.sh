#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# crawlsim actuators, the force/torque panels of gait.svg, the sweep's peak columns and the
# report's actuator requirements table.
set -u
bin=$1; src=$2; fails=0
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
check() { if ! eval "$2"; then echo "FAIL: $1"; fails=$((fails + 1)); fi; }
robot=$src/configs/robots/three-dof-leg.json
check "actuators --help has examples and exit codes" '"$bin" actuators --help | grep -q "examples:" && "$bin" actuators --help | grep -q "3 internal error"'
check "the table prints the knee's peak torque" '"$bin" actuators --robot "$robot" --speed 0.3 --duration 3 > "$tmp/t.txt" && grep -q "^  all  knee" "$tmp/t.txt" && grep -q "friction coefficient needed" "$tmp/t.txt"'
check "markdown table" '"$bin" actuators --robot "$robot" --speed 0.3 --duration 2 --format markdown > "$tmp/t.md" && grep -q "^| all | knee |" "$tmp/t.md"'
check "markdown header has five cells (pipes in |tau| escaped)" '[ "$(grep "^| leg | joint" "$tmp/t.md" | sed "s/\\\\|//g" | tr -cd "|" | wc -c)" -eq 6 ]'
check "json is valid" '"$bin" actuators --robot "$robot" --speed 0.3 --duration 2 --format json | python3 -c "import json,sys; j=json.load(sys.stdin); assert j[\"actuators\"][\"joints\"][\"knee\"][\"peak_abs_torque_Nm\"][\"value\"] > 0"'
python3 - "$robot" "$tmp/nomass.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1])); d.pop("body"); json.dump(d, open(sys.argv[2], "w"))
PY
check "no mass: exit 2 and the message says how to give one" '"$bin" actuators --robot "$tmp/nomass.json" --duration 1 2>&1 >/dev/null | grep -q "body.mass"; [ "${PIPESTATUS[0]}" -eq 2 ]'
check "--mass supplies the mass" '"$bin" actuators --robot "$tmp/nomass.json" --mass 20 --duration 2 | grep -q "body 20 kg"'
check "--mass must be positive" '"$bin" actuators --robot "$robot" --mass -1 --duration 1 >/dev/null 2>&1; [ $? -eq 2 ]'
check "bad --format exits 2" '"$bin" actuators --robot "$robot" --format xml >/dev/null 2>&1; [ $? -eq 2 ]'
check "a failing run exits 1 and still prints the table" '"$bin" actuators --robot "$robot" --speed 1.5 --duration 3 > "$tmp/f.txt"; [ $? -eq 1 ] && grep -q "the run failed" "$tmp/f.txt"'
check "simulate --svg: gait.svg has force and torque panels" '"$bin" simulate --robot "$robot" --speed 0.3 --duration 3 --out "$tmp/run" --svg -q && xmllint --noout "$tmp/run/gait.svg" && grep -q "id=\"normal-forces\"" "$tmp/run/gait.svg" && grep -q "id=\"torque-knee\"" "$tmp/run/gait.svg"'
check "timeline has forces, angles, speeds, torques" 'head -1 "$tmp/run/timeline.csv" | grep -q "LF_fx,LF_fy,LF_fz" && head -1 "$tmp/run/timeline.csv" | grep -q "RR_q1,RR_q2,RR_q3,RR_qd1,RR_qd2,RR_qd3,RR_tau1,RR_tau2,RR_tau3"'
check "simulate with forces is byte-identical on rerun" '"$bin" simulate --robot "$robot" --speed 0.3 --duration 3 --out "$tmp/run2" -q && cmp -s "$tmp/run/timeline.csv" "$tmp/run2/timeline.csv" && cmp -s "$tmp/run/summary.json" "$tmp/run2/summary.json" && cmp -s "$tmp/run/events.jsonl" "$tmp/run2/events.jsonl"'
# The sweep's peak knee torque is that of the fastest successful run of the curve.
"$bin" sweep --robot "$robot" --motion crab --angles 0 --speeds 0.1:0.3:0.1 --gait wave --duration 3 --jobs 1 --quiet --out "$tmp/sw" || fails=$((fails + 1))
read -r vbest knee < <(python3 - "$tmp/sw/max_velocity.csv" <<'PY'
import csv, sys
r = next(csv.DictReader(open(sys.argv[1])))
print(r["max_success_speed_mps"], r["peak_torque_knee_Nm"])
PY
)
single=$("$bin" actuators --robot "$robot" --speed "$vbest" --duration 3 --format json | python3 -c 'import json,sys; print("%.10g" % json.load(sys.stdin)["actuators"]["joints"]["knee"]["peak_abs_torque_Nm"]["value"])')
check "max_velocity.csv carries the fastest run's peak knee torque ($knee vs $single)" '[ -n "$knee" ] && [ "$knee" = "$single" ]'
mkdir -p "$tmp/rep" && cp -r "$tmp/sw" "$tmp/rep/crab"
check "report has an actuator requirements table" '"$bin" report "$tmp/rep" >/dev/null && grep -q "## Actuator requirements — crab" "$tmp/rep/report.md" && grep -q "<h2>Actuator requirements" "$tmp/rep/report.html"'
check_no_temporaries "$tmp"
echo "actuators: $fails problems"
[ "$fails" -eq 0 ]
