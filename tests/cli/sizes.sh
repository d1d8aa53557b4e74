#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Files of at most 400 lines in src/ and include/, functions of at most 80 lines in src/: a
# function is a brace block opened at namespace scope by a declaration that starts at column 0
# (attributes, templates and operators included); class bodies are scanned for member
# functions. A planted file first proves the check finds what it must.
set -u
src=$1
python3 - "$src" <<'PY'
import os, re, sys, tempfile
MAX_FILE, MAX_FN = 400, 80
SCOPES = re.compile(r"\s*(namespace|struct|class|enum|union|extern)\b")

def strip(line):
    line = re.sub(r'"(\\.|[^"\\])*"', '""', line)
    line = re.sub(r"'(\\.|[^'\\])'", "''", line)
    return line.split("//")[0]

def long_functions(lines):
    out, stack, head = [], [], None   # stack entries: ("scope"|"fn"|"block", start line)
    in_comment = False
    for i, raw in enumerate(lines):
        line = raw
        if in_comment:
            if "*/" not in line: continue
            line, in_comment = line.split("*/", 1)[1], False
        if "/*" in line and "*/" not in line.split("/*", 1)[1]:
            line, in_comment = line.split("/*", 1)[0], True
        code = strip(line)
        depth_fn = any(k == "fn" for k, _ in stack)
        if not depth_fn and code.strip() and (raw[:1].isalpha() or raw[:1] in "[~_" or raw.startswith("  ")):
            if head is None or code.rstrip().endswith((";", "}")) is False and head is None:
                head = i
        for ch in code:
            if ch == "{":
                if any(k == "fn" for k, _ in stack):
                    stack.append(("block", i))
                else:
                    start = head if head is not None else i
                    text = " ".join(strip(l) for l in lines[start:i + 1])
                    is_scope = SCOPES.match(text) is not None or (re.search(r"=\s*\{?$", text.split("{")[0]) and "operator" not in text)
                    stack.append(("scope" if is_scope or "(" not in text else "fn", start))
                head = None
            elif ch == "}" and stack:
                kind, start = stack.pop()
                if kind == "fn" and i - start + 1 > MAX_FN:
                    out.append((start + 1, i - start + 1, lines[start].strip()[:60]))
                head = None
            elif ch == ";" and not any(k == "fn" for k, _ in stack):
                head = None
    return out

def check(root):
    bad = []
    for top in ("src", "include"):
        for d, _, files in os.walk(os.path.join(root, top)):
            for f in sorted(files):
                if not f.endswith((".cpp", ".hpp", ".in")):
                    continue
                p = os.path.join(d, f)
                lines = open(p, encoding="utf-8").read().split("\n")
                rel = os.path.relpath(p, root)
                if len(lines) - 1 > MAX_FILE:
                    bad.append(f"{rel}: {len(lines) - 1} lines")
                if top == "src":
                    for line, n, text in long_functions(lines):
                        bad.append(f"{rel}:{line}: function of {n} lines: {text}")
    return bad

body = "\n".join("  x += %d;" % k for k in range(85))
planted = f"""namespace crawlsim {{
namespace {{
[[nodiscard]] int f(int a,
                    int b) {{
  int x = 0;
{body}
  return x;
}}
}}  // namespace
bool Foo::operator==(const Foo& o) const {{
{body}
  return true;
}}
struct Bar {{
  int g() {{
{body}
    return 0;
  }}
}};
int short_one() {{ return 1; }}
}}  // namespace crawlsim
"""
with tempfile.TemporaryDirectory() as tmp:
    os.makedirs(os.path.join(tmp, "src"))
    open(os.path.join(tmp, "src", "planted.cpp"), "w").write(planted)
    found = check(tmp)
    if len(found) != 3:
        print("FAIL: the check found", len(found), "of the 3 planted long functions:", found)
        sys.exit(1)
bad = check(sys.argv[1])
for b in bad:
    print("FAIL:", b)
print(f"sizes: {len(bad)} files or functions over the limits (the planted 3 were found)")
sys.exit(1 if bad else 0)
PY
