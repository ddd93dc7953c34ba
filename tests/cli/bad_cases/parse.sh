# Hostile input to the parsers (issue 9): deep JSON, fields of the wrong type, non-finite numbers
# (1e999 parses as infinity, "nan" as NaN), invalid UTF-8, absurd sizes and PFM headers, tiny
# images, bad level lists. Generated files go to $GEN; small committed ones live in
# $DATA/bad/parse.
PARSE_D=$DATA/bad/parse
cp "$DATA/two_triangles.obj" "$GEN/parse_two_triangles.obj"

# --- generated inputs -------------------------------------------------------------------------
# A scene file with format, version and model on lines 2-4 and the field given on line 5.
parse_scene() {  # parse_scene NAME 'FIELD: VALUE'
  printf '{\n"format": "stylefocus-scene",\n"version": 1,\n"model": "parse_two_triangles.obj",\n%s\n}\n' "$2" >"$GEN/parse_$1.json"
}
parse_rep() { printf -- "$1%.0s" $(seq "$2"); }  # parse_rep TEXT N: TEXT N times (TEXT without % or \\)
printf '{\n"format": "stylefocus-scene",\n"version": "1",\n"model": "parse_two_triangles.obj"\n}\n' >"$GEN/parse_s_version_string.json"
printf '{\n"format": ["stylefocus-scene"],\n"version": 1,\n"model": "parse_two_triangles.obj"\n}\n' >"$GEN/parse_s_format_number.json"
printf '{\n"format": "stylefocus-scene",\n"version": 1,\n"model": 5\n}\n' >"$GEN/parse_s_model_number.json"
# A scene written by hand without its format line, and a composition given to a scene's command.
printf '{"version": 1, "model": "parse_two_triangles.obj"}\n' >"$GEN/parse_s_no_format.json"
printf '{"format": "stylefocus-composition", "version": 1, "input": "photo.jpg"}\n' >"$GEN/parse_composition.json"
parse_scene s_up_number       '"up": 1'
parse_scene s_camera_number   '"camera": 5'
parse_scene s_camera_eye_str  '"camera": {"eye": "up high", "target": [0, 0, 0]}'
parse_scene s_camera_eye_inf  '"camera": {"eye": [1e999, 0, 0], "target": [0, 0, 0]}'
parse_scene s_camera_eye_big  '"camera": {"eye": [1e300, 0, 0], "target": [0, 0, 0]}'
parse_scene s_camera_up_zero  '"camera": {"eye": [0, 0, 5], "target": [0, 0, 0], "up": [0, 0, 0]}'
parse_scene s_light_string    '"light": "left"'
parse_scene s_light_inf       '"light": {"azimuth_deg": -1e999}'
parse_scene s_focus_number    '"focus": 7'
parse_scene s_focus_point_inf '"focus": {"model": "3d", "point": [0, 1e999, 0]}'
parse_scene s_style_array     '"style": ["ink-wash"]'
parse_scene s_set_array       '"set": [1, 2]'
parse_scene s_set_inf         '"set": {"blur.at_lo": 1e999}'
parse_scene s_rules_object    '"colour_rules": {"pattern": "a"}'
parse_scene s_output_number   '"output": 640'
parse_scene s_output_array    '"output": [640, 480]'
parse_scene s_output_string   '"output": "640x480"'
parse_scene s_output_w_string '"output": {"width": "640"}'
parse_scene s_output_w_wrap   '"output": {"width": 4294967297}'
parse_scene s_deep_set        "\"set\": $(parse_rep '{"a":' 100000)1$(parse_rep '}' 100000)"
printf '["stylefocus-scene", %s' "$(parse_rep '[' 200000)" >"$GEN/parse_deep_array.json"
printf '{"format": "stylefocus-scene", "version": 1, "model": "parse_two_triangles.obj", "x": %s1%s}' \
  "$(parse_rep '[' 100000)" "$(parse_rep ']' 100000)" >"$GEN/parse_deep_scene.json"
