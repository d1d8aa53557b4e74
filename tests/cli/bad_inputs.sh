#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The bad-input corpus tests/data/bad/ (README there): every file is refused with exit code 2
# within 60 s, the expected fragment (file, line or JSON pointer, problem) on stderr, and
# nothing written — neither an output folder nor a drawing or report in the folder read.
set -u
bin=$(realpath "$1"); dir=$2; fails=0; count=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
"$bin" simulate --speed 0.3 --duration 2 --out "$tmp/run" -q || { echo "FAIL: cannot make a run folder"; exit 1; }
"$bin" sweep --motion crab --angles 0 --speeds 0.1 --duration 0.5 --gait wave --jobs 1 -q --out "$tmp/sweep" \
  || { echo "FAIL: cannot make a sweep folder"; exit 1; }
listing() { (cd "$1" && find . -type f | sort); }
check() {  # check FILE EXPECT_FILE WORKDIR COMMAND...: exit 2, fragment, nothing new in WORKDIR or OUT
  local f=$1 expect work=$3; expect=$(cat "$2"); shift 3
  count=$((count + 1))
  local before; before=$(listing "$work")
  local err rc
  err=$(timeout 60 "$@" 2>&1 >/dev/null); rc=$?
  if [ "$rc" -ne 2 ]; then echo "FAIL $f: exit $rc, expected 2 ($err)"; fails=$((fails + 1)); fi
  case "$err" in *"$expect"*) ;; *) echo "FAIL $f: message '$err' lacks '$expect'"; fails=$((fails + 1));; esac
  if [ -e "$tmp/out" ]; then echo "FAIL $f: wrote $tmp/out"; fails=$((fails + 1)); rm -rf "$tmp/out"; fi
  if [ "$(listing "$work")" != "$before" ]; then echo "FAIL $f: changed the files of $work"; fails=$((fails + 1)); fi
}
for f in "$dir"/*.json; do
  check "$f" "${f%.json}.expect" "$tmp/run" "$bin" simulate --robot "$f" --out "$tmp/out" --quiet
done
for f in "$dir"/motion/*.json; do
  check "$f" "${f%.json}.expect" "$tmp/run" "$bin" simulate --motion "$f" --out "$tmp/out" --quiet
done
for f in "$dir"/gait/*.json; do
  check "$f" "${f%.json}.expect" "$tmp/run" "$bin" simulate --gait "$f" --out "$tmp/out" --quiet
done
for f in "$dir"/terrain/*.json; do
  check "$f" "${f%.json}.expect" "$tmp/run" "$bin" simulate --terrain "$f" --out "$tmp/out" --quiet
done
for f in "$dir"/commands/*.json "$dir"/commands/*.csv; do
  check "$f" "${f%.*}.expect" "$tmp/run" "$bin" commands --check "$f"
done
for f in "$dir"/envelope/*.json; do
  check "$f" "${f%.json}.expect" "$tmp/run" "$bin" simulate --motion "$dir/../../../configs/motions/mission.json" --envelope "$f" --out "$tmp/out" --quiet
done
for f in "$dir"/events/*.jsonl; do
  rm -rf "$tmp/case"; cp -r "$tmp/run" "$tmp/case"; cp "$f" "$tmp/case/events.jsonl"
  check "$f" "${f%.jsonl}.expect" "$tmp/case" "$bin" explain --run "$tmp/case" --time 3600 --out "$tmp/out"
  check "$f (draw)" "${f%.jsonl}.expect" "$tmp/case" "$bin" draw "$tmp/case"
done
for f in "$dir"/timeline/*.csv; do
  rm -rf "$tmp/case"; cp -r "$tmp/run" "$tmp/case"; cp "$f" "$tmp/case/timeline.csv"
  check "$f" "${f%.csv}.expect" "$tmp/case" "$bin" draw "$tmp/case"
done
for f in "$dir"/max_velocity/*.csv; do
  rm -rf "$tmp/case"; mkdir -p "$tmp/case/crab"; cp "$f" "$tmp/case/crab/max_velocity.csv"
  check "$f" "${f%.csv}.expect" "$tmp/case" "$bin" report "$tmp/case"
done
for f in "$dir"/success_rate/*.csv; do
  rm -rf "$tmp/case"; mkdir -p "$tmp/case/crab"; cp "$f" "$tmp/case/crab/success_rate.csv"
  cp "$dir/../fuzz-seeds/max_velocity-starts.csv" "$tmp/case/crab/max_velocity.csv"
  check "$f" "${f%.csv}.expect" "$tmp/case" "$bin" report "$tmp/case"
done
for f in "$dir"/sweep-spec/*.json; do
  rm -rf "$tmp/case"; cp -r "$tmp/sweep" "$tmp/case"; cp "$f" "$tmp/case/sweep-spec.json"
  check "$f" "${f%.json}.expect" "$tmp/case" "$bin" merge "$tmp/case" --out "$tmp/out"
  check "$f (resume)" "${f%.json}.expect" "$tmp/case" "$bin" sweep --resume --out "$tmp/case" --quiet
done
echo "$count bad inputs checked, $fails problems"
[ "$fails" -eq 0 ] && [ "$count" -ge 60 ]
