# An edit at the playhead of a keyed scene shows in the viewport (sf/studio/unkeyed_edits.h): a
# click on a new focal point at 3 s, where a key at 0 s holds the door, changes the picture; once
# the playhead has moved away and back, the keys' picture returns, as nothing was keyed.
source "$(dirname "$0")/common.sh"
studio --no-restore --session-dir "$OUT/session" --script "$DATA/unkeyed_click.script" || fail "the studio exited with $?"
check_screenshots keyed.png clicked.png
# The viewport of a 1280x720 window (x 345-1280, y 23-545), well inside.
view="360 40 900 480"
clicked=$("$CHECK" diff keyed.png clicked.png $view) || fail "no diff of keyed.png and clicked.png"
back=$("$CHECK" diff keyed.png moved_back.png $view) || fail "no diff of keyed.png and moved_back.png"
awk -v d="$clicked" 'BEGIN { exit !(d > 2) }' || fail "the click at the playhead did not change the picture (mean difference $clicked)"
awk -v d="$back" 'BEGIN { exit !(d < 0.5) }' || fail "after the playhead moved, the picture is not the keys' again (mean difference $back)"
echo "ok: the click shows at the playhead (mean difference $clicked), the keys' picture after the playhead moved ($back)"
