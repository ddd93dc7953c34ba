#!/usr/bin/env bash
# Issue 13, point 1 (small): a keyframed pull of the house to MP4 (ffprobe: frame count, rate,
# duration), to PNGs with an SVG per frame; a frame from the middle of the sequential run equals,
# byte for byte, the same frame rendered alone with --frames N-N; the quick form; and point 4 on
# the command line: a bad keyframe is one error line naming the file line, and writes nothing; a
# pull between parts (segmentation keys).
set -u
SF=$1; DATA=$2; WORK=$3
rm -rf "$WORK"; mkdir -p "$WORK"
scene=$DATA/pull/house_pull.json
common=(--backend cpu --msaa 1 -q)
fail=0
. "$(dirname "$0")/mp4_probe.sh"
"$SF" pull "$scene" "${common[@]}" -o "$WORK/pull.mp4" --crf 30 || { echo "FAIL: pull to mp4 exited $?"; exit 1; }
check_mp4 "$WORK/pull.mp4" 12 6/1 2 || fail=1
n=$mp4_frames rate=$mp4_rate dur=$mp4_seconds

"$SF" pull "$scene" "${common[@]}" -o "$WORK/seq/f_%05d.png" --svg "$WORK/svg/f_%05d.svg" ||
  { echo "FAIL: pull to png exited $?"; exit 1; }
[ "$(ls "$WORK/seq" | wc -l)" = 12 ] || { echo "FAIL: $(ls "$WORK/seq" | wc -l) PNGs, not 12"; fail=1; }
[ "$(ls "$WORK/svg" | wc -l)" = 12 ] || { echo "FAIL: $(ls "$WORK/svg" | wc -l) SVGs, not 12"; fail=1; }
grep -q "<path " "$WORK/svg/f_00006.svg" || { echo "FAIL: f_00006.svg holds no line path"; fail=1; }
for f in 6 11; do
  "$SF" pull "$scene" "${common[@]}" -o "$WORK/one$f/f_%05d.png" --frames $f-$f || { echo "FAIL: --frames $f-$f exited $?"; fail=1; }
  name=$(printf 'f_%05d.png' $f)
  [ "$(ls "$WORK/one$f")" = "$name" ] || { echo "FAIL: --frames $f-$f wrote $(ls "$WORK/one$f")"; fail=1; }
  cmp -s "$WORK/seq/$name" "$WORK/one$f/$name" || { echo "FAIL: frame $f alone differs from the sequential run's"; fail=1; }
done
# The frames differ from each other (the focus moves).
cmp -s "$WORK/seq/f_00000.png" "$WORK/seq/f_00011.png" && { echo "FAIL: the first and last frames are the same"; fail=1; }

"$SF" pull "${common[@]}" --size 96x54 --from 3d:0,1,-4 --to 3d:12,3,4 --seconds 1 --fps 5 -o "$WORK/quick/q_%03d.png" ||
  { echo "FAIL: the quick form exited $?"; fail=1; }
[ "$(ls "$WORK/quick" | tr '\n' ' ')" = "q_000.png q_001.png q_002.png q_003.png q_004.png " ] ||
  { echo "FAIL: the quick form wrote $(ls "$WORK/quick" | tr '\n' ' ')"; fail=1; }

house=$DATA/../../assets/models/fzk_haus.obj
# A model alone: the focus goes across it, and the command says so (one note line).
err=$("$SF" pull "$house" --backend cpu --msaa 1 --size 96x54 --seconds 1 --fps 5 -o "$WORK/across/a_%03d.png" 2>&1 >/dev/null) ||
  { echo "FAIL: a pull of a model alone exited $?: $err"; fail=1; }
printf '%s\n' "$err" | grep -q '^stylefocus: note: fzk_haus.obj has no keyframes: the focus goes across the model, 3d:.* to 3d:.* (--from / --to choose)$' ||
  { echo "FAIL: the pull across the model does not say so: $err"; fail=1; }
[ "$(ls "$WORK/across" | wc -l)" = 5 ] || { echo "FAIL: the pull across wrote $(ls "$WORK/across" | wc -l) frames, not 5"; fail=1; }
cmp -s "$WORK/across/a_000.png" "$WORK/across/a_004.png" && { echo "FAIL: the pull across the model does not move"; fail=1; }

# at:X,Y picks the point under a pixel of the first frame, and says which; the background is refused.
err=$("$SF" pull "$house" --backend cpu --msaa 1 --size 96x54 --from at:30,30 --to at:70,22 --seconds 1 --fps 5 \
  -o "$WORK/picked/p_%03d.png" 2>&1 >/dev/null) || { echo "FAIL: a pull from at:X,Y exited $?: $err"; fail=1; }
