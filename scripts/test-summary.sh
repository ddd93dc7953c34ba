#!/usr/bin/env bash
# After `make test`: which tests were skipped, and why (ctest itself only says "***Skipped").
# Reads the log of the last ctest run.   usage: scripts/test-summary.sh BUILD_DIR
log=${1:?usage: test-summary.sh BUILD_DIR}/Testing/Temporary/LastTest.log
[ -f "$log" ] || exit 0
awk '
  function flush() {
    if (name != "" && skipped) { n++; lines[n] = "  " name ": " (reason != "" ? reason : "(no reason given)") }
    name = ""; skipped = 0; reason = ""; grab = 0
  }
  /^[0-9]+\/[0-9]+ Test: / { flush(); name = $0; sub(/^[0-9]+\/[0-9]+ Test: /, "", name); sub(/ +#.*/, "", name); next }
  grab { r = $0; gsub(/^[ \t]+|[ \t]+$/, "", r); if (r != "") { reason = r; grab = 0 } }
  /: Skipped$/ { grab = 1 }
  /^\[  SKIPPED \] [^0-9]/ { skipped = 1 }
  /skipped: / && reason == "" { reason = $0; sub(/.*skipped: /, "", reason); skipped = 1 }
  /^Test Skipped|^Test Not Run/ { skipped = 1 }
  END {
    flush()
    if (n > 0) { printf "%d tests skipped:\n", n; for (i = 1; i <= n; i++) print lines[i] }
  }' "$log"
