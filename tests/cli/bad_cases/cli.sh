# The command line itself (issue 9): option errors in one line, unknown commands, outputs that
# clash or cannot be written (checked before any work), memory estimates, video outputs that are
# not videos, non-regular inputs. Uses only files it makes in $GEN.
"$SF" render "$DATA/two_triangles.obj" -o "$GEN/cli_photo.png" --size 96x64 -q
ffmpeg -loglevel quiet -y -f lavfi -i testsrc=size=64x48:rate=5 -t 1 -pix_fmt yuv420p "$GEN/cli_clip.mp4"
mkfifo "$GEN/cli_fifo.json" "$GEN/cli_fifo_style.json" "$GEN/cli_fifo.png" "$GEN/cli_fifo.mp4"
mkdir -p "$GEN/cli_folder.png"
printf 'not a folder\n' >"$GEN/cli_file.txt"
T='$DATA/two_triangles.obj'
P='$GEN/cli_photo.png'

# Option parsing: one line, our prefix, the command named.
bad cli_unknown_command   'unknown command "rendr": did you mean "render"?' -- rendr "$T" -o '$OUT/a.png'
bad cli_msaa_not_a_number "--msaa"                  -- render "$T" --msaa abc -o '$OUT/a.png'
bad cli_msaa_out_of_range "--msaa 99"               -- render "$T" --msaa 99 -o '$OUT/a.png'
bad cli_missing_output    "--output is required"    -- render "$T"
bad cli_extra_arguments   "were not expected"       -- render "$T" extra1 extra2 -o '$OUT/a.png'
bad cli_unknown_option    "--bogus"                 -- compose "$P" --bogus -o '$OUT/a.png'
bad cli_bad_pick_model    "--pick-model"            -- render "$T" --pick-model sphere -o '$OUT/a.png'
bad cli_bad_memory_limit  '--memory-limit "lots"'   -- render "$T" --memory-limit lots -o '$OUT/a.png'
bad cli_bad_max_pixels    '--max-image-pixels "-5"' -- compose "$P" --max-image-pixels -5 -o '$OUT/a.png'
bad cli_focus_pixel_nan   "--focus-at-pixel"        -- render "$T" --focus-at-pixel nan,3 -o '$OUT/a.png'

# Outputs: declared and checked before any work; clashes are errors; nothing is left behind.
bad out_wrong_extension   "the extension must be one of .png" -- render "$T" -o '$OUT/a.gif'
bad out_is_a_folder       "is a folder"             -- render "$T" -o '$GEN/cli_folder.png'
bad out_parent_is_a_file  "is not a folder"         -- render "$T" -o '$GEN/cli_file.txt/a.png'
bad out_emphasis_clash    "names the same file as -o" -- render "$T" -o '$OUT/e.png' --emphasis-out '$OUT/e.pfm'
bad out_layers_clash      "names the same file as -o" -- render "$T" -o '$OUT/L/lines.png' --layers '$OUT/L'
bad out_svg_unwritable    "--lines-svg"             -- render "$T" -o '$OUT/existing.png' --lines-svg '$GEN/cli_file.txt/x.svg'
bad out_scene_bad_ext     "--save-scene"            -- render "$T" -o '$OUT/existing.png' --save-scene '$OUT/s.yaml'
bad out_layers_is_file    "--layers"                -- render "$T" -o '$OUT/existing.png' --layers '$GEN/cli_file.txt'
bad out_compose_clash     "names the same file as -o" -- compose "$P" -o '$OUT/a.png' --importance-out '$OUT/a.png'
bad out_levels_bad_ext    "--levels-out"            -- compose "$P" -o '$OUT/a.png' --levels-out '$OUT/l.txt'
bad out_compose_fails_late "no such file"           -- compose "$P" -o '$OUT/existing.png' --importance 'map:$GEN/none.png' --importance-out '$OUT/i.png' --levels-out '$OUT/l.png'

