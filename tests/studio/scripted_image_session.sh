# Issue 14 point 2: open a photo, draw a radial gradient, add three styles, move one level bar,
# tune a style (desaturate.amount, dragged), export — the exported image equals `stylefocus
# compose` with the same settings (the arguments composeArgsFor gives for the session's
# document), byte for byte.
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
