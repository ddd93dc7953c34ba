#!/usr/bin/env bash
# Bad input gets one clear line on stderr, a non-zero exit, and leaves no output file behind.
# usage: bad_input.sh STYLEFOCUS DATA_DIR WORK_DIR
set -u
SF=$1; DATA=$2; WORK=$3
rm -rf "$WORK"; mkdir -p "$WORK"
pass=0; fail=0
check() {  # check NAME EXPECTED_SUBSTRING -- ARGS...
  local name=$1 expect=$2; shift 3
  local out="$WORK/$name.png"
  "$SF" render "$@" -o "$out" 2>"$WORK/$name.err" >/dev/null
  local rc=$?
  local lines; lines=$(wc -l <"$WORK/$name.err")
  local problems=""
  [ "$rc" -ne 0 ] || problems+=" exit code 0;"
  [ "$lines" -eq 1 ] || problems+=" stderr has $lines lines;"
  grep -q -- "$expect" "$WORK/$name.err" || problems+=" message lacks '$expect';"
  grep -q "^stylefocus: error: " "$WORK/$name.err" || problems+=" no 'stylefocus: error:' prefix;"
  [ ! -e "$out" ] || problems+=" left $out behind;"
  [ -z "$(ls -A "$WORK" | grep -v '\.err$')" ] || problems+=" left files: $(ls -A "$WORK" | grep -v '\.err$' | tr '\n' ' ');"
  if [ -z "$problems" ]; then pass=$((pass+1)); echo "ok   $name: $(cat "$WORK/$name.err")";
  else fail=$((fail+1)); echo "FAIL $name:$problems stderr: $(cat "$WORK/$name.err")"; fi
}
check missing_file      "no such file"          -- "$DATA/does_not_exist.obj"
check missing_vertex    "missing_vertex.obj"    -- "$DATA/bad/missing_vertex.obj"
check truncated_gltf    "cut short"        -- "$DATA/bad/truncated.gltf"
check no_geometry       "no geometry"           -- "$DATA/bad/no_geometry.obj"
check style_unknown_key "blur.at_lo"            -- "$DATA/two_triangles.obj" --style "$DATA/bad/style_unknown_key.json"
check style_out_of_range "out of range"         -- "$DATA/two_triangles.obj" --style "$DATA/bad/style_out_of_range.json"
check set_unknown_key   "did you mean"          -- "$DATA/two_triangles.obj" --set blur.at_loo=3
check unknown_component "tri_zz"                -- "$DATA/two_triangles.obj" --focus "segment:tri_zz=1"
check size_zero         "at least 1"            -- "$DATA/two_triangles.obj" --size 0x0
check bad_focus         "unknown focus model"   -- "$DATA/two_triangles.obj" --focus "sphere:1,2,3"
check unknown_style     "unknown style"         -- "$DATA/two_triangles.obj" --style watercolour
check bad_extension     "extension"             -- "$DATA/two_triangles.obj" --emphasis-out "$WORK/e.txt"
# A good render next to an existing file replaces it atomically, and a failed one keeps it.
good="$WORK/keep.png"
"$SF" render "$DATA/two_triangles.obj" -o "$good" -q --size 64x48 || { echo "FAIL good render"; fail=$((fail+1)); }
before=$(md5sum "$good" | cut -d' ' -f1)
"$SF" render "$DATA/bad/missing_vertex.obj" -o "$good" -q 2>/dev/null
after=$(md5sum "$good" 2>/dev/null | cut -d' ' -f1)
if [ "$before" = "$after" ]; then pass=$((pass+1)); echo "ok   failed run keeps the previous output";
else fail=$((fail+1)); echo "FAIL a failed run damaged the previous output"; fi
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
