# An edit at the playhead of a keyed scene shows in the viewport (sf/studio/unkeyed_edits.h): a
# click on a new focal point at 3 s, where a key at 0 s holds the door, changes the picture; once
# the playhead has moved away and back, the keys' picture returns, as nothing was keyed.
source "$(dirname "$0")/common.sh"
studio --no-restore --session-dir "$OUT/session" --script "$DATA/unkeyed_click.script" || fail "the studio exited with $?"
check_screenshots keyed.png clicked.png
clicked=$(mean_diff keyed.png clicked.png)
back=$(mean_diff keyed.png moved_back.png)
awk -v d="$clicked" 'BEGIN { exit !(d > 2) }' || fail "the click at the playhead did not change the picture (mean difference $clicked)"
awk -v d="$back" 'BEGIN { exit !(d < 0.5) }' || fail "after the playhead moved, the picture is not the keys' again (mean difference $back)"
echo "ok: the click shows at the playhead (mean difference $clicked), the keys' picture after the playhead moved ($back)"
