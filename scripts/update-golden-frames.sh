#!/usr/bin/env bash
# Regenerates tests/data/golden/ from the current build, for a picture change made on purpose
# (say so in the commit). usage: scripts/update-golden-frames.sh [BUILD_DIR]
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
SF=${1:-$ROOT/build}/bin/stylefocus
DATA=$ROOT/tests/data
source "$ROOT/tests/cli/golden_cases.sh"
set -f  # the cases' focus globs are arguments, not file patterns
for c in "${GOLDEN_CASES[@]}"; do
  read -r name args <<<"${c//@DATA@/$DATA}"
  for be in cpu gl; do
    # shellcheck disable=SC2086
    "$SF" render -q --backend "$be" --size 320x180 $args -o "$DATA/golden/${name}_$be.png"
  done
done
echo "regenerated $(ls "$DATA/golden" | wc -l) goldens in tests/data/golden/"
