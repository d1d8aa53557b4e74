#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A small reproduction: report.html/.md and three SVG figures, valid XML with the expected layers.
set -u
bin=$1; fails=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
"$bin" reproduce --out "$tmp/r" --angles 0:270deg:90deg --radii 1:2:1 --speeds 0.1:0.5:0.2 --duration 4 --quiet >/dev/null \
  || { echo "FAIL: reproduce"; exit 1; }
for f in report.html report.md vmax.json provenance.json robot.svg fig13a.svg fig13b.svg fig13c.svg; do
  [ -s "$tmp/r/$f" ] || { echo "FAIL: $f missing"; fails=$((fails + 1)); }
done
for f in "$tmp"/r/*.svg; do
  xmllint --noout "$f" || { echo "FAIL: $f is not valid XML"; fails=$((fails + 1)); }
done
for id in areas body initial-stance com; do
  grep -q "id=\"$id\"" "$tmp/r/robot.svg" || { echo "FAIL: robot.svg lacks layer $id"; fails=$((fails + 1)); }
done
[ ! -e "$tmp/r/success_forward.svg" ] || { echo "FAIL: a one-start report has a success-rate figure"; fails=$((fails + 1)); }
for f in "$tmp"/r/fig13*.svg; do
  for id in gait-wave gait-random gait-periodic vmax legend; do
    grep -q "id=\"$id\"" "$f" || { echo "FAIL: $f lacks layer $id"; fails=$((fails + 1)); }
  done
done
grep -q 'id="paper"' "$tmp/r/fig13a.svg" || { echo "FAIL: fig13a lacks the paper's values"; fails=$((fails + 1)); }
xmllint --html --noout "$tmp/r/report.html" 2>/dev/null || { echo "FAIL: report.html does not parse"; fails=$((fails + 1)); }
for link in robot.svg fig13a.svg fig13b.svg fig13c.svg vmax.json crab/runs.csv turn/max_velocity.csv crab-turn/success_rate.csv; do
  grep -q "href=\"$link\"" "$tmp/r/report.html" || { echo "FAIL: report.html does not link $link"; fails=$((fails + 1)); }
done
grep -q '<img src="fig13a.svg"' "$tmp/r/report.html" || { echo "FAIL: report.html does not show fig13a"; fails=$((fails + 1)); }
grep -q '<code>' "$tmp/r/report.html" || { echo "FAIL: inline code is not rendered as <code>"; fails=$((fails + 1)); }
! grep -q '`' "$tmp/r/report.html" || { echo "FAIL: report.html shows raw backticks"; fails=$((fails + 1)); }
grep -q "## Provenance" "$tmp/r/report.md" && grep -q "crawlsim reproduce --out" "$tmp/r/report.md" ||
  { echo "FAIL: the report lacks its provenance (command line)"; fails=$((fails + 1)); }
# The turn line lists the radii whose 0.1-m/s left turn walked, computed here from success_rate.csv.
expected=$(python3 - "$tmp/r/turn/success_rate.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
def radii(gait):
    rs = sorted((float(r["radius_m"]), r["successes"] == r["samples"]) for r in rows
                if r["gait"] == gait and r["direction"] == "left" and abs(float(r["speed_mps"]) - 0.1) < 1e-9)
    groups, i = [], 0
    while i < len(rs):
        if rs[i][1]:
            j = i
            while j + 1 < len(rs) and rs[j + 1][1]: j += 1
            groups.append("%.2f" % rs[i][0] + ("\u2013%.2f" % rs[j][0] if j > i else "")); i = j
        i += 1
    swept = " of %.2f\u2013%.2f m" % (rs[0][0], rs[-1][0])
    return ("r = " + ", ".join(groups) + " m" if groups else "none") + swept
print("| normal turns walk 0.1 m/s (every start, left turns) | for r > 0.45 m | wave: %s; random: %s |" % (radii("wave"), radii("random")))
PY
)
grep -qxF "$expected" "$tmp/r/report.md" || { echo "FAIL: the report's turn line is not: $expected"; grep "normal turns" "$tmp/r/report.md"; fails=$((fails + 1)); }
grep -q "0.4 m/s" "$tmp/r/report.md" || { echo "FAIL: report lacks the paper's 0.4 m/s"; fails=$((fails + 1)); }
# Re-rendering a report folder whose sweeps changed removes the figures it no longer draws (regular
# files of its own names only): crab-turn removed -> no fig13c.svg; a symlink and other files stay.
cp -r "$tmp/r" "$tmp/r2" && rm -r "$tmp/r2/crab-turn" && echo '<svg/>' > "$tmp/r2/mine.svg" && ln -sf mine.svg "$tmp/r2/success_forward.svg"
"$bin" report "$tmp/r2" >/dev/null || { echo "FAIL: report after removing the crab-turn sweep"; fails=$((fails + 1)); }
[ ! -e "$tmp/r2/fig13c.svg" ] || { echo "FAIL: a stale fig13c.svg is left after the crab-turn sweep was removed"; fails=$((fails + 1)); }
! grep -q "fig13c" "$tmp/r2/report.md" || { echo "FAIL: report.md still shows fig13c"; fails=$((fails + 1)); }
[ -s "$tmp/r2/fig13a.svg" ] && [ -s "$tmp/r2/fig13b.svg" ] && [ -s "$tmp/r2/mine.svg" ] && [ -L "$tmp/r2/success_forward.svg" ] ||
  { echo "FAIL: re-rendering removed a figure it draws, a file it did not write or a symlink"; fails=$((fails + 1)); }
rm -r "$tmp/r2/turn" && "$bin" report "$tmp/r2" >/dev/null && [ ! -e "$tmp/r2/fig13b.svg" ] && [ -s "$tmp/r2/fig13a.svg" ] ||
  { echo "FAIL: a stale fig13b.svg is left after the turn sweep was removed"; fails=$((fails + 1)); }
# a robot that breaks eq. (4)'s assumptions (d > l): no V_max, no percentages, empty V_max cells;
# the output folder's name has a pipe, which must not split the provenance table's command cell
sq="$(dirname "$0")/../../configs/robots/square-diagonal.json"
"$bin" reproduce --robot "$sq" --out "$tmp/s|q" --angles 0:90deg:90deg --radii 1:1:1 --speeds 0.1:0.1:0.1 --duration 1 --quiet \
  >/dev/null || { echo "FAIL: reproduce on square-diagonal.json"; fails=$((fails + 1)); }
grep -q "eqs. (2)+(4) | — | does not apply to this robot" "$tmp/s|q/report.md" || { echo "FAIL: the report prints a V_max for square-diagonal"; fails=$((fails + 1)); }
! grep -q "inf %\|% of V_max" "$tmp/s|q/report.md" || { echo "FAIL: the report gives percentages of a V_max that does not apply"; fails=$((fails + 1)); }
vcol=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "vmax_eq4_mps") print i }' "$tmp/s|q/crab/max_velocity.csv")
[ -n "$vcol" ] && [ -z "$(awk -F, -v c="$vcol" 'NR > 1 { printf "%s", $c }' "$tmp/s|q/crab/max_velocity.csv")" ] \
  || { echo "FAIL: max_velocity.csv gives vmax_eq4_mps for square-diagonal"; fails=$((fails + 1)); }
grep -q "<td><code>crawlsim reproduce --robot [^<]* --out $tmp/s|q --angles" "$tmp/s|q/report.html" \
  || { echo "FAIL: a pipe in the command line splits the provenance table"; fails=$((fails + 1)); }
echo "report: $fails problems"
[ "$fails" -eq 0 ]