printf '{"format": "stylefocus-style", "params": %s1%s}' "$(parse_rep '{"blur":' 100000)" "$(parse_rep '}' 100000)" >"$GEN/parse_deep_style.json"
printf '{\n"format": "stylefocus-style",\n"params": {\n  "blur": {"at_lo": 1e999}\n}\n}\n' >"$GEN/parse_style_inf.json"
printf '{"strokes": %s}' "$(parse_rep '[' 100000)" >"$GEN/parse_deep_strokes.json"
printf '{"strokes": [\n{"style": "original", "circles": [[0.5, 0.5, 1e999]]}\n]}\n' >"$GEN/parse_strokes_inf.json"
# PFMs: negative, absurd, over the pixel limit, cut short, a NaN scale, NaN data, wrong size.
printf 'Pf\n-4 4\n-1.0\n' >"$GEN/parse_neg.pfm"
printf 'Pf\n99999999999999999999 4\n-1.0\n' >"$GEN/parse_absurd.pfm"
printf 'Pf\n1000000 1000000\n-1.0\n\0\0\0\0' >"$GEN/parse_huge.pfm"
printf 'Pf\n1 1\n-1.0\n\0\0' >"$GEN/parse_truncated.pfm"
printf 'Pf\n1 1\nnan\n\0\0\0\0' >"$GEN/parse_nan_scale.pfm"
printf 'Pf\n1 1\n-1.0\n\0\0\xc0\x7f' >"$GEN/parse_nan_value.pfm"
printf 'Pf\n2 2\n-1.0\n' >"$GEN/parse_wrong_size.pfm"; printf '\0\0\0\0%.0s' 1 2 3 4 >>"$GEN/parse_wrong_size.pfm"
printf 'Pf\n2 2\n-1.0\n\0\0\0\0\0\0\0\0\0\0\xc0\x7f\0\0\0\0' >"$GEN/parse_nan_value2.pfm"
mkfifo "$GEN/parse_fifo.png"
PARSE_BAD_UTF8=$(printf 'blur.at_lo=\xff\xfe')
PARSE_PARSE_BAD_UTF8_C=$(printf 'smooth.sigma_px=\xff')
PARSE_R=(render "$GEN/parse_two_triangles.obj")   # the model (no GL needed: these fail while parsing)
PARSE_C=(compose "$PARSE_D/two_by_two.png")

# --- deep JSON --------------------------------------------------------------------------------
bad deep_scene_array   "nested deeper"  -- render '$GEN/parse_deep_array.json' -o '$OUT/a.png'
bad deep_scene         "nested deeper"  -- render '$GEN/parse_deep_scene.json' -o '$OUT/a.png'
bad deep_scene_set     "nested deeper"  -- render '$GEN/parse_s_deep_set.json' -o '$OUT/a.png'
bad deep_style         "nested deeper"  -- "${PARSE_R[@]}" --style '$GEN/parse_deep_style.json' -o '$OUT/a.png'
bad deep_set_value     "nested deeper"  -- "${PARSE_R[@]}" --set "blur.at_lo=$(parse_rep '[' 5000)" -o '$OUT/a.png'
bad deep_strokes       "nested deeper"  -- "${PARSE_C[@]}" --styles original,smooth --importance 'strokes:$GEN/parse_deep_strokes.json' -o '$OUT/a.png'

