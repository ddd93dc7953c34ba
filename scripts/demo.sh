#!/usr/bin/env bash
# make demo: renders the embedded default scene (the KIT FZK-Haus, focus on the front door)
# into out/, plus the same shot with the focus moved, and its emphasis map.
set -euo pipefail
BUILD_DIR=${1:-build}
SF="$BUILD_DIR/bin/stylefocus"
mkdir -p out
"$SF" render -o out/default.png --emphasis-out out/default_emphasis.pfm
"$SF" render -o out/default_focus_roof_window.png --focus 2d:0.68,0.42 --style muted
"$SF" render -o out/default_uniform.png --style uniform
echo
echo "demo: wrote the renders above to $(pwd)/out/ (open out/default.png first)"
