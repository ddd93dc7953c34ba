#!/usr/bin/env bash
# --layers DIR writes lines.png (RGBA over transparent) and colour.png; --lines-svg writes SVG
# paths; --emphasis-out writes the float map and its PNG; --backend gl and cpu agree.
# Checked on the default scene.
set -u
counts=""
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
n=$(grep -o "<path" "$WORK/lines.svg" | wc -l)
[ "$n" -gt 10 ] || { echo "FAIL: lines.svg has only $n paths"; fail=1; }
grep -q "stroke-width" "$WORK/lines.svg" || { echo "FAIL: no stroke widths in the SVG"; fail=1; }
head -c 2 "$WORK/e.pfm" | grep -q "Pf" || { echo "FAIL: e.pfm is not a grey PFM"; fail=1; }
# --backend: the GL backend and the CPU backend draw the same lines (a few samples may flip where
# paths meet), with 4 samples and with 1 (where GL's item buffer copies the colour pass's depth).
# Skipped for a build without GL.
if "$SF" render -q --size 16x16 --backend gl -o "$WORK/probe.png" 2>/dev/null; then
  for m in 4 1; do
    for r in gl cpu; do
      "$SF" render -q --size 320x180 --msaa $m -o "$WORK/frame_${m}_$r.png" --lines-svg "$WORK/lines_${m}_$r.svg" --backend $r ||
        { echo "FAIL: --backend $r --msaa $m exited $?"; fail=1; }
    done
    ng=$(grep -o "<path" "$WORK/lines_${m}_gl.svg" | wc -l); nc=$(grep -o "<path" "$WORK/lines_${m}_cpu.svg" | wc -l)
    [ "$ng" -gt 10 ] && [ $(( (ng - nc) * (ng - nc) * 400 )) -le $(( ng * ng )) ] ||
      { echo "FAIL: --msaa $m: the GL backend drew $ng paths, the CPU $nc (more than 5 % apart)"; fail=1; }
    counts+=" msaa $m: gl $ng, cpu $nc;"
  done
else
  counts=" no GL backend here;"
fi
[ $fail -eq 0 ] && echo "layers, SVG ($n paths;$counts) and emphasis outputs are complete"
exit $fail