# --- scene-file fields of the wrong type (each names file:line and the field) -----------------
bad scene_format_number   's_format_number.json:2: "format"'      -- render '$GEN/parse_s_format_number.json' -o '$OUT/a.png'
bad scene_no_format       '"format": "stylefocus-scene" is missing' -- render '$GEN/parse_s_no_format.json' -o '$OUT/a.png'
bad scene_no_format_info  '"format": "stylefocus-scene" is missing' -- info '$GEN/parse_s_no_format.json'
bad composition_render    'a composition of a photo or video'     -- render '$GEN/parse_composition.json' -o '$OUT/a.png'
bad composition_pull      'a composition of a photo or video'     -- pull '$GEN/parse_composition.json' -o '$OUT/a.mp4'
bad scene_version_string  's_version_string.json:3: "version"'    -- render '$GEN/parse_s_version_string.json' -o '$OUT/a.png'
bad scene_model_number    's_model_number.json:4: "model"'        -- render '$GEN/parse_s_model_number.json' -o '$OUT/a.png'
bad scene_up_number       's_up_number.json:5: "up"'              -- render '$GEN/parse_s_up_number.json' -o '$OUT/a.png'
bad scene_camera_number   's_camera_number.json:5: "camera" must be an object' -- render '$GEN/parse_s_camera_number.json' -o '$OUT/a.png'
bad scene_camera_eye_str  's_camera_eye_str.json:5: "camera.eye"' -- render '$GEN/parse_s_camera_eye_str.json' -o '$OUT/a.png'
bad scene_light_string    's_light_string.json:5: "light" must be an object' -- render '$GEN/parse_s_light_string.json' -o '$OUT/a.png'
bad scene_focus_number    's_focus_number.json:5: "focus"'        -- render '$GEN/parse_s_focus_number.json' -o '$OUT/a.png'
bad scene_style_array     's_style_array.json:5: "style"'         -- render '$GEN/parse_s_style_array.json' -o '$OUT/a.png'
bad scene_set_array       's_set_array.json:5: "set"'             -- render '$GEN/parse_s_set_array.json' -o '$OUT/a.png'
bad scene_rules_object    's_rules_object.json:5: "colour_rules"' -- render '$GEN/parse_s_rules_object.json' -o '$OUT/a.png'
bad scene_output_number   's_output_number.json:5: "output" must be an object' -- render '$GEN/parse_s_output_number.json' -o '$OUT/a.png'
bad scene_output_array    's_output_array.json:5: "output" must be an object'  -- render '$GEN/parse_s_output_array.json' -o '$OUT/a.png'
bad scene_output_string   's_output_string.json:5: "output" must be an object' -- render '$GEN/parse_s_output_string.json' -o '$OUT/a.png'
bad scene_output_w_string 's_output_w_string.json:5: "output.width"' -- render '$GEN/parse_s_output_w_string.json' -o '$OUT/a.png'
bad scene_output_w_wrap   's_output_w_wrap.json:5: "output.width"'   -- render '$GEN/parse_s_output_w_wrap.json' -o '$OUT/a.png'

# --- 1e999 (infinity) and degenerate numbers in files -------------------------------------------
bad scene_camera_eye_inf  's_camera_eye_inf.json:5: "eye": the number 1e999 is out of range (numbers must be finite)' -- render '$GEN/parse_s_camera_eye_inf.json' -o '$OUT/a.png'
bad scene_camera_eye_big  's_camera_eye_big.json:5: "camera.eye" must hold finite numbers' -- render '$GEN/parse_s_camera_eye_big.json' -o '$OUT/a.png'
bad scene_camera_up_zero  "up vector is zero"                        -- render '$GEN/parse_s_camera_up_zero.json' -o '$OUT/a.png'
bad scene_light_inf       's_light_inf.json:5: "azimuth_deg": the number -1e999 is out of range' -- render '$GEN/parse_s_light_inf.json' -o '$OUT/a.png'
bad scene_focus_inf       's_focus_point_inf.json:5: "point": the number 1e999'  -- render '$GEN/parse_s_focus_point_inf.json' -o '$OUT/a.png'
bad scene_set_inf         's_set_inf.json:5: "blur.at_lo": the number 1e999 is out of range' -- render '$GEN/parse_s_set_inf.json' -o '$OUT/a.png'
bad style_inf             'style_inf.json:4: "at_lo": the number 1e999 is out of range' -- "${PARSE_R[@]}" --style '$GEN/parse_style_inf.json' -o '$OUT/a.png'
bad strokes_inf           'strokes_inf.json:2: "circles": the number 1e999 is out of range'  -- "${PARSE_C[@]}" --styles original,smooth --importance 'strokes:$GEN/parse_strokes_inf.json' -o '$OUT/a.png'