# Video: the output must be a video container, checked before any frame is composed.
bad video_to_png          "give a video output"     -- compose '$GEN/cli_clip.mp4' -o '$OUT/frames.png'
bad video_unknown_container "give a video output"   -- compose '$GEN/cli_clip.mp4' -o '$OUT/a.xyz'
bad video_importance_out  "apply to images, not video" -- compose '$GEN/cli_clip.mp4' -o '$OUT/a.mp4' --importance-out '$OUT/i.png'
bad video_crf_out_of_range "--crf 60: must lie in 0..51" -- compose '$GEN/cli_clip.mp4' -o '$OUT/a.mp4' --crf 60
# One frame of a video (--frame N) into an image: a frame the video holds, an image output.
bad frame_on_photo        "--frame 2: applies to a video input" -- compose "$P" --frame 2 -o '$OUT/a.png'
bad frame_past_end        "cli_clip.mp4: frame 99: outside the video (frames 0..4)" -- compose '$GEN/cli_clip.mp4' --frame 99 -o '$OUT/existing.png'
bad frame_to_video        "--frame composes one frame; give an image output" -- compose '$GEN/cli_clip.mp4' --frame 1 -o '$OUT/a.mp4'
bad frame_negative        "--frame"                 -- compose '$GEN/cli_clip.mp4' --frame -1 -o '$OUT/a.png'
bad pull_unknown_preset   '--preset "quick": expected one of ultrafast' -- pull "$T" --from 2d:0.2,0.5 --to 2d:0.8,0.5 --seconds 0.5 --fps 4 -o '$OUT/a.mp4' --preset quick
bad encode_unknown_preset '--preset "fastest"'      -- encode '$OUT/f_%05d.png' -o '$OUT/a.mp4' --preset fastest
bad image_to_video        "give an image output"    -- compose "$P" -o '$OUT/a.mp4'
bad video_bad_temporal    '--temporal: unknown temporal smoothing "optical" (flow|ema|none)' -- compose '$GEN/cli_clip.mp4' -o '$OUT/a.mp4' --temporal optical

# Memory: estimated before the work starts.
bad mem_render_huge       "would need about"        -- render "$T" --size 16000x16000 -o '$OUT/a.png'
bad mem_render_limit      "over the memory limit of 10 MB" -- render "$T" --memory-limit 10M -o '$OUT/a.png'
bad mem_compose_limit     "would need about"        -- compose "$P" --memory-limit 1M -o '$OUT/a.png'

# Non-regular inputs are refused at once, never read.
bad fifo_scene            "a FIFO, not a regular file" --within 3 -- render '$GEN/cli_fifo.json' -o '$OUT/a.png'
bad fifo_style            "a FIFO, not a regular file" --within 3 -- render "$T" --style '$GEN/cli_fifo_style.json' -o '$OUT/a.png'
# A composition file (saved by stylefocus-studio): errors name the file's line; a missing photo
# names the photo.
printf '{\n  "format": "stylefocus-composition",\n  "version": 1,\n  "input": "cli_photo.png",\n  "levels": [0.2, 0.9]\n}\n' >"$GEN/cli_look_levels.json"
printf '{"format": "stylefocus-composition", "version": 1, "input": "cli_gone.png"}\n' >"$GEN/cli_look_gone.json"
printf '{"format": "stylefocus-composition", "version": 1, "input": "cli_photo.png", "styles": ["original", "desaturate"]}\n' >"$GEN/cli_look.json"
printf '{"format": "stylefocus-composition", "version": 3, "input": "cli_photo.png"}\n' >"$GEN/cli_look_version.json"
bad look_bad_levels       "cli_look_levels.json:5: levels" -- compose '$GEN/cli_look_levels.json' -o '$OUT/existing.png'
bad look_missing_photo    'cli_look_gone.json: input "'"$GEN"'/cli_gone.png": no such file'          -- compose '$GEN/cli_look_gone.json' -o '$OUT/a.png'
bad look_later_version    'cli_look_version.json:1: "version" must be 1' -- compose '$GEN/cli_look_version.json' -o '$OUT/a.png'
bad look_override_bad     "--levels"                -- compose '$GEN/cli_look.json' -o '$OUT/a.png' --levels 1,2
bad fifo_photo            "a FIFO, not a regular file" --within 3 -- compose '$GEN/cli_fifo.png' -o '$OUT/a.png'
bad fifo_video            "a FIFO, not a regular file" --within 3 -- compose '$GEN/cli_fifo.mp4' -o '$OUT/a.mp4'
bad folder_model          "a folder, not a regular file" -- render '$GEN' -o '$OUT/a.png'
bad dev_null_model        "not a regular file"      --within 3 -- render /dev/null -o '$OUT/a.png'
bad fifo_info             "a FIFO, not a regular file" --within 3 -- info '$GEN/cli_fifo.json'

