# SPDX-License-Identifier: MIT
# Shared by the CLI tests that compare sweep folders (sourced; they keep a `fails` counter).
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
# same DIR_A DIR_B: the result files of two sweep folders are byte-identical.
same() {
  for f in runs.csv max_velocity.csv success_rate.csv starts.csv sweep.json sweep-spec.json; do
    cmp -s "$1/$f" "$2/$f" || fail "$2/$f differs from $1/$f"
  done
}