# --- non-finite numbers on the command line ---------------------------------------------------
bad focus_3d_nan     "--focus 3d:nan,0,0: the coordinates must be finite numbers" -- "${PARSE_R[@]}" --focus 3d:nan,0,0 -o '$OUT/a.png'
bad focus_3d_inf     "--focus 3d:0,1e999,0: the coordinates must be finite numbers" -- "${PARSE_R[@]}" --focus 3d:0,1e999,0 -o '$OUT/a.png'
bad focus_plane_nan  "--focus plane:0,0,nan: the coordinates must be finite numbers" -- "${PARSE_R[@]}" --focus plane:0,0,nan -o '$OUT/a.png'
bad focus_2d_nan     "--focus 2d:nan,0.5: U and V must be finite numbers" -- "${PARSE_R[@]}" --focus 2d:nan,0.5 -o '$OUT/a.png'
bad focus_segment_nan "the focus value must be a finite number" -- "${PARSE_R[@]}" --focus 'segment:tri*=nan' -o '$OUT/a.png'
bad camera_nan       "must be finite"       -- "${PARSE_R[@]}" --camera nan,0,5,0,0,0 -o '$OUT/a.png'
bad camera_inf       "must be finite"       -- "${PARSE_R[@]}" --camera 0,0,1e999,0,0,0 -o '$OUT/a.png'
bad e0_nan           "--e0 must be a finite number" -- "${PARSE_R[@]}" --e0 nan -o '$OUT/a.png'
bad d1_inf           "--d1 must be a finite number" -- "${PARSE_R[@]}" --d1 inf -o '$OUT/a.png'
bad set_inf          "expected a finite number"     -- "${PARSE_R[@]}" --set blur.at_lo=1e999 -o '$OUT/a.png'
bad set_not_utf8     "--set blur.at_lo: the value is not valid UTF-8" -- "${PARSE_R[@]}" --set "$PARSE_BAD_UTF8" -o '$OUT/a.png'
bad compose_set_not_utf8 "not valid UTF-8"  -- "${PARSE_C[@]}" --styles original,smooth --set "$PARSE_PARSE_BAD_UTF8_C" -o '$OUT/a.png'
bad size_16384      "over the memory limit" -- "${PARSE_R[@]}" --size 16384x16384 -o '$OUT/a.png'
bad size_100000x10   "at most 16384 per side" -- "${PARSE_R[@]}" --size 100000x10 -o '$OUT/a.png'
bad size_16385       "at most 16384 per side" -- "${PARSE_R[@]}" --size 16385x16 -o '$OUT/a.png'
bad radial_nan       "the coordinates must be finite numbers" -- "${PARSE_C[@]}" --importance radial:nan,0,1,1 -o '$OUT/a.png'
bad linear_inf       "the coordinates must be finite numbers" -- "${PARSE_C[@]}" --importance linear:0,0,1e999,1 -o '$OUT/a.png'
bad centre_prior_nan "--centre-prior"        -- "${PARSE_C[@]}" --centre-prior nan -o '$OUT/a.png'

# --- PFM and importance-map files --------------------------------------------------------------
bad pfm_negative     "neg.pfm: PFM header declares a -4x4 image" -- "${PARSE_C[@]}" --importance 'map:$GEN/parse_neg.pfm' -o '$OUT/a.png'
bad pfm_absurd       "absurd.pfm: PFM header"            -- "${PARSE_C[@]}" --importance 'map:$GEN/parse_absurd.pfm' -o '$OUT/a.png'
bad pfm_huge         "over the limit"                    -- "${PARSE_C[@]}" --importance 'map:$GEN/parse_huge.pfm' -o '$OUT/a.png'
bad pfm_truncated    "truncated.pfm: PFM data is cut short" -- "${PARSE_C[@]}" --importance 'map:$GEN/parse_truncated.pfm' -o '$OUT/a.png'
bad pfm_nan_scale    "PFM scale"                         -- "${PARSE_C[@]}" --importance 'map:$GEN/parse_nan_scale.pfm' -o '$OUT/a.png'
bad map_nan_value    "not a finite number"               -- compose "$PARSE_D/one_pixel.png" --importance 'map:$GEN/parse_nan_value.pfm' -o '$OUT/a.png'
bad map_wrong_size   "sizes must match"                  -- compose "$PARSE_D/one_pixel.png" --importance 'map:$GEN/parse_wrong_size.pfm' -o '$OUT/a.png'
bad map_bomb         "100000x100000"                     -- "${PARSE_C[@]}" --importance "map:$PARSE_D/bomb_100000.png" -o '$OUT/a.png'
bad map_fifo         "not a regular file" --within 10    -- "${PARSE_C[@]}" --importance 'map:$GEN/parse_fifo.png' -o '$OUT/a.png'
bad map_folder       "not a regular file"                -- "${PARSE_C[@]}" --importance 'map:$GEN' -o '$OUT/a.png'

