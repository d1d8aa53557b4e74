#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Results stay put: every output file of a fixed set of commands (a small `reproduce`, the
# README's examples, the kernels/terrain/starts/actuators cases) is byte-identical to the
# golden files in tests/data/golden/ (their README says what they are and how they were made).
#   golden.sh BIN SRC           compare (the test)
#   golden.sh BIN SRC --write   regenerate the golden files (only on purpose: say why in the commit)
set -u
bin=$(readlink -f "$1"); src=$(readlink -f "$2"); mode=${3:-compare}
gold=$src/tests/data/golden
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
out=$tmp/out; mkdir -p "$out"
cd "$out" || exit 1
R=$src/configs/robots; M=$src/configs/motions; G=$src/configs/gaits
fails=0
run() {  # run NAME EXPECTED_EXIT CMD...: stdout to NAME.stdout, stderr to NAME.stderr
  local name=$1 want=$2; shift 2
  "$bin" "$@" >"$name.stdout" 2>"$name.stderr"
  local rc=$?
  echo "$rc" > "$name.exit"
  [ "$rc" = "$want" ] || { echo "FAIL: $name: crawlsim $* exited $rc, want $want"; fails=$((fails + 1)); }
}
grid=(--speeds 0.1:1.1:0.2 --angles 0:345deg:45deg --radii 0.5:3:0.5 --duration 6 --jobs 2 -q)
run reproduce 0 reproduce --out reproduce "${grid[@]}"
run reproduce-3dof 0 reproduce --out reproduce-3dof --robot "$R/three-dof-leg.json" --speeds 0.2:0.8:0.3 --angles 0:90deg:45deg --radii 1:2:1 --duration 4 --jobs 2 -q
run vmax 0 vmax
run vmax-json 0 vmax --robot "$R/dresscher2014.json" --format json
run vmax-args 0 vmax --l-step 0.4 --t-step 0.12 --d 0.3
run vmax-45 0 vmax --crab-angle 45deg
run vmax-square 1 vmax --robot "$R/square-diagonal.json"
run sim-forward 0 simulate --motion crab --speed 0.3 --out runs/forward --svg -q
run sim-crab45 1 simulate --motion crab --crab-angle 45deg --gait random --speed 0.6 --out runs/crab45 --svg -q
run sim-turn2 0 simulate --motion turn --radius 2 --speed 0.1 --out runs/turn2 -q
run sim-crabturn 0 simulate --motion crab-turn --radius 1 --speed 0.1 --duration 8 --out runs/crabturn -q
run sim-periodic 0 simulate --gait periodic --speed 0.1 --out runs/periodic --svg -q
run sim-3dof 0 simulate --robot "$R/three-dof-leg.json" --motion "$M/forward.json" --out runs/3dof --svg -q
run sim-mission 0 simulate --motion "$M/mission.json" --duration 6 --out runs/mission --svg -q
run sim-fast 1 simulate --speed 1.0 --out runs/fast -q
run sim-start 1 simulate --speed 0.5 --start 3 --seed 1 --duration 8 --out runs/s3 -q
run sim-rear 1 simulate --robot "$R/dresscher2014-rear-com.json" --gait "$G/wave-design-reading.json" --duration 6 --out runs/rear -q
run sim-square 0 simulate --robot "$R/square-diagonal.json" --crab-angle 45deg --speed 0.2 --duration 6 --out runs/square -q
run sim-terrain 0 simulate --terrain "$src/configs/terrains/stream-and-rocks.json" --speed 0.2 --duration 40 --svg --out runs/stream -q
run terrain 0 terrain --density 0.2 --seed 7 --svg --out terrains/d20.json
run sim-terrain-random 0 simulate --terrain terrains/d20.json --speed 0.2 --duration 6 --svg --out runs/d20 -q
run act-forward 0 actuators --robot "$R/three-dof-leg.json" --motion crab --speed 0.3
run act-turn 0 actuators --robot "$R/three-dof-leg.json" --motion turn --radius 2 --speed 0.1 --mass 15 --duration 8
run act-md 0 actuators --robot "$R/three-dof-leg.json" --format markdown --out runs/act3dof --duration 6
run act-json 0 actuators --robot "$R/three-dof-leg.json" --format json --duration 3
run act-fail 1 actuators --robot "$R/three-dof-leg.json" --speed 1.5 --duration 3
run explain-1 0 explain --run runs/forward --decision 1 --out ex/first
run explain-7 0 explain --run runs/forward --decision 7 --kernel exact --out ex/seven
run explain-stuck 1 explain --run runs/fast --decision 5 --out ex/stuck
run explain-terrain 0 explain --run runs/d20 --decision 8 --out ex/terrain
run draw 0 draw runs/turn2
run sweep-turn 0 sweep --motion turn --radii 0.75:1.5:0.75 --speeds 0.1:0.3:0.2 --direction both --gait all --duration 6 --jobs 2 -q --out sweeps/turn
run sweep-crabturn 0 sweep --motion crab-turn --radii 1:1:1 --speeds 0.1:0.3:0.2 --gait all --duration 6 --jobs 2 -q --out sweeps/crabturn
run sweep-starts 0 sweep --motion crab --angles 0:90deg:45deg --speeds 0.2:0.8:0.3 --duration 5 --gait all --starts 5 --seed 42 --jobs 2 -q --out sweeps/starts
run sweep-perturb 0 sweep --motion crab --angles 45deg --speeds 0.3 --duration 3 --gait wave --starts 4 --perturb 0.001 -q --out sweeps/perturb
run sweep-terrain 0 sweep --motion crab --angles 0:90deg:90deg --speeds 0.1:0.5:0.2 --duration 4 --gait all --terrain-density 0:0.4:0.2 --terrain-seeds 2 --terrain-seed 5 --jobs 2 -q --out sweeps/terrain
run sweep-3dof 0 sweep --robot "$R/three-dof-leg.json" --motion crab --angles 0 --speeds 0.1:0.3:0.1 --gait wave --duration 3 --jobs 1 -q --out sweeps/3dof
cp "$src/configs/urdf/mammal.urdf" "$src/configs/urdf/three-dof-leg.urdf" .
run robot-mammal 0 robot --from-urdf mammal.urdf --height 0.4 --out robots/mammal.json --svg
run robot-3dof 0 robot --from-urdf three-dof-leg.urdf --height 0.3 --com-offset -0.1,0 --out robots/three-dof.json
run robot-check 0 robot --check robots/mammal.json
run sim-mammal 0 simulate --robot robots/mammal.json --speed 0.1 --crab-angle 90deg --duration 6 --out runs/mammal --svg -q
run act-mammal 0 actuators --robot robots/mammal.json --speed 0.2 --duration 4
run explain-mammal 0 explain --run runs/mammal --decision 2 --out ex/mammal
run terrain-mammal 0 terrain --robot robots/mammal.json --density 0.1 --seed 3 --out terrains/mammal.json
run sim-mammal-terrain 0 simulate --robot robots/mammal.json --terrain terrains/mammal.json --speed 0.1 --duration 6 --out runs/mammal-terrain -q
run sweep-mammal 0 sweep --robot robots/mammal.json --motion crab --angles 0:90deg:90deg --speeds 0.2:0.6:0.2 --gait wave --duration 3 --jobs 2 -q --out sweeps/mammal
run reproduce-mammal 0 reproduce --robot robots/mammal.json --speeds 0.2:0.4:0.2 --angles 0:90deg:90deg --radii 1:2:1 --duration 3 --jobs 2 -q --out reproduce-mammal
rm -f mammal.urdf three-dof-leg.urdf
mkdir -p rep && cp -r sweeps/starts rep/crab && cp -r sweeps/turn rep/turn
run report 0 report rep

