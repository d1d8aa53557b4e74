#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The layers of docs/architecture.md include only downwards: a file under include/crawlsim/L/
# or src/L/ (subfolders too) includes headers of L and of the layers listed before L, never of
# those after it; a folder that is no layer fails. A planted tree first proves the check bites.
set -u
src=$1
python3 - "$src" <<'PY'
import os, re, sys, tempfile
layers = ["core", "geometry", "robot", "motion", "theory", "terrain", "gait", "statics", "sim", "io",
          "experiment", "report", "cli"]
rank = {l: i for i, l in enumerate(layers)}
INCLUDE = re.compile(r'#\s*include\s*[<"](?:\.\./)*(?:crawlsim/)?([a-z_]+)/')

def check(root):
    bad = []
    for top in ("include/crawlsim", "src"):
        base = os.path.join(root, top)
        if not os.path.isdir(base):
            continue
        for layer in sorted(os.listdir(base)):
            d = os.path.join(base, layer)
            if not os.path.isdir(d):
                continue
            if layer not in rank:
                bad.append(f"{top}/{layer}/ is no layer of docs/architecture.md")
                continue
            for sub, _, files in os.walk(d):
                for name in sorted(files):
                    text = open(os.path.join(sub, name), encoding="utf-8").read()
                    for m in INCLUDE.finditer(text):
                        if m.group(1) in rank and rank[m.group(1)] > rank[layer]:
                            bad.append(f"{os.path.relpath(os.path.join(sub, name), root)} includes {m.group(1)}/")
    return bad

with tempfile.TemporaryDirectory() as tmp:
    for rel, text in (("src/core/a.cpp", '#include "crawlsim/sim/simulator.hpp"\n'),
                      ("src/gait/deep/b.cpp", '#include <crawlsim/report/report.hpp>\n'),
                      ("src/physicsx/c.cpp", '\n'),
                      ("src/report/ok.cpp", '#include "crawlsim/core/angle.hpp"\n')):
        os.makedirs(os.path.dirname(os.path.join(tmp, rel)), exist_ok=True)
        open(os.path.join(tmp, rel), "w").write(text)
    planted = check(tmp)
    if len(planted) != 3:
        print("FAIL: the check found", len(planted), "of 3 planted violations:", planted)
        sys.exit(1)
bad = check(sys.argv[1])
for b in bad:
    print("FAIL: upward include:", b)
print(f"layers: {len(bad)} upward includes (the planted 3 were found)")
sys.exit(1 if bad else 0)
PY
