#!/usr/bin/env bash
# The pictures do not change unless we mean them to: the small scenes of golden_cases.sh rendered
# now, on each backend, against tests/data/golden/ (rendered before the frame moved out of gl/,
# and regenerated on purpose only, by scripts/update-golden-frames.sh). At most one 8-bit step
# per pixel. The GL goldens were drawn by Mesa llvmpipe: on another GL they are skipped (a GPU
# rounds differently), with a message.
# usage: golden_frames.sh STYLEFOCUS SF_IMAGE_DIFF DATA_DIR WORK_DIR
set -uo pipefail
SF=$1 DIFF=$2 DATA=$3 WORK=$4
source "$(dirname "$0")/golden_cases.sh"
set -f  # the cases' focus globs are arguments, not file patterns
rm -rf "$WORK"; mkdir -p "$WORK"
backends=(cpu)
if "$SF" render -q --verbose --backend gl --size 16x16 -o "$WORK/probe.png" 2>"$WORK/probe.txt"; then
  if grep -q llvmpipe "$WORK/probe.txt"; then backends+=(gl)
  else echo "SKIP the GL goldens: they were drawn by llvmpipe, this GL is $(grep -o '(.*)' "$WORK/probe.txt" | head -1)"; fi
else
  echo "SKIP the GL goldens: no GL backend here ($(tail -1 "$WORK/probe.txt"))"
fi
fail=0 n=0
for c in "${GOLDEN_CASES[@]}"; do
  read -r name args <<<"${c//@DATA@/$DATA}"
  for be in "${backends[@]}"; do
    out="$WORK/${name}_$be.png"
    # shellcheck disable=SC2086  # the case's arguments split on spaces
    if ! "$SF" render -q --backend "$be" --size 320x180 $args -o "$out"; then
      echo "FAIL $name ($be): render exited $?"; fail=1; continue
    fi
    printf '%-28s %-3s ' "$name" "$be"
    "$DIFF" "$DATA/golden/${name}_$be.png" "$out" --max 1 || { echo "FAIL $name ($be): more than one 8-bit step from the golden"; fail=1; }
    n=$((n + 1))
  done
done
[ $fail -eq 0 ] && echo "all $n frames within one 8-bit step of their goldens"
exit $fail
