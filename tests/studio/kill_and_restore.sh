# Issue 14 point 3: a session edited, then killed (SIGKILL) while it waits; restarted with the
# same --session-dir it restores the document and the undo cursor (a redo step included), and
# undo and redo still work.
source "$(dirname "$0")/common.sh"
# kill_once SESSION SCRIPT SHOT LOG: the studio runs SCRIPT, and once it has written the
# screenshot SHOT (its edits made) the studio itself (xvfb-run's child) is killed without warning.
kill_once() {
  xvfb-run -a -s "-screen 0 1280x720x24" "$STUDIO" --size 1280x720 --backend cpu --session-dir "$1" \
    --script "$2" > "$4" 2>&1 &
  local pid=$! studio_pid
  for _ in $(seq 1 600); do [[ -s $3 ]] && break; sleep 0.5; done
  [[ -s $3 ]] || { kill -9 $pid 2>/dev/null; fail "the session of $2 never reached its edits"; }
  studio_pid=$(pgrep -P $pid -x stylefocus-stud || true)
  [[ -n $studio_pid ]] || { kill $pid; fail "the studio process was not found under xvfb-run ($pid)"; }
  kill -9 $studio_pid
  wait $pid 2>/dev/null || true
}
session="$OUT/session"
kill_once "$session" "$DATA/kill_edit.script" edited.png first.log
[[ -s $session/session.json ]] || fail "no session was left to restore"
studio --session-dir "$session" --script "$DATA/kill_restore.script" --dump-session restored.json || fail "the restart failed"
"$CHECK" current restored.json > restored_doc.json
[[ $("$CHECK" get restored.json /cursor) == 2 ]] || fail "the restored cursor is $("$CHECK" get restored.json /cursor), not 2"
[[ $(jq '.steps | length' restored.json) == 3 ]] || fail "the restored history has $(jq '.steps | length' restored.json) steps, not 3"
[[ $(jq -r '.scene.style' restored_doc.json) == blueprint ]] || fail "the restored style is not blueprint"
[[ $(jq '.scene.set["focus.d1"] | . > 0.2999 and . < 0.3001' restored_doc.json) == true ]] \
  || fail "the restored focus.d1 is $(jq '.scene.set["focus.d1"]' restored_doc.json), not 0.3"
studio --session-dir "$session" --script "$DATA/kill_undo.script" --dump-session undone.json || fail "the undo run failed"
"$CHECK" current undone.json > undone_doc.json
[[ $("$CHECK" get undone.json /cursor) == 1 ]] || fail "undo after the restore left cursor $("$CHECK" get undone.json /cursor)"
[[ $(jq -r '.scene.style' undone_doc.json) == ink-wash ]] || fail "undo after the restore did not undo the style"
[[ $(jq '.scene.set["focus.d1"] | . > 0.2999 and . < 0.3001' undone_doc.json) == true ]] || fail "undo went too far"
echo "ok: killed and restarted, the session came back at step 2 of 3 and undo works"

# A video in Image mode, killed at a playhead of 1 s: the restart shows frame 6 (of 6 fps), whose
# export equals `stylefocus compose --frame 6` with the restored settings.
command -v ffmpeg >/dev/null || { echo "SKIP (video part): ffmpeg is not installed"; exit 0; }
ffmpeg -loglevel quiet -y -f lavfi -i testsrc=size=96x64:rate=6 -t 2 -pix_fmt yuv420p clip.mp4 || fail "ffmpeg made no clip"
cat > video_edit.script <<'SCRIPT'
{"step": "open", "path": "clip.mp4"}
{"step": "wait_idle"}
{"step": "action", "action": {"type": "add_importance", "args": {"source": "radial:0.3,0.5,0.8,0.5"}}}
{"step": "action", "action": {"type": "set_time", "args": {"time": 1.0}}}
{"step": "wait_idle"}
{"step": "screenshot", "path": "video_edited.png"}
{"step": "wait_frames", "count": 1000000}
SCRIPT
printf '{"step": "wait_idle"}\n{"step": "export", "path": "restored_frame.png"}\n{"step": "quit"}\n' > video_restore.script
vsession="$OUT/session-video"
kill_once "$vsession" video_edit.script video_edited.png video_first.log
studio --session-dir "$vsession" --script video_restore.script --dump-session video_restored.json || fail "the video restart failed"
"$CHECK" current video_restored.json > video_restored_doc.json
[[ $(jq '.time == 1' video_restored_doc.json) == true ]] || fail "the restored playhead is $(jq .time video_restored_doc.json), not 1"
[[ -s restored_frame.png ]] || fail "the restored session exported nothing"
mapfile -t args < <("$CHECK" compose-args video_restored.json cli_frame6.png cli_frame6.strokes.json)
"$SF" "${args[@]}" --frame 6 -q || fail "stylefocus compose --frame 6 refused the restored settings"
cmp restored_frame.png cli_frame6.png || fail "the restored session's frame differs from stylefocus compose --frame 6"
echo "ok: a video killed at 1 s came back at frame 6, its export equal to stylefocus compose --frame 6"