printf '%s\n' "$err" | grep -q '^stylefocus: note: --from at:30,30 is 3d:.*, --to at:70,22 is 3d:' ||
  { echo "FAIL: the picked points are not named: $err"; fail=1; }
cmp -s "$WORK/picked/p_000.png" "$WORK/picked/p_004.png" && { echo "FAIL: the pull between picked points does not move"; fail=1; }
# --save-scene alone writes the pull as a scene file (its keys the picked points) and no frame;
# pulled again from that file, the frames are the same, byte for byte.
"$SF" pull "$house" --backend cpu --msaa 1 -q --size 96x54 --from at:30,30 --to at:70,22 --seconds 1 --fps 5 \
  --save-scene "$WORK/picked.json" || { echo "FAIL: --save-scene exited $?"; fail=1; }
grep -q '"version": 2' "$WORK/picked.json" || { echo "FAIL: the saved pull is not a version-2 scene"; fail=1; }
"$SF" pull "$WORK/picked.json" --allow-external-files "${common[@]}" -o "$WORK/replayed/p_%03d.png" ||
  { echo "FAIL: the saved pull exited $?"; fail=1; }
for f in "$WORK"/picked/p_*.png; do
  cmp -s "$f" "$WORK/replayed/$(basename "$f")" || { echo "FAIL: $(basename "$f") of the saved pull differs"; fail=1; }
done
cp "$WORK/picked.json" "$WORK/keep.json"
err=$("$SF" pull "$WORK/picked.json" --allow-external-files "${common[@]}" --save-scene "$WORK/picked.json" 2>&1 >/dev/null)
printf '%s' "$err" | grep -q 'that is the scene this pull reads' || { echo "FAIL: --save-scene over its input: $err"; fail=1; }
cmp -s "$WORK/picked.json" "$WORK/keep.json" || { echo "FAIL: --save-scene replaced the scene it read"; fail=1; }
err=$("$SF" pull "$house" "${common[@]}" --size 96x54 --from at:0,0 --to at:70,22 -o "$WORK/bad4/p_%03d.png" 2>&1 >/dev/null)
[ "$err" = "stylefocus: error: --from at:0,0: no model under that pixel of the 96x54 first frame (background)" ] ||
  { echo "FAIL: a background pick: $err"; fail=1; }

# A pull between parts: between two segmentation keys the emphasis cross-fades, so the middle
# frame is neither end's.
"$SF" pull "$house" "${common[@]}" --size 96x54 --from 'segment:IfcDoor*=1,*=0' --to 'segment:IfcWindow*=1,*=0' \
  --seconds 1 --fps 5 -o "$WORK/parts/p_%03d.png" || { echo "FAIL: the pull between parts exited $?"; fail=1; }
for end in 000 004; do
  cmp -s "$WORK/parts/p_002.png" "$WORK/parts/p_$end.png" && { echo "FAIL: the middle of the pull between parts is frame $end"; fail=1; }
done
err=$("$SF" pull "$DATA/pull/bad_segment.json" "${common[@]}" -o "$WORK/bad3/f_%05d.png" 2>&1 >/dev/null)
printf '%s' "$err" | grep -q '^stylefocus: error: .*bad_segment.json:8: keyframe 1 (animation.keys\[1\]): focus: no component matches "IfcChimney\*"' ||
  { echo "FAIL: a key's pattern matching nothing does not name the file line and keyframe: $err"; fail=1; }
[ ! -e "$WORK/bad3" ] || { echo "FAIL: a scene with a bad key wrote output"; fail=1; }

err=$("$SF" pull "$DATA/pull/bad_unsorted.json" "${common[@]}" -o "$WORK/bad/f_%05d.png" 2>&1 >/dev/null); rc=$?
[ $rc -ne 0 ] || { echo "FAIL: a bad keyframe exited 0"; fail=1; }
[ "$(printf '%s\n' "$err" | wc -l)" = 1 ] || { echo "FAIL: not one error line: $err"; fail=1; }
printf '%s' "$err" | grep -q '^stylefocus: error: .*bad_unsorted.json:9: keyframe 2 (animation.keys\[2\]): time 1 is not after' ||
  { echo "FAIL: the error does not name the file line and keyframe: $err"; fail=1; }
[ ! -e "$WORK/bad" ] || { echo "FAIL: a bad scene wrote output"; fail=1; }
err=$("$SF" pull "$scene" "${common[@]}" -o "$WORK/bad2/f_%05d.png" --frames 5-12 2>&1 >/dev/null)
printf '%s' "$err" | grep -q '^stylefocus: error: --frames 5-12: must lie within 0-11' || { echo "FAIL: --frames out of range: $err"; fail=1; }
[ $fail = 0 ] && echo "pull sequences: mp4 $n frames at $rate over $dur s; frames alone equal the sequential run's"
exit $fail
