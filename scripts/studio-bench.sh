#!/usr/bin/env bash
# The studio's interactive rates (issue 14 point 4), under Xvfb in a 1280x720 window: a focus
# parameter (focus.d1) dragged on FZK-Haus and on the 247k-triangle city, and the city orbited.
# Prints the distinct worker frames shown per second while the drag or orbit lasts, and the UI
# thread's frames: the longest, the 99th percentile, the mean and how many took over 20 ms; with
# out/bench.json present (make bench), adds its studio.* keys.
#   scripts/studio-bench.sh [BUILD_DIR]
set -euo pipefail
BUILD_DIR=${1:-build}
STUDIO=$BUILD_DIR/bin/stylefocus-studio
SHARED=${SF_SHARED_DIR:-$(cd "$(dirname "$0")/../.." && pwd)/shared}/assets/models/architecture
[[ -x $STUDIO ]] || { echo "studio-bench: $STUDIO is not built" >&2; exit 1; }
command -v xvfb-run >/dev/null || { echo "studio-bench: skipped: xvfb-run is not installed"; exit 0; }
[[ -d $SHARED ]] || { echo "studio-bench: skipped: $SHARED is absent"; exit 0; }
HAUS=$SHARED/AC14-FZK-Haus_named.obj CITY=$SHARED/0ad_napata_city_247k.obj
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# A drag of focus.d1 over 240 UI frames, back and forth; an orbit of 180 steps.
{
  echo '{"step": "wait_idle"}'
  echo '{"step": "drag_param", "key": "focus.d1", "to": 0.9, "frames": 120}'
  echo '{"step": "drag_param", "key": "focus.d1", "to": 0.2, "frames": 120}'
  echo '{"step": "wait_idle"}'
  echo '{"step": "quit"}'
} > "$work/drag.script"
{
  echo '{"step": "wait_idle"}'
  for _ in $(seq 1 180); do echo '{"step": "orbit", "dx": 4, "dy": 0}'; done
  echo '{"step": "wait_idle"}'
  echo '{"step": "quit"}'
} > "$work/orbit.script"

run() {  # NAME MODEL SCRIPT
  xvfb-run -a -s "-screen 0 1280x720x24" "$STUDIO" "$2" --size 1280x720 --no-restore \
    --session-dir "$work/session-$1" --script "$work/$3" --stats "$work/$1.json" > "$work/$1.log" 2>&1 \
    || { echo "studio-bench: $1 failed:" >&2; cat "$work/$1.log" >&2; exit 1; }
  printf '%-12s %6.1f frames shown/s   UI frame max %5.1f ms, 99%% %5.1f, mean %4.1f, %d of %d over 20 ms   (%d frames shown in %.1f s; worker dropped %d)\n' "$1" \
    "$(jq .interactive_fps "$work/$1.json")" "$(jq .ui_max_frame_ms "$work/$1.json")" \
    "$(jq .ui_p99_frame_ms "$work/$1.json")" "$(jq .ui_mean_frame_ms "$work/$1.json")" \
    "$(jq .ui_frames_over_20_ms "$work/$1.json")" "$(jq .ui_frames "$work/$1.json")" \
    "$(jq .interactive_frames_shown "$work/$1.json")" "$(jq .interactive_seconds "$work/$1.json")" \
    "$(jq .worker_dropped "$work/$1.json")"
}
echo "stylefocus-studio, 1280x720 window, $(nproc) cores:"
run haus_drag "$HAUS" drag.script
run city_drag "$CITY" drag.script
run city_orbit "$CITY" orbit.script

if [[ -f out/bench.json ]]; then
  jq --slurpfile h "$work/haus_drag.json" --slurpfile c "$work/city_drag.json" --slurpfile o "$work/city_orbit.json" \
    '. + {"studio.haus_drag_fps": {"value": $h[0].interactive_fps, "unit": "fps"},
          "studio.city_drag_fps": {"value": $c[0].interactive_fps, "unit": "fps"},
          "studio.city_orbit_fps": {"value": $o[0].interactive_fps, "unit": "fps"},
          "studio.ui_max_frame_ms": {"value": ([$h[0].ui_max_frame_ms, $c[0].ui_max_frame_ms, $o[0].ui_max_frame_ms] | max), "unit": "ms"},
          "studio.ui_p99_frame_ms": {"value": ([$h[0].ui_p99_frame_ms, $c[0].ui_p99_frame_ms, $o[0].ui_p99_frame_ms] | max), "unit": "ms"},
          "studio.ui_frames_over_20_ms": {"value": ($h[0].ui_frames_over_20_ms + $c[0].ui_frames_over_20_ms + $o[0].ui_frames_over_20_ms), "unit": "frames"}}' \
    out/bench.json > "$work/bench.json" && mv "$work/bench.json" out/bench.json
  echo "studio.* written to out/bench.json"
fi
