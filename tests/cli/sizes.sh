#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Files of at most 400 lines in src/ and include/, functions of at most 80 lines in src/
# (a function: from a line at column 0 that opens a body to the `}` at column 0 that closes it).
set -u
src=$1
python3 - "$src" <<'PY'
import os, re, sys
root = sys.argv[1]
max_file, max_fn = 400, 80
bad = []
for top in ("src", "include"):
    for d, _, files in os.walk(os.path.join(root, top)):
        for f in sorted(files):
            if not f.endswith((".cpp", ".hpp", ".in")):
                continue
            p = os.path.join(d, f)
            lines = open(p, encoding="utf-8").read().split("\n")
            rel = os.path.relpath(p, root)
            if len(lines) - 1 > max_file:
                bad.append(f"{rel}: {len(lines) - 1} lines")
            if top != "src":
                continue
            depth, start, head = 0, None, None
            for i, line in enumerate(lines):
                code = re.sub(r'"(\\.|[^"\\])*"|\'(\\.|[^\'\\])\'', '""', line.split("//")[0])
                if line[:1].isalpha() or line.startswith("~"):
                    head = i if depth == 0 and start is None else head
                for ch in code:
                    if ch == "{":
                        if depth == 0 and start is None and head is not None and \
                                not re.match(r"(namespace|struct|class|enum|union|extern|template|typedef|using)\b", lines[head]) \
                                and "=" not in lines[head].split("(")[0]:
                            start = head
                        if not (depth == 0 and start is None):
                            depth += 1
                    elif ch == "}" and depth > 0:
                        depth -= 1
                        if depth == 0 and start is not None:
                            if i - start + 1 > max_fn:
                                bad.append(f"{rel}:{start + 1}: function of {i - start + 1} lines: {lines[start][:60]}")
                            start = None
for b in bad:
    print("FAIL:", b)
print(f"sizes: {len(bad)} files or functions over the limits")
sys.exit(1 if bad else 0)
PY
