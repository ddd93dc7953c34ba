#!/usr/bin/env bash
# --lines-svg draws what the lines layer draws (issue 11): rsvg-convert of the SVG against
# layers/lines.png differs by a mean of at most 3 levels of alpha; one <path> per stroked run the
# renderer reports (more only where a run's width or opacity changes, in a <g> of its own: at most
# 4 a run on average — the house's lines are whole runs, many crossing the emphasis from the focus
# to the far side, where opacity falls 0.3 -> 1 in 0.04 steps), and no piece of a split run shorter than 6 px (about half the runs of a frame are
# themselves shorter: those stay one path each, so "90 % of all paths longer than 6 px" cannot
# hold; see docs/lines.md). Checked on the default scene at 1280x720; skipped without
# rsvg-convert (Debian librsvg2-bin, which scripts/install-deps.sh installs).
set -u
SF=$1; DIFF=$2; WORK=$3
command -v rsvg-convert >/dev/null ||
  { echo "SKIP: rsvg-convert not found (install librsvg2-bin: scripts/install-deps.sh)"; exit 77; }
rm -rf "$WORK"; mkdir -p "$WORK"
W=1280; H=720
"$SF" render --size ${W}x$H -o "$WORK/frame.png" --layers "$WORK/layers" --lines-svg "$WORK/lines.svg" \
  2> "$WORK/log" >/dev/null || { echo "FAIL: render exited $?"; cat "$WORK/log"; exit 1; }
fail=0
strokes=$(grep -oE '[0-9]+ strokes\)' "$WORK/log" | grep -oE '^[0-9]+')
read -r runs paths < <(sed -nE 's/^lines SVG: ([0-9]+) runs in ([0-9]+) paths.*/\1 \2/p' "$WORK/log")
[ -n "${strokes:-}" ] && [ -n "${runs:-}" ] || { echo "FAIL: no stroke or SVG counts in the log:"; cat "$WORK/log"; exit 1; }
# In the file: a run is a <path> of its own kind group, or a <g> (with or without an opacity)
# holding its pieces, each indented by one space.
n_path=$(grep -c '<path ' "$WORK/lines.svg")
n_runs=$(( $(grep -c '^<path ' "$WORK/lines.svg") + $(grep -cE '^<g( opacity="[0-9.]+")?>$' "$WORK/lines.svg") ))
n_groups=$(grep -oE '^<g id="[a-z]+"' "$WORK/lines.svg" | sed 's/.*id="//; s/"//' | tr '\n' ' ')
[ "$runs" = "$strokes" ] || { echo "FAIL: the SVG has $runs runs, the renderer stroked $strokes"; fail=1; }
[ "$n_runs" = "$runs" ] && [ "$n_path" = "$paths" ] ||
  { echo "FAIL: the file holds $n_runs runs in $n_path paths, the writer said $runs in $paths"; fail=1; }
[ "$runs" -gt 50 ] || { echo "FAIL: only $runs runs"; fail=1; }
[ $(( paths )) -le $(( runs * 4 )) ] || { echo "FAIL: $paths paths for $runs runs: more than 4 a run"; fail=1; }
grep -q '<polyline' "$WORK/lines.svg" && { echo "FAIL: polylines left"; fail=1; }
# Path lengths from the d attributes ("M x y L x y x y ..."); pieces are the indented paths.
lengths() { sed -nE "s/$1"'<path .* d="M([^"]*)".*/\1/p' "$WORK/lines.svg" | tr 'L' ' ' | awk '
  { len = 0; for (i = 3; i + 1 <= NF; i += 2) len += sqrt(($i - $(i-2))^2 + ($(i+1) - $(i-1))^2)
    n++; sum += len; if (len > 6) long++; if (len < 5.95) short++ }
  END { printf "%d %d %d %.1f\n", long, short, n, n ? sum / n : 0 }'; }
read -r long _ total mean_len < <(lengths '^ ?')
read -r _ short_pieces pieces _ < <(lengths '^ ')
# With visible lines drawn whole, 9 in 10 paths are longer than 6 px (the issue's measure; before
# the continuous visibility, about half the runs themselves were shorter).
[ $(( long * 10 )) -ge $(( total * 9 )) ] || { echo "FAIL: only $long of $total paths are longer than 6 px"; fail=1; }
[ "$short_pieces" -eq 0 ] || { echo "FAIL: $short_pieces of $pieces pieces of split runs are shorter than 6 px"; fail=1; }
# The look: librsvg's rendering against the lines layer, alpha only.
rsvg-convert -w $W -h $H -o "$WORK/svg.png" "$WORK/lines.svg" || { echo "FAIL: rsvg-convert exited $?"; exit 1; }
d=$("$DIFF" "$WORK/layers/lines.png" "$WORK/svg.png" --alpha --max 255 --max-mean 3) ||
  { echo "FAIL: rsvg-convert of the SVG against lines.png, alpha: $d (want mean <= 3)"; fail=1; }
[ $fail -eq 0 ] && echo "lines SVG: groups $n_groups; $runs runs in $paths paths ($((paths - runs)) split), $long of $total longer than 6 px (none of the $pieces pieces of split runs shorter), mean length $mean_len px, $(stat -c %s "$WORK/lines.svg") bytes; alpha against lines.png: $d"
exit $fail
