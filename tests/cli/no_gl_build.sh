#!/usr/bin/env bash
# The build without GL (SF_WITH_GL=OFF) renders and composes on the CPU backend, links no EGL or
# epoxy, and draws the default scene byte for byte as the full build's CPU backend does.
# usage: no_gl_build.sh FULL_STYLEFOCUS NOGL_BUILD_DIR WORK_DIR
set -uo pipefail
FULL=$1 NOGL_DIR=$2 WORK=$3
if [ -z "$NOGL_DIR" ]; then
  echo "SKIP: no build without GL configured (make test builds one in build-nogl/; or cmake -DSF_NOGL_BUILD_DIR=...)"
  exit 77
fi
NOGL=$NOGL_DIR/bin/stylefocus
[ -x "$NOGL" ] || { echo "FAIL: $NOGL is missing (make build-nogl)"; exit 1; }
rm -rf "$WORK"; mkdir -p "$WORK"
fail=0
if ldd "$NOGL" | grep -E 'libEGL|libepoxy'; then echo "FAIL: the build without GL links EGL or epoxy"; fail=1; fi
"$NOGL" render -q -o "$WORK/nogl.png" || { echo "FAIL: the build without GL could not render the default scene"; exit 1; }
"$FULL" render -q --backend cpu -o "$WORK/full_cpu.png" || { echo "FAIL: the full build's CPU backend failed"; exit 1; }
if cmp -s "$WORK/nogl.png" "$WORK/full_cpu.png"; then echo "the default scene: byte for byte the full build's CPU image"
else echo "FAIL: the build without GL draws the default scene differently from the full build's CPU backend"; fail=1; fi
"$NOGL" compose "$WORK/nogl.png" -o "$WORK/composed.png" --importance radial:0.5,0.5,0.9,0.9 -q ||
  { echo "FAIL: compose in the build without GL"; fail=1; }
out=$("$NOGL" render -q --backend gl -o "$WORK/gl.png" 2>&1); rc=$?
[ $rc -ne 0 ] && [[ "$out" == *"no GL"* ]] && [ ! -e "$WORK/gl.png" ] ||
  { echo "FAIL: --backend gl in the build without GL should be one clear error (got $rc: $out)"; fail=1; }
exit $fail
