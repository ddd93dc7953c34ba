# A recording replays as the session it was recorded from: three mouse drags (two orbits, a pan)
# recorded frame by frame are three undo steps, keyed as the UI keys them, and none of the steps
# is lost to the model's load (the recording starts on the first frame; the same steps after a
# wait for the model give the same camera).
source "$(dirname "$0")/common.sh"
model=$(cd "$DATA/../../../assets/models" && pwd)/fzk_haus.obj
studio "$model" --no-restore --session-dir "$OUT/s1" --script "$DATA/recorded_drags.script" --dump-session replay.json \
  || fail "the replay exited with $?"
{ echo '{"step": "wait_idle"}'; grep -v '^#' "$DATA/recorded_drags.script"; } > waited.script
studio "$model" --no-restore --session-dir "$OUT/s2" --script waited.script --dump-session waited.json \
  || fail "the replay after a wait exited with $?"
[[ $(jq '.steps | length' replay.json) == 3 && $(jq .cursor replay.json) == 3 ]] \
  || fail "three drags replayed as $(jq '.steps | length' replay.json) undo steps, not 3"
keys=$(jq -r '[.steps[].merge_key] | join(" ")' replay.json)
[[ $keys == "orbitmouse#1 orbitmouse#2 panmouse#3" ]] || fail "the drags' undo keys are '$keys', not the UI's"
[[ "$(jq -c '.steps[-1].action' replay.json)" == "$(jq -c '.steps[-1].action' waited.json)" ]] \
  || fail "the camera after the replay differs from the one after the same steps on the loaded model (steps lost to the load?)"
echo "ok: three recorded drags replay as three undo steps with the UI's keys, none lost to the load"
