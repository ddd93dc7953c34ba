#!/usr/bin/env bash
# Opening a file over unsaved changes asks first (ground rules: nothing the user had is lost), and
# the prompt's answers do what they say — through the same handlers as its buttons (a script's
# "open" with "ask" opens as the File menu, the recent files and a drop do; answer_unsaved is the
# button). Cancel keeps the edit and opens nothing; discard opens the file; save writes the
# document's file first (a scene, or in Image mode the composition); with nothing unsaved the file opens at once, and no prompt is showing.
source "$(dirname "$0")/common.sh"
printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n' > cube.obj
printf 'f 1 2 3 4\nf 5 8 7 6\nf 1 5 6 2\nf 2 6 7 3\nf 3 7 8 4\nf 5 1 4 8\n' >> cube.obj
edit='{"step": "drag_param", "key": "focus.d1", "to": 0.7, "frames": 4}'
d1() { jq '.scene.set["focus.d1"] | . > 0.6999 and . < 0.7001' "$1"; }
# run NAME SCRIPT_LINES...: the studio replays them, its history dumped.
run() {
  local name=$1; shift
  printf '%s\n' '{"step": "wait_idle"}' "$@" '{"step": "quit"}' > "$name.script"
  studio --no-restore --session-dir "$OUT/s-$name" --script "$name.script" --dump-session "$name.json" > "$name.log" 2>&1 || { cat "$name.log" >&2; fail "$name: the studio failed"; }
  "$CHECK" current "$name.json" > "$name.doc.json"
}

run cancel "$edit" '{"step": "open", "path": "cube.obj", "ask": true}' '{"step": "wait_frames", "count": 3}' \
  '{"step": "screenshot", "path": "prompt.png"}' '{"step": "answer_unsaved", "choice": "cancel"}' '{"step": "wait_idle"}'
[[ $(d1 cancel.doc.json) == true ]] || fail "cancel: the edit of focus.d1 is gone"
[[ $(jq -r '.scene.model' cancel.doc.json) != *cube.obj ]] || fail "cancel: cube.obj was opened"
[[ -s prompt.png ]] || fail "cancel: no screenshot of the prompt"

run discard "$edit" '{"step": "open", "path": "cube.obj", "ask": true}' '{"step": "answer_unsaved", "choice": "discard"}' \
  '{"step": "wait_idle"}'
[[ $(jq -r '.scene.model' discard.doc.json) == *cube.obj ]] || fail "discard: cube.obj was not opened"
[[ $(jq '.steps | length' discard.json) == 0 ]] || fail "discard: the opened file's history is not fresh"

run save '{"step": "save", "path": "kept.json"}' "$edit" '{"step": "open", "path": "cube.obj", "ask": true}' \
  '{"step": "answer_unsaved", "choice": "save"}' '{"step": "wait_idle"}'
[[ $(jq -r '.scene.model' save.doc.json) == *cube.obj ]] || fail "save: cube.obj was not opened"
[[ $(jq '.set["focus.d1"] | . > 0.6999 and . < 0.7001' kept.json) == true ]] || fail "save: kept.json does not hold the edit"

# Image mode: the composition is the document's file; save writes it with the edit, then opens.
cp "$DATA/chelsea_240x160.png" photo.png
run image_save '{"step": "open", "path": "photo.png"}' '{"step": "wait_idle"}' '{"step": "save", "path": "look.json"}' \
  '{"step": "action", "action": {"type": "set_level", "args": {"index": 1, "value": 0.7}}}' \
  '{"step": "open", "path": "cube.obj", "ask": true}' '{"step": "answer_unsaved", "choice": "save"}' '{"step": "wait_idle"}'
[[ $(jq -r '.scene.model' image_save.doc.json) == *cube.obj ]] || fail "image save: cube.obj was not opened"
[[ $(jq '.levels[1] | . > 0.6999 and . < 0.7001' look.json) == true ]] || fail "image save: look.json does not hold the edit"

run clean '{"step": "open", "path": "cube.obj", "ask": true}' '{"step": "wait_idle"}'
[[ $(jq -r '.scene.model' clean.doc.json) == *cube.obj ]] || fail "nothing unsaved: cube.obj was not opened at once"

printf '%s\n' '{"step": "wait_idle"}' '{"step": "answer_unsaved", "choice": "discard"}' '{"step": "quit"}' > none.script
set +e
studio --no-restore --session-dir "$OUT/s-none" --script none.script > none.log 2>&1
rc=$?
set -e
[[ $rc -ne 0 ]] || fail "an answer with no prompt showing: exit 0"
grep -q "none.script:2: answer_unsaved: no unsaved-changes prompt is showing" none.log || { cat none.log >&2; fail "the error does not say so"; }
echo "PASS: an open over unsaved changes asks; cancel keeps them, discard and save open the file"
