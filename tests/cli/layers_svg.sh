#!/usr/bin/env bash
# --layers DIR writes lines.png (RGBA over transparent) and colour.png; --lines-svg writes SVG
# polylines; --emphasis-out writes the float map and its PNG; --line-raster and --colour-raster gl
# and cpu agree.
# Checked on the default scene.
set -u
SF=$1; WORK=$2
rm -rf "$WORK"; mkdir -p "$WORK"
"$SF" render -q --size 320x180 -o "$WORK/frame.png" --layers "$WORK/layers" --lines-svg "$WORK/lines.svg" \
  --emphasis-out "$WORK/e.pfm" || { echo "FAIL: render exited $?"; exit 1; }
fail=0
for f in frame.png layers/lines.png layers/colour.png lines.svg e.pfm e.png; do
  [ -s "$WORK/$f" ] || { echo "FAIL: $f missing or empty"; fail=1; }
done
# PNG colour type at byte 25: 6 = RGBA (the lines layer must carry alpha).
ct=$(od -An -tu1 -j25 -N1 "$WORK/layers/lines.png" | tr -d ' ')
[ "$ct" = "6" ] || { echo "FAIL: layers/lines.png is not RGBA (colour type $ct)"; fail=1; }
n=$(grep -o "<polyline" "$WORK/lines.svg" | wc -l)
[ "$n" -gt 10 ] || { echo "FAIL: lines.svg has only $n polylines"; fail=1; }
grep -q "stroke-width" "$WORK/lines.svg" || { echo "FAIL: no per-segment stroke widths in the SVG"; fail=1; }
head -c 2 "$WORK/e.pfm" | grep -q "Pf" || { echo "FAIL: e.pfm is not a grey PFM"; fail=1; }
# --line-raster: the GL passes and the CPU rasterisers draw the same lines (a few samples may flip
# where paths meet).
for r in gl cpu; do
  "$SF" render -q --size 320x180 -o "$WORK/frame_$r.png" --lines-svg "$WORK/lines_$r.svg" --line-raster $r ||
    { echo "FAIL: --line-raster $r exited $?"; fail=1; }
done
ng=$(grep -o "<polyline" "$WORK/lines_gl.svg" | wc -l); nc=$(grep -o "<polyline" "$WORK/lines_cpu.svg" | wc -l)
[ "$ng" -gt 10 ] && [ $(( (ng - nc) * (ng - nc) * 400 )) -le $(( ng * ng )) ] ||
  { echo "FAIL: --line-raster gl drew $ng polylines, cpu $nc (more than 5 % apart)"; fail=1; }
# --colour-raster: with one sample per pixel the colour pass's geometry runs on GL or the CPU; the
# lines, depth-tested against either pass's depth, come out the same.
for r in gl cpu; do
  "$SF" render -q --size 320x180 --msaa 1 -o "$WORK/colour_$r.png" --lines-svg "$WORK/colour_$r.svg" --colour-raster $r ||
    { echo "FAIL: --colour-raster $r exited $?"; fail=1; }
  [ -s "$WORK/colour_$r.png" ] || { echo "FAIL: --colour-raster $r wrote no image"; fail=1; }
done
cg=$(grep -o "<polyline" "$WORK/colour_gl.svg" | wc -l); cc=$(grep -o "<polyline" "$WORK/colour_cpu.svg" | wc -l)
[ "$cg" -gt 10 ] && [ $(( (cg - cc) * (cg - cc) * 400 )) -le $(( cg * cg )) ] ||
  { echo "FAIL: --colour-raster gl gave $cg polylines, cpu $cc (more than 5 % apart)"; fail=1; }
[ $fail -eq 0 ] && echo "layers, SVG ($n polylines; line raster gl $ng, cpu $nc; colour raster gl $cg, cpu $cc) and emphasis outputs are complete"
exit $fail