bad compose_nan_map  "not a finite number"             -- "${PARSE_C[@]}" --importance 'map:$GEN/parse_wrong_size.pfm' --importance 'map:$GEN/parse_nan_value2.pfm' -o '$OUT/a.png'

# --- level lists -------------------------------------------------------------------------------
bad levels_nan        "finite"               -- "${PARSE_C[@]}" --styles original,desaturate,smooth --levels 1,nan,0 -o '$OUT/a.png'
bad levels_inf        "finite"               -- "${PARSE_C[@]}" --styles original,desaturate,smooth --levels 1,1e999,0 -o '$OUT/a.png'
bad levels_word       "not a comma-separated list" -- "${PARSE_C[@]}" --styles original,desaturate,smooth --levels 1,half,0 -o '$OUT/a.png'
bad levels_increasing "levels must decrease" -- "${PARSE_C[@]}" --styles original,desaturate,smooth --levels 0,0.5,1 -o '$OUT/a.png'
bad levels_count      "one level per style"  -- "${PARSE_C[@]}" --styles original,desaturate,smooth --levels 1,0 -o '$OUT/a.png'

# --- tiny photos compose with every blurring style and importance kind (exit 0, an image) ------
parse_good() {  # parse_good NAME -- ARGS...: exits 0 within 60 s, writes $OUT/a.png, no signal
  local name=$1; shift; [ "${1:-}" = "--" ] && shift
  OUT=$WORK/cases/$name; rm -rf "$OUT"; mkdir -p "$OUT"
  local args=() a
  for a in "$@"; do a=${a//\$OUT/$OUT}; a=${a//\$DATA/$DATA}; a=${a//\$GEN/parse_$GEN}; args+=("$a"); done
  timeout -k 2 60 "$SF" "${args[@]}" </dev/null >/dev/null 2>"$WORK/cases/$name.err"
  local rc=$?
  if [ "$rc" -eq 0 ] && [ -s "$OUT/a.png" ]; then pass "$name"
  else fail_case "$name" "exit $rc; stderr: $(head -c 400 "$WORK/cases/$name.err" | tr '\n' '|')"; fi
}
for img in one_pixel one_by_three three_by_one; do
  for st in smooth enhance bilateral lines quantize; do
    parse_good "tiny_${img}_${st}" -- compose "$PARSE_D/$img.png" --styles "original,$st" -o '$OUT/a.png'
  done
  parse_good "tiny_${img}_bilateral2" -- compose "$PARSE_D/$img.png" --styles original,bilateral --set bilateral.passes=2 -o '$OUT/a.png'
  parse_good "tiny_${img}_all" -- compose "$PARSE_D/$img.png" --styles original,desaturate,enhance,smooth,bilateral,lines,quantize -o '$OUT/a.png'
  for imp in saliency:spectral radial:0.5,0.5,1,1 linear:0,0,1,1 symmetric:0,0,1,0; do
    parse_good "tiny_${img}_${imp%%:*}" -- compose "$PARSE_D/$img.png" --styles original,smooth --importance "$imp" -o '$OUT/a.png'
  done
  parse_good "tiny_${img}_refine_cbf" -- compose "$PARSE_D/$img.png" --styles original,smooth --refine cbf -o '$OUT/a.png'
  parse_good "tiny_${img}_refine_segments" -- compose "$PARSE_D/$img.png" --styles original,smooth --refine segments -o '$OUT/a.png'
done
