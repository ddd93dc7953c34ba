#!/usr/bin/env bash
# Renders the same frames with two stylefocus binaries, on each backend, and prints how far apart
# they are per image (largest difference in 8-bit steps, mean, pixels more than one step off):
# the check that a refactoring changed nothing in the pictures, on the big scenes of ../shared
# (the small ones are a test: cli.FramesMatchTheirGoldens).
# usage: scripts/compare-frames.sh OLD_STYLEFOCUS NEW_STYLEFOCUS [WORK_DIR]
#   (an older binary with --colour-raster/--line-raster instead of --backend works too)
set -uo pipefail
A=$1 B=$2 WORK=${3:-out/compare-frames}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
DIFF=${SF_IMAGE_DIFF:-$ROOT/build/bin/sf_image_diff}
S=$ROOT/../shared/assets/models/architecture
set -f
backendArgs() {  # BINARY BACKEND
  if "$1" render --help 2>/dev/null | grep -q -- --backend; then echo "--backend $2"; else echo "--colour-raster $2 --line-raster $2"; fi
}
CASES=(
  "default"
  "default_msaa1 --msaa 1"
  "default_blueprint --style blueprint --focus 2d:0.3,0.5"
  "default_plane --focus plane:0,2,0"
  "default_segment --focus segment:*Window*=1,*=0"
)
if [ -d "$S" ]; then
  CASES+=("city $S/0ad_napata_city_247k.obj --focus 2d:0.3,0.5 --msaa 1"
          "city_msaa4 $S/0ad_napata_city_247k.obj --focus 2d:0.6,0.4"
          "fallingwater $S/dpix_fallingwater.dae --set line_overshoot.at_hi=6 --msaa 1"
          "fallingwater_blueprint $S/dpix_fallingwater.dae --style blueprint")
else
  echo "note: ../shared/assets absent: the city and Fallingwater are left out"
fi
mkdir -p "$WORK/a" "$WORK/b"
worst=0
for c in "${CASES[@]}"; do
  read -r name args <<<"$c"
  for be in cpu gl; do
    # shellcheck disable=SC2086
    "$A" render -q $(backendArgs "$A" $be) $args -o "$WORK/a/${name}_$be.png" || { echo "$name $be: $A failed"; continue; }
    # shellcheck disable=SC2086
    "$B" render -q $(backendArgs "$B" $be) $args -o "$WORK/b/${name}_$be.png" || { echo "$name $be: $B failed"; continue; }
    printf '%-24s %-3s ' "$name" "$be"
    "$DIFF" "$WORK/a/${name}_$be.png" "$WORK/b/${name}_$be.png" --max 1 || worst=1
  done
done
[ $worst -eq 0 ] && echo "every frame within one 8-bit step" || echo "some frames differ by more than one 8-bit step"
exit $worst
