#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# crawlsim robot --from-urdf (docs/configs.md, "Importing a robot from URDF: what is refused"):
# every bad URDF of tests/data/urdf/bad/ and every bad option is refused with exit 2, the file
# and the joint, link or option at fault named on stderr, and nothing written (neither the
# --out file nor its .svg nor a hidden temporary); the example URDFs import, the written robot
# loads and checks, vmax runs on it, the three-dof import gives the vmax of
# configs/robots/three-dof-leg.json, a second import gives the same bytes, and --check refuses
# a hand-edited area vertex out of reach. Needs bash, awk, head, tr (no python).
# Usage: urdf.sh CRAWLSIM SOURCE_DIR
set -u
bin=$(realpath "$1"); root=$(realpath "$2"); fails=0; count=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/common.sh"
bad=$root/tests/data/urdf/bad
mammal=$root/configs/urdf/mammal.urdf; three=$root/configs/urdf/three-dof-leg.urdf
mkdir -p "$tmp/w" "$tmp/in"
# refused FRAGMENT NAMED ARGS...: exit 2 within 60 s, FRAGMENT and NAMED (the file, or "" when
# an option is at fault) on stderr, and the folder $tmp/w (where OUT in ARGS points) left empty.
refused() {
  local fragment=$1 named=$2; shift 2
  count=$((count + 1))
  local args=() a err rc
  for a in "$@"; do args+=("${a//OUT/$tmp/w/robot.json}"); done
  err=$(cd "$tmp/w" && ulimit -s 8192 && timeout 60 "$bin" robot "${args[@]}" --svg 2>&1 >/dev/null); rc=$?
  [ "$rc" -eq 2 ] || fail "[$*]: exit $rc, expected 2: $err"
  case "$err" in *"$fragment"*) ;; *) fail "[$*]: message '$err' lacks '$fragment'";; esac
  case "$err" in *"$named"*) ;; *) fail "[$*]: message '$err' does not name '$named'";; esac
  [ "$(printf '%s\n' "$err" | grep -c .)" -le 2 ] || fail "[$*]: more than a progress line and the error: $err"
  [ -z "$(ls -A "$tmp/w")" ] || { fail "[$*]: wrote $(ls -A "$tmp/w")"; rm -rf "${tmp:?}/w/"* "$tmp"/w/.[!.]*; }
}
# the corpus: each file with its .expect fragment
n=0
for f in "$bad"/*.urdf; do
  [ -f "${f%.urdf}.expect" ] || { fail "$f has no .expect"; continue; }
  refused "$(cat "${f%.urdf}.expect")" "$f" --from-urdf "$f" --height 0.4 --out OUT
  n=$((n + 1))
done
[ "$n" -ge 15 ] || fail "only $n bad URDFs in $bad"
# the corpus' template itself imports: each bad file is refused for its one change
"$bad/generate.sh" --good "$tmp/in/good.urdf"
"$bin" robot --from-urdf "$tmp/in/good.urdf" --height 0.4 --out "$tmp/good.json" >/dev/null 2>&1 || fail "the corpus' template does not import"
# options
refused "has no reachable area at base height 2 m: no ground point is in reach inside the joint limits" "$mammal" --from-urdf "$mammal" --height 2 --out OUT
refused "link LF_foot" "$mammal" --from-urdf "$mammal" --height 2 --out OUT
refused "link LF_foot: leg LF has no reachable area at base height 0.4 m over the whole --height-range" "$mammal" \
  --from-urdf "$mammal" --height 0.4 --height-range 0.3:2 --out OUT
refused "--height-range: must contain --height" "" --from-urdf "$mammal" --height 0.4 --height-range 0.5:0.6 --out OUT
refused "--feet: no link named 'nope' in the URDF" "$mammal" --from-urdf "$mammal" --height 0.4 --feet LF_foot,RF_foot,nope,LR_foot --out OUT
refused "--feet: expected four foot link names A,B,C,D, got 3" "" --from-urdf "$mammal" --height 0.4 --feet LF_foot,RF_foot,RR_foot --out OUT
refused "--feet: link 'imu' is fixed to the base, not a foot" "$mammal" --from-urdf "$mammal" --height 0.4 --feet LF_foot,RF_foot,imu,LR_foot --out OUT
refused "--feet: link 'LF_foot' named twice" "" --from-urdf "$mammal" --height 0.4 --feet LF_foot,RF_foot,LF_foot,LR_foot --out OUT
refused "link LF_thigh_link: is reached through 2 revolute joints" "$mammal" --from-urdf "$mammal" --height 0.4 --feet LF_thigh_link,RF_foot,RR_foot,LR_foot --out OUT
refused "joint LF_hip_abduct: lies on the way to two feet" "$mammal" --from-urdf "$mammal" --height 0.4 --feet LF_foot,LF_calf,RR_foot,LR_foot --out OUT
refused "--height H is required" "" --from-urdf "$mammal" --out OUT
refused "--height must be between" "" --from-urdf "$mammal" --height nan --out OUT
refused "--height must be between" "" --from-urdf "$mammal" --height 1e300 --out OUT
refused "--out robot.json is required" "" --from-urdf "$mammal" --height 0.4
refused "not a folder" "$tmp/w" --from-urdf "$mammal" --height 0.4 --out "$tmp/w"
refused "not a folder" "$tmp/w/sub/" --from-urdf "$mammal" --height 0.4 --out "$tmp/w/sub/"
refused "cannot open file" "$tmp/in/missing.urdf" --from-urdf "$tmp/in/missing.urdf" --height 0.4 --out OUT
refused "is a directory" "$tmp/in" --from-urdf "$tmp/in" --height 0.4 --out OUT
: > "$tmp/in/empty.urdf"
refused "not a valid URDF" "$tmp/in/empty.urdf" --from-urdf "$tmp/in/empty.urdf" --height 0.4 --out OUT
head -c 20000000 /dev/zero | tr '\0' ' ' > "$tmp/in/huge.urdf"
refused "larger than" "$tmp/in/huge.urdf" --from-urdf "$tmp/in/huge.urdf" --height 0.4 --out OUT
rm -f "$tmp/in/huge.urdf"
# a chain of 100000 links (urdfdom's tree and its destruction would recurse that deep)
awk 'BEGIN { print "<robot name=\"deep\"><link name=\"l0\"/>"
  for (i = 1; i <= 100000; i++) printf "<link name=\"l%d\"/><joint name=\"j%d\" type=\"fixed\"><parent link=\"l%d\"/><child link=\"l%d\"/></joint>\n", i, i, i - 1, i
  print "</robot>" }' > "$tmp/in/deep.urdf"
refused "links, more than" "$tmp/in/deep.urdf" --from-urdf "$tmp/in/deep.urdf" --height 0.4 --out OUT
# the examples import, load, check and run
for ex in mammal:0.4 three-dof-leg:0.3; do
  name=${ex%:*}; h=${ex#*:}
  "$bin" robot --from-urdf "$root/configs/urdf/$name.urdf" --height "$h" --out "$tmp/$name.json" --svg >"$tmp/$name.txt" 2>&1 \
    || fail "importing $name.urdf: $(cat "$tmp/$name.txt")"
  [ -s "$tmp/$name.svg" ] || fail "no $name.svg beside $name.json"
  "$bin" robot --check "$tmp/$name.json" >"$tmp/$name-check.txt" 2>&1 || fail "robot --check $name.json: $(cat "$tmp/$name-check.txt")"
  [ "$(grep -c "points of the area, all reachable inside the joint limits" "$tmp/$name-check.txt")" -eq 4 ] || fail "robot --check $name.json: not every leg reports every point reachable: $(cat "$tmp/$name-check.txt")"
  "$bin" vmax --robot "$tmp/$name.json" >/dev/null 2>&1 || fail "vmax --robot $name.json"
  "$bin" robot --from-urdf "$root/configs/urdf/$name.urdf" --height "$h" --out "$tmp/$name-again.json" >/dev/null 2>&1 || fail "importing $name.urdf again"
  cmp -s "$tmp/$name.json" "$tmp/$name-again.json" || fail "two imports of $name.urdf differ"
  check_no_temporaries "$tmp"
done
vmax_of() { "$bin" vmax --robot "$1" --format json 2>/dev/null | tr -d ' \n' | awk -F'"V":' 'NF > 1 { split($2, a, /[,}]/); print a[1] }'; }
va=$(vmax_of "$tmp/three-dof-leg.json"); vb=$(vmax_of "$root/configs/robots/three-dof-leg.json")
awk -v a="$va" -v b="$vb" 'BEGIN { d = a - b; exit !(a != "" && b != "" && a + 0 > 0 && d <= 1e-9 && -d <= 1e-9) }' \
  || fail "vmax of the imported three-dof robot $va differs from configs/robots/three-dof-leg.json's $vb by more than 1e-9"
# --check refuses a hand-edited area out of reach: leg 0's polygon moved 1 m outwards (+y), still convex
awk 'block == 0 && /"vertices": \[/ { block = 1 } block == 1 && /^        \]/ { block = 2 }
  block == 1 && /^ *-?[0-9]/ { if (++n % 2 == 0) { sub(/-?[0-9][0-9.e+-]*/, sprintf("%.17g", $1 + 1)) } } { print }' \
  "$tmp/three-dof-leg.json" > "$tmp/in/moved.json"
cmp -s "$tmp/three-dof-leg.json" "$tmp/in/moved.json" && fail "the hand edit changed nothing"
err=$("$bin" robot --check "$tmp/in/moved.json" 2>&1 >/dev/null); rc=$?
[ "$rc" -eq 2 ] || fail "robot --check of a moved vertex: exit $rc, expected 2: $err"
case "$err" in *"moved.json"*"/legs/0/reachable_area"*"vertex ("*"is out of the leg's reach within its joint limits"*) ;; *) fail "robot --check of a moved vertex: '$err'";; esac
echo "urdf: $count refusals checked, $fails failures"
[ "$fails" -eq 0 ]
