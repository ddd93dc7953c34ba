# Issue 14 point 1: open the default scene, click a point, drag d1, switch to blueprint, add two
# keyframes, save — the saved scene equals the expected one (numbers within 1e-4; the model path,
# relative to where it was saved, is checked apart), a screenshot after each step shows a change,
# and `stylefocus render` draws the saved scene.
source "$(dirname "$0")/common.sh"
studio --session-dir "$OUT/session" --script "$DATA/scene_session.script" || fail "the studio exited with $?"
check_screenshots step0_open.png step1_click.png step2_drag_d1.png step3_blueprint.png step4_key1.png step5_key2.png step6_saved.png
[[ -s scene.json ]] || fail "no saved scene"
"$CHECK" near scene.json "$DATA/scene_session_expected.json" model || fail "the saved scene differs from $DATA/scene_session_expected.json"
model=$(jq -r .model scene.json)
[[ $(basename "$model") == fzk_haus.obj && -f $model ]] || fail "the saved model path $model does not name the house"
"$SF" render scene.json --backend cpu --size 320x180 -o render.png -q || fail "stylefocus render refused the saved scene"
[[ -s render.png ]] || fail "no render of the saved scene"
echo "ok: saved scene as expected, 7 screenshots each showing its step, the CLI renders it"
