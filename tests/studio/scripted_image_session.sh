# Issue 14 point 2: open a photo, draw a radial gradient, add three styles, move one level bar,
# tune a style (desaturate.amount, dragged), export — the exported image equals `stylefocus
# compose` with the same settings (the arguments composeArgsFor gives for the session's
# document), byte for byte; then save the composition, and reopen it.
source "$(dirname "$0")/common.sh"
studio --session-dir "$OUT/session" --script "$DATA/image_session.script" --dump-session session.json \
  || fail "the studio exited with $?"
check_screenshots step0_photo.png step1_radial.png step2_styles.png step3_level.png step4_tuned.png
[[ -s composed.png ]] || fail "the studio exported nothing"
[[ $(jq '.steps[-1].action.args.key' session.json) == '"desaturate.amount"' ]] || fail "the tuning is not the session's last step"
mapfile -t args < <("$CHECK" compose-args session.json cli.png cli.strokes.json)
((${#args[@]} > 3)) || fail "no compose arguments for the session"
echo "stylefocus ${args[*]}"
"$SF" "${args[@]}" -q || fail "stylefocus compose refused the studio's settings"
cmp composed.png cli.png || fail "the studio's export differs from stylefocus compose"
echo "ok: the studio's export equals stylefocus compose byte for byte"

# The composition saved (File > Save in Image mode) is the expected file, its photo relative to it;
# `stylefocus compose` on the file gives the export's bytes. Reopened, it saves the same bytes; with
# a stroke painted, saved again and exported, the file still gives the export's bytes.
[[ -s look.json ]] || fail "the studio saved no composition"
"$CHECK" near look.json "$DATA/image_session_expected.json" input || fail "the saved composition differs from $DATA/image_session_expected.json"
[[ $(realpath "$(jq -r .input look.json)") == "$(realpath "$DATA/chelsea_240x160.png")" ]] \
  || fail "the composition's input $(jq -r .input look.json) is not the photo (relative to the file)"
"$SF" compose look.json -o from_file.png -q || fail "stylefocus compose refused the saved composition"
cmp composed.png from_file.png || fail "stylefocus compose look.json differs from the studio's export"
echo "ok: stylefocus compose on the saved composition equals the studio's export byte for byte"
cat > reopen.script <<'SCRIPT'
{"step": "open", "path": "look.json"}
{"step": "wait_idle"}
{"step": "save", "path": "look_again.json"}
{"step": "action", "action": {"type": "add_stroke", "args": {"points": [[40, 60], [120, 70]], "radius_px": 18, "style": 3}}}
{"step": "wait_idle"}
{"step": "screenshot", "path": "reopened_stroke.png"}
{"step": "save", "path": "look_stroke.json"}
{"step": "export", "path": "composed_stroke.png"}
{"step": "quit"}
SCRIPT
studio --no-restore --session-dir "$OUT/session-reopen" --script reopen.script || fail "the studio exited with $? reopening the composition"
cmp look.json look_again.json || fail "the reopened composition saves differently"
[[ $(jq '.strokes | length' look_stroke.json) == 1 ]] || fail "the painted stroke is not in the saved composition"
cmp -s composed.png composed_stroke.png && fail "the painted stroke changed nothing"
"$SF" compose look_stroke.json -o from_file_stroke.png -q || fail "stylefocus compose refused the composition with a stroke"
cmp composed_stroke.png from_file_stroke.png || fail "stylefocus compose look_stroke.json differs from the studio's export"
echo "ok: reopened, the composition saves the same bytes; with a stroke, the file and the export agree byte for byte"

# A video in image mode: the export to a video composes every frame, as `stylefocus compose` does
# on the same video with the same settings — byte for byte; the playhead moved to 0.5 s shows
# frame 3, and its export to an image is `stylefocus compose --frame 3`'s, byte for byte.
command -v ffmpeg >/dev/null || { echo "SKIP (video part): ffmpeg is not installed"; exit 0; }
ffmpeg -loglevel quiet -y -f lavfi -i testsrc=size=96x64:rate=6 -t 1 -pix_fmt yuv420p clip.mp4 || fail "ffmpeg made no clip"
cat > video.script <<'SCRIPT'
{"step": "open", "path": "clip.mp4"}
{"step": "wait_idle"}
{"step": "action", "action": {"type": "remove_importance", "args": {"index": 0}}}
{"step": "action", "action": {"type": "add_importance", "args": {"source": "radial:0.5,0.5,0.9,0.5"}}}
{"step": "wait_idle"}
{"step": "screenshot", "path": "video_frame0.png"}
{"step": "export", "path": "composed.mp4"}
{"step": "action", "action": {"type": "set_time", "args": {"time": 0.5}}}
{"step": "wait_idle"}
{"step": "screenshot", "path": "video_frame3.png"}
{"step": "export", "path": "frame3.png"}
{"step": "quit"}
SCRIPT
studio --no-restore --session-dir "$OUT/session-video" --script video.script --dump-session video_session.json \
  || fail "the studio exited with $? on the video"
[[ -s composed.mp4 ]] || fail "the studio exported no video"
[[ $(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 composed.mp4) == 6 ]] \
  || fail "the exported video does not hold the clip's 6 frames"
mapfile -t args < <("$CHECK" compose-args video_session.json cli.mp4 cli_video.strokes.json)
echo "stylefocus ${args[*]}"
"$SF" "${args[@]}" -q || fail "stylefocus compose refused the studio's video settings"
cmp composed.mp4 cli.mp4 || fail "the studio's video export differs from stylefocus compose"
echo "ok: the studio's video export equals stylefocus compose byte for byte"
check_screenshots video_frame0.png video_frame3.png
[[ -s frame3.png ]] || fail "the studio exported no image of the video's frame"
"$SF" "${args[@]/cli.mp4/cli_frame3.png}" --frame 3 -q || fail "stylefocus compose --frame 3 refused the studio's settings"
cmp frame3.png cli_frame3.png || fail "the studio's export of frame 3 differs from stylefocus compose --frame 3"
"$SF" "${args[@]/cli.mp4/cli_frame0.png}" --frame 0 -q || fail "stylefocus compose --frame 0 failed"
cmp -s frame3.png cli_frame0.png && fail "the export at 0.5 s is the first frame's"
echo "ok: the studio's export of the frame at 0.5 s equals stylefocus compose --frame 3 byte for byte"
