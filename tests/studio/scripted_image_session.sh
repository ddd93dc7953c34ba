# Issue 14 point 2: open a photo, draw a radial gradient, add three styles, move one level bar,
# export — the exported image equals `stylefocus compose` with the same settings (the arguments
# composeArgsFor gives for the session's document), byte for byte.
source "$(dirname "$0")/common.sh"
studio --session-dir "$OUT/session" --script "$DATA/image_session.script" --dump-session session.json \
  || fail "the studio exited with $?"
check_screenshots step0_photo.png step1_radial.png step2_styles.png step3_level.png
[[ -s composed.png ]] || fail "the studio exported nothing"
mapfile -t args < <("$CHECK" compose-args session.json cli.png cli.strokes.json)
((${#args[@]} > 3)) || fail "no compose arguments for the session"
echo "stylefocus ${args[*]}"
"$SF" "${args[@]}" -q || fail "stylefocus compose refused the studio's settings"
cmp composed.png cli.png || fail "the studio's export differs from stylefocus compose"
echo "ok: the studio's export equals stylefocus compose byte for byte"