# And what works the same way everywhere: upper-case extensions, -q on every command, help.
good() {  # good NAME -- ARGS...: exit 0, nothing on stderr
  local name=$1; shift 2
  local err=$WORK/cases/$name.err; mkdir -p "$WORK/cases"
  if "$SF" "$@" >"$WORK/cases/$name.out" 2>"$err" && [ ! -s "$err" ]; then pass "$name"
  else fail_case "$name" "exit $? or stderr: $(head -c 300 "$err" | tr '\n' '|')"; fi
}
mkdir -p "$WORK/good"
good ok_upper_case_extension -- render "$DATA/two_triangles.obj" -o "$WORK/good/OUT.JPG" --size 64x48 -q
good ok_compose_quiet        -- compose "$GEN/cli_photo.png" -o "$WORK/good/c.webp" -q --styles original,desaturate
good ok_compose_composition  -- compose "$GEN/cli_look.json" -o "$WORK/good/look.webp" -q
if cmp -s "$WORK/good/c.webp" "$WORK/good/look.webp"; then pass "a composition file composes as its options do"
else fail_case "a composition file composes as its options do" "$WORK/good/look.webp differs from $WORK/good/c.webp"; fi
good ok_video_quiet          -- compose "$GEN/cli_clip.mp4" -o "$WORK/good/c.mkv" -q --styles original,desaturate
good ok_video_frame          -- compose "$GEN/cli_clip.mp4" --frame 4 -o "$WORK/good/f4.png" -q --styles original,desaturate
good ok_overview             --
good ok_help_render          -- help render
good ok_render_help          -- render help
good ok_help_compose         -- help compose
if grep -q "render " "$WORK/cases/ok_overview.out" && grep -q "compose " "$WORK/cases/ok_overview.out"; then pass "overview lists the commands"
else fail_case "overview lists the commands" "$(head -c 300 "$WORK/cases/ok_overview.out")"; fi
if grep -q -- "--focus" "$WORK/cases/ok_help_render.out"; then pass "help render shows render's options"
else fail_case "help render shows render's options" "$(head -c 300 "$WORK/cases/ok_help_render.out")"; fi

# A damaged video: whatever the outcome, at most our own lines on stderr (FFmpeg's stay quiet).
head -c 6000 "$GEN/cli_clip.mp4" >"$GEN/cli_truncated.mp4"
"$SF" compose "$GEN/cli_truncated.mp4" -o "$WORK/good/t.mp4" --styles original,desaturate >/dev/null 2>"$WORK/cases/truncated.err"
n=$(grep -vc -e '^stylefocus: error: ' -e '^compose: ' -e ' frames at ' -e '^motion-compensated flicker: ' "$WORK/cases/truncated.err")
if [ "$n" -eq 0 ]; then pass "a truncated video prints only our lines"
else fail_case "a truncated video prints only our lines" "$(head -c 400 "$WORK/cases/truncated.err" | tr '\n' '|')"; fi
