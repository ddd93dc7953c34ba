#!/usr/bin/env bash
# An OBJ naming a material library that is not there: `info` and `render` succeed with one
# "stylefocus: warning: ... missing.mtl not found; using the palette" line on stderr (and -q
# silences it).
# usage: missing_mtl.sh STYLEFOCUS WORK_DIR
set -u
SF=$1; WORK=$2
rm -rf "$WORK"; mkdir -p "$WORK"
printf 'mtllib missing.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\ng a\nusemtl paint\nf 1 2 3\ng b\nusemtl wood\nf 1 3 4\n' >"$WORK/m.obj"
status=0
check() {  # check NAME ARGS...
  local name=$1; shift
  "$SF" "$@" >"$WORK/$name.out" 2>"$WORK/$name.err"
  local rc=$? warnings; warnings=$(grep -c '^stylefocus: warning: ' "$WORK/$name.err")
  if [ "$rc" -eq 0 ] && [ "$warnings" -eq 1 ] && ! grep -q 'error' "$WORK/$name.err" &&
     grep -q '^stylefocus: warning: .*m\.obj: material library missing\.mtl not found; using the palette$' "$WORK/$name.err"; then
    echo "ok   $name: $(cat "$WORK/$name.err")"
  else
    echo "FAIL $name: exit $rc, stderr: $(head -c 400 "$WORK/$name.err" | tr '\n' '|')"; status=1
  fi
}
check info info "$WORK/m.obj" --brief
check render render "$WORK/m.obj" --backend cpu --size 64x48 -o "$WORK/m.png"
[ -s "$WORK/m.png" ] || { echo "FAIL render: no image"; status=1; }
"$SF" info "$WORK/m.obj" --brief -q >/dev/null 2>"$WORK/quiet.err"
if [ -s "$WORK/quiet.err" ]; then echo "FAIL quiet: $(head -c 300 "$WORK/quiet.err")"; status=1; else echo "ok   quiet"; fi
exit $status
