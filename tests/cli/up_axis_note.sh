#!/usr/bin/env bash
# A Z-up OBJ (a slab with a box on it, z up) stands up without being told: `render` says so in
# one note on stderr, `info` says how and how to override; with --up, or for a model whose
# convention held, there is no note. Usage: up_axis_note.sh STYLEFOCUS OUTDIR
set -u
sf=$1
out=$2
rm -rf "$out" && mkdir -p "$out"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

# Boxes as 8 corners + 6 quads; z is up.
box() {  # x0 y0 z0 x1 y1 z1 base
  local b=$7
  for i in 0 1 2 3 4 5 6 7; do
    echo "v $( ((i & 1)) && echo $4 || echo $1) $( ((i & 2)) && echo $5 || echo $2) $( ((i & 4)) && echo $6 || echo $3)"
  done
  for q in "1 5 7 3" "2 4 8 6" "1 2 6 5" "3 7 8 4" "1 3 4 2" "5 6 8 7"; do
    set -- $q
    echo "f $(($1 + b)) $(($2 + b)) $(($3 + b)) $(($4 + b))"
  done
}
{ box -5 -4 0 5 4 0.2 0; box -3 -2.5 0.2 3 2.5 4.2 8; } > "$out/house_z.obj"

"$sf" render "$out/house_z.obj" -o "$out/a.png" --size 64x48 --backend cpu > /dev/null 2> "$out/a.err" || fail "render failed: $(cat "$out/a.err")"
notes=$(grep -c '^stylefocus: note: .*up axis inferred as +Z.*override with --up y' "$out/a.err")
[ "$notes" = 1 ] || fail "expected one up-axis note, got: $(cat "$out/a.err")"
[ "$(grep -c '^stylefocus: ' "$out/a.err")" = 1 ] || fail "more than the one note: $(cat "$out/a.err")"

"$sf" render "$out/house_z.obj" --up z -o "$out/b.png" --size 64x48 --backend cpu > /dev/null 2> "$out/b.err" || fail "render --up z failed"
! grep -q '^stylefocus: ' "$out/b.err" || fail "--up z still notes: $(cat "$out/b.err")"
cmp -s "$out/a.png" "$out/b.png" || fail "the inferred +Z and --up z draw different frames"

"$sf" render "$out/house_z.obj" -q -o "$out/c.png" --size 64x48 --backend cpu > /dev/null 2> "$out/c.err"
[ ! -s "$out/c.err" ] || fail "-q still notes: $(cat "$out/c.err")"

"$sf" info "$out/house_z.obj" --brief > "$out/info.txt" 2>&1 || fail "info failed"
grep -q '^up axis:     +Z (inferred: .*override with --up y or "up": "y" in the scene file' "$out/info.txt" ||
  fail "info does not say the axis was inferred: $(cat "$out/info.txt")"
grep -q '^units:       metres (inferred, a guess' "$out/info.txt" || fail "info does not guess the units: $(cat "$out/info.txt")"

# A scene file: info describes its model, turned by the scene's "up".
printf '{"format": "stylefocus-scene", "version": 1, "model": "house_z.obj", "up": "z"}\n' > "$out/scene_z.json"
"$sf" info "$out/scene_z.json" --brief > "$out/scene_info.txt" 2>&1 || fail "info of a scene failed: $(cat "$out/scene_info.txt")"
grep -q 'scene_z.json: a scene file; its model:' "$out/scene_info.txt" || fail "info does not say it read a scene: $(cat "$out/scene_info.txt")"
grep -q '^file: .*house_z.obj' "$out/scene_info.txt" || fail "info does not name the scene's model: $(cat "$out/scene_info.txt")"
grep '^up axis:' "$out/scene_info.txt" | grep -q '+Z' || fail "info ignores the scene's up: $(cat "$out/scene_info.txt")"
! grep '^up axis:' "$out/scene_info.txt" | grep -q 'inferred' || fail "the scene's up is said to be inferred: $(cat "$out/scene_info.txt")"

if "$sf" info "$out/house_z.obj" --up w > /dev/null 2> "$out/w.err"; then fail "--up w accepted"; fi
grep -q 'stylefocus: error: .*--up' "$out/w.err" || fail "--up w: no clear error: $(cat "$out/w.err")"

[ $fails = 0 ] && echo "up-axis note: all checks passed"
exit $((fails > 0))
