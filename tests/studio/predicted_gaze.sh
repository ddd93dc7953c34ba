# View > Predicted gaze (the proxy viewer of docs/evaluation.md, Cole et al. 2006 §5.1's missing
# feedback): switched on, the viewport shows the predicted fixation density over the frame (the
# picture changes); switched off, the plain frame again.
source "$(dirname "$0")/common.sh"
studio --no-restore --session-dir "$OUT/session" --script "$DATA/predicted_gaze.script" || fail "the studio exited with $?"
check_screenshots plain.png gaze.png
on=$(mean_diff plain.png gaze.png)
off=$(mean_diff plain.png off.png)
awk -v d="$on" 'BEGIN { exit !(d > 5) }' || fail "the predicted gaze did not show (mean difference $on)"
awk -v d="$off" 'BEGIN { exit !(d < 0.5) }' || fail "switched off, the frame is not the plain one again (mean difference $off)"
echo "ok: the predicted gaze shows (mean difference $on) and goes (${off})"
