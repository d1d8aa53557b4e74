#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A small reproduction: report.html/.md and three SVG figures, valid XML with the expected layers.
set -u
bin=$1; fails=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
"$bin" reproduce --out "$tmp/r" --angles 0:270deg:90deg --radii 1:2:1 --speeds 0.1:0.5:0.2 --duration 4 --quiet >/dev/null \
  || { echo "FAIL: reproduce"; exit 1; }
for f in report.html report.md vmax.json fig13a.svg fig13b.svg fig13c.svg; do
  [ -s "$tmp/r/$f" ] || { echo "FAIL: $f missing"; fails=$((fails + 1)); }
done
for f in "$tmp"/r/*.svg; do
  xmllint --noout "$f" || { echo "FAIL: $f is not valid XML"; fails=$((fails + 1)); }
  for id in gait-wave gait-random gait-periodic vmax legend; do
    grep -q "id=\"$id\"" "$f" || { echo "FAIL: $f lacks layer $id"; fails=$((fails + 1)); }
  done
done
grep -q 'id="paper"' "$tmp/r/fig13a.svg" || { echo "FAIL: fig13a lacks the paper's values"; fails=$((fails + 1)); }
xmllint --html --noout "$tmp/r/report.html" 2>/dev/null || { echo "FAIL: report.html does not parse"; fails=$((fails + 1)); }
grep -q "0.4 m/s" "$tmp/r/report.md" || { echo "FAIL: report lacks the paper's 0.4 m/s"; fails=$((fails + 1)); }
echo "report: $fails problems"
[ "$fails" -eq 0 ]
