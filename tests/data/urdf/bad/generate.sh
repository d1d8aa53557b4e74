#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Writes the bad URDFs of this folder (run it after editing; the files are checked in): each is
# the mammal of configs/urdf/mammal.urdf cut down to its joints (hip abduction about x, thigh and
# knee about y, a fixed foot) with one thing wrong. NAME.expect beside each (written by hand)
# holds the fragment of the message tests/cli/urdf.sh expects.
#   tests/data/urdf/bad/generate.sh           (rewrites the files here)
#   tests/data/urdf/bad/generate.sh --good F  (writes the template, nothing wrong, to F: tests/cli/urdf.sh)
set -eu
joint() {  # joint NAME TYPE PARENT CHILD XYZ AXIS [LIMIT-ATTRIBUTES|none]
  local limit=${7:-lower=\"-1.5\" upper=\"1.5\"}
  echo "  <joint name=\"$1\" type=\"$2\">"
  echo "    <parent link=\"$3\"/>"
  echo "    <child link=\"$4\"/>"
  echo "    <origin xyz=\"$5\" rpy=\"0 0 0\"/>"
  [ "$2" = fixed ] || echo "    <axis xyz=\"$6\"/>"
  [ "$2" = fixed ] || [ "$limit" = none ] || echo "    <limit $limit effort=\"30\" velocity=\"20\"/>"
  echo "  </joint>"
}
link() { echo "  <link name=\"$1\"><inertial><mass value=\"${2:-0.5}\"/><inertia ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.001\" iyz=\"0\" izz=\"0.001\"/></inertial></link>"; }
# leg PREFIX X Y [KNEE-TYPE] [KNEE-LIMIT] [FOOT-TYPE]: one leg of the mammal, hip at (X, Y), the
# thigh 0.08 m outwards (the side of PREFIX's first letter, L or R).
leg() {
  local p=$1 knee_type=${4:-revolute} knee_limit=${5:-lower=\"-2.6\" upper=\"-0.4\"} foot_type=${6:-fixed}
  local out=0.08 abduct='lower="-0.2" upper="0.6"'
  case $p in R*) out=-0.08 abduct='lower="-0.6" upper="0.2"' ;; esac
  joint "${p}_hip_abduct" revolute trunk "${p}_hip" "$2 $3 0" "1 0 0" "$abduct"
  link "${p}_hip" 0.6
  joint "${p}_thigh" revolute "${p}_hip" "${p}_thigh_link" "0 $out 0" "0 1 0"
  link "${p}_thigh_link" 1.0
  joint "${p}_knee" "$knee_type" "${p}_thigh_link" "${p}_calf" "0 0 -0.25" "0 1 0" "$knee_limit"
  link "${p}_calf" 0.3
  joint "${p}_foot_fixed" "$foot_type" "${p}_calf" "${p}_foot" "0 0 -0.25" "0 1 0"
  echo "  <link name=\"${p}_foot\"/>"
}
head_() { echo '<?xml version="1.0"?>'; echo '<!-- SPDX-License-Identifier: MIT -->'; echo "<!-- $1 (written by generate.sh) -->"; echo '<robot name="mammal">'; link trunk "${2:-12.0}"; }
tail_() { echo '</robot>'; }
good() { head_ "the template, nothing wrong"; leg LF 0.3 0.1; three; tail_; }
three() { leg RF 0.3 -0.1; leg RR -0.3 -0.1; leg LR -0.3 0.1; }
if [ "${1:-}" = --good ]; then good > "$2"; exit 0; fi
cd "$(dirname "$0")"
{ head_ "four legs, one of them (LF) with a fixed knee: two revolute joints"; leg LF 0.3 0.1 fixed; three; tail_; } > two-revolute.urdf
{ head_ "four legs, one of them (LF) with a revolute foot joint: four revolute joints"; leg LF 0.3 0.1 revolute "" revolute; three; tail_; } > four-revolute.urdf
{ head_ "LF's knee is continuous"; leg LF 0.3 0.1 continuous; three; tail_; } > continuous-knee.urdf
{ head_ "LF's knee is prismatic"; leg LF 0.3 0.1 prismatic 'lower="-0.1" upper="0.1"'; three; tail_; } > prismatic-knee.urdf
{ head_ "LF's knee is revolute without a limit"; leg LF 0.3 0.1 revolute none; three; tail_; } > no-limit.urdf
{ head_ "LF's knee has lower > upper"; leg LF 0.3 0.1 revolute 'lower="-0.4" upper="-2.6"'; three; tail_; } > inverted-limits.urdf
{ head_ "LF's knee has lower = upper"; leg LF 0.3 0.1 revolute 'lower="-1" upper="-1"'; three; tail_; } > equal-limits.urdf
{ head_ "two legs"; leg LF 0.3 0.1; leg RF 0.3 -0.1; tail_; } > two-legs.urdf
{ head_ "six legs"; leg LF 0.3 0.1; leg LM 0 0.1; leg RM 0 -0.1; three; tail_; } > six-legs.urdf
{ head_ "RF's hip moved to the left front: two hips in the LF quadrant"; leg LF 0.3 0.1; leg RF 0.25 0.12; leg RR -0.3 -0.1; leg LR -0.3 0.1; tail_; } > two-hips-one-quadrant.urdf
{ head_ "LF's hip at x = -0.1, on the hips' centre line x = -0.1"; leg LF -0.1 0.1; three; tail_; } > hip-on-centre-line.urdf
{ head_ "LF's hip at x = 1e300"; leg LF 1e300 0.1; three; tail_; } > huge-offset.urdf
{ head_ "LF's hip at x = nan"; leg LF nan 0.1; three; tail_; } > nan-origin.urdf
{ head_ "the trunk's mass is 1e30 kg" 1e30; leg LF 0.3 0.1; three; tail_; } > huge-mass.urdf
{ head_ "the trunk's mass is -5 kg" -5; leg LF 0.3 0.1; three; tail_; } > negative-mass.urdf
{ head_ "the legs' mass is 1e300 kg"; leg LF 0.3 0.1; three; tail_; } | sed 's/mass value="0.5"/mass value="1e300"/; s/mass value="1.0"/mass value="1e300"/' > huge-leg-mass.urdf
{ head_ "LF's hip link has an inertia of 1e300"; leg LF 0.3 0.1; three; tail_; } | sed '/name="LF_hip"/s/ixx="0.001"/ixx="1e300"/' > huge-inertia.urdf
# not URDF at all
{ echo '<?xml version="1.0"?>'; echo '<!-- SPDX-License-Identifier: MIT -->'; echo '<robot name="mammal">'; link trunk; echo '  <joint name="LF_hip_abduct" type="revolute">'; } > malformed.urdf
{ echo '<?xml version="1.0"?>'; echo '<!-- SPDX-License-Identifier: MIT -->'; echo '<sdf version="1.6"><model name="mammal"><link name="trunk"/></model></sdf>'; } > not-a-robot.urdf
