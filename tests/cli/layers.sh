#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The layers of docs/architecture.md include only downwards: a file under include/crawlsim/L/
# or src/L/ includes headers of L and of the layers listed before L, never of those after it.
set -u
src=$1
python3 - "$src" <<'PY'
import os, re, sys
src = sys.argv[1]
layers = ["core", "geometry", "robot", "motion", "theory", "terrain", "gait", "statics", "sim", "io",
          "experiment", "report", "cli"]
rank = {l: i for i, l in enumerate(layers)}
bad = []
for top in ("include/crawlsim", "src"):
    for layer in layers:
        d = os.path.join(src, top, layer)
        if not os.path.isdir(d):
            continue
        for name in sorted(os.listdir(d)):
            text = open(os.path.join(d, name), encoding="utf-8").read()
            for m in re.finditer(r'#include "crawlsim/([a-z_]+)/', text):
                if m.group(1) in rank and rank[m.group(1)] > rank[layer]:
                    bad.append(f"{top}/{layer}/{name} includes crawlsim/{m.group(1)}/")
for b in bad:
    print("FAIL: upward include:", b)
print(f"layers: {len(bad)} upward includes")
sys.exit(1 if bad else 0)
PY