# Parts that differ between executions of the same commands: wall times, the order in which
# parallel workers finish (checkpoint lines), and the temporary folder in paths.
python3 - "$out" "$src" <<'PY'
import json, os, re, sys
root, src = sys.argv[1], sys.argv[2]
def drop_wall(j):
    if isinstance(j, dict):
        return {k: drop_wall(v) for k, v in j.items() if k != "wall_time_s"}
    if isinstance(j, list):
        return [drop_wall(v) for v in j]
    return j
for d, _, files in os.walk(root):
    for f in files:
        p = os.path.join(d, f)
        text = open(p, encoding="utf-8", errors="surrogateescape").read()
        if f == "checkpoint.jsonl":
            text = "".join(sorted(text.splitlines(True)))
        elif f == "provenance.json":
            text = json.dumps(drop_wall(json.loads(text)), indent=2, sort_keys=True) + "\n"
        elif f.endswith(".md"):
            text = re.sub(r"^(\| [a-z-]+ \| `crawlsim [^\n]*` \| )[0-9.]+( \|)", r"\1W\2", text, flags=re.M)
        elif f.endswith(".html"):
            text = re.sub(r"(<td><code>crawlsim [^\n]*</code></td>\n<td>)[0-9.]+(</td>)", r"\1W\2", text)
        text = text.replace(src, "SRC").replace(root, "OUT")
        open(p, "w", encoding="utf-8", errors="surrogateescape").write(text)
PY

manifest() { (cd "$1" && find . -type f | LC_ALL=C sort | xargs sha256sum); }
if [ "$mode" = --write ]; then
  [ $fails -eq 0 ] || { echo "golden: not written: $fails commands exited otherwise than expected"; exit 1; }
  rm -rf "$gold/files" && mkdir -p "$gold/files"
  manifest "$out" > "$gold/MANIFEST.sha256"
  # Readable copies of the smaller files, for a diff when a hash differs.
  (cd "$out" && find . -type f -size -48k | LC_ALL=C sort | while read -r f; do
     mkdir -p "$gold/files/$(dirname "$f")" && cp "$f" "$gold/files/$f"; done)
  echo "golden: wrote $(wc -l < "$gold/MANIFEST.sha256") file hashes to $gold"
  exit $fails
fi
manifest "$out" > "$tmp/now.sha256"
if ! cmp -s "$gold/MANIFEST.sha256" "$tmp/now.sha256"; then
  diff "$gold/MANIFEST.sha256" "$tmp/now.sha256" | grep '^[<>]' | head -20
  while read -r _ f; do
    [ -f "$gold/files/$f" ] && ! cmp -s "$gold/files/$f" "$out/$f" && { echo "--- $f"; diff "$gold/files/$f" "$out/$f" | head -10; }
  done < <(diff <(sort "$gold/MANIFEST.sha256") <(sort "$tmp/now.sha256") | sed -n 's/^> //p' | head -10)
  echo "FAIL: outputs differ from tests/data/golden"
  fails=$((fails + 1))
fi
[ $fails -eq 0 ] && echo "golden: $(wc -l < "$tmp/now.sha256") files byte-identical" || exit 1
