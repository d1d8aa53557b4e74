#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# For every tests/data/bad/NAME.json: exit code 2, the expected fragment on stderr, nothing written.
set -u
bin=$1; dir=$2; fails=0; count=0
for f in "$dir"/*.json; do
  count=$((count + 1))
  out=$(mktemp -d)
  err=$("$bin" simulate --robot "$f" --out "$out/run" --quiet 2>&1 >/dev/null); rc=$?
  expect=$(cat "${f%.json}.expect")
  if [ "$rc" -ne 2 ]; then echo "FAIL $f: exit $rc, expected 2"; fails=$((fails + 1)); fi
  case "$err" in *"$expect"*) ;; *) echo "FAIL $f: message '$err' lacks '$expect'"; fails=$((fails + 1));; esac
  if [ -n "$(ls -A "$out")" ]; then echo "FAIL $f: wrote $(ls -A "$out")"; fails=$((fails + 1)); fi
  rm -rf "$out"
done
echo "$count bad inputs checked, $fails problems"
[ "$fails" -eq 0 ] && [ "$count" -ge 15 ]
