# SPDX-License-Identifier: MIT
# Shared by the CLI tests that compare sweep folders (sourced; they keep a `fails` counter).
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
# same DIR_A DIR_B: the result files of two sweep folders are byte-identical.
same() {
  for f in runs.csv max_velocity.csv success_rate.csv starts.csv sweep.json sweep-spec.json; do
    cmp -s "$1/$f" "$2/$f" || fail "$2/$f differs from $1/$f"
  done
}
# leftover_temporaries DIR: the temporaries crawlsim's atomic writes leave when interrupted,
# named .crawlsim-<pid>-<n>.tmp (src/io/atomic_file.cpp), found under DIR (printed, one a line).
leftover_temporaries() { find "$1" -name '.crawlsim-*.tmp'; }
# check_no_temporaries DIR: fails when DIR holds a leftover temporary, after proving on a
# planted one in a scratch folder that leftover_temporaries would see it.
check_no_temporaries() {
  local probe
  probe=$(mktemp -d)
  : > "$probe/.crawlsim-12345-0.tmp"
  [ -n "$(leftover_temporaries "$probe")" ] || fail "leftover_temporaries misses a planted .crawlsim-12345-0.tmp"
  rm -rf "$probe"
  [ -z "$(leftover_temporaries "$1")" ] || fail "temporary files left in $1: $(leftover_temporaries "$1" | tr '\n' ' ')"
}
