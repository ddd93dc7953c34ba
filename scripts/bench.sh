#!/usr/bin/env bash
# make bench: runs every benchmark, prints the table, writes out/bench.json.
set -euo pipefail
BUILD_DIR=${1:-build}
mkdir -p out
rm -f out/bench.json
"$BUILD_DIR/bin/sf_bench" --json out/bench.json
# The studio under Xvfb (issue 14): its studio.* keys join out/bench.json.
if [[ -x $BUILD_DIR/bin/stylefocus-studio ]]; then bash "$(dirname "$0")/studio-bench.sh" "$BUILD_DIR"; fi
