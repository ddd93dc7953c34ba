#!/usr/bin/env bash
# Issue 13, point 1 on the shared models: a 120-frame focus pull across Fallingwater
# (dpix_fallingwater.dae) and across the city (0ad_napata_city_247k.obj), each to MP4 and to a
# PNG sequence: ffprobe sees 120 H.264 frames at 24/1 over 5 s, and a frame from the middle of
# the sequential run equals, byte for byte, the same frame rendered alone with --frames N-N.
# The focus travels along the model's widest horizontal axis, through its centre, from a tenth
# of the way in to nine tenths: the pull a model gets without keyframes or --from / --to. Skips
# (exit 77) when ../shared is not beside the checkout.
set -u
SF=$1; MODELS=$2; WORK=$3
[ -d "$MODELS" ] || { echo "SKIP: $MODELS is absent (the shared assets are not beside the checkout)"; exit 77; }
rm -rf "$WORK"; mkdir -p "$WORK"
common=(--backend cpu --msaa 1 -q --size 960x540 --seconds 5 --fps 24)
fail=0
. "$(dirname "$0")/mp4_probe.sh"
for model in architecture/dpix_fallingwater.dae architecture/0ad_napata_city_247k.obj; do
  path=$MODELS/$model; name=$(basename "${model%.*}")
  [ -f "$path" ] || { echo "SKIP: $path is absent"; exit 77; }
  # Neither keyframes nor --from / --to: the pull across the model (anim::acrossModel).
  pull=("$SF" pull "$path" "${common[@]}")
  "${pull[@]}" -o "$WORK/$name.mp4" --crf 28 || { echo "FAIL: $name: pull to mp4 exited $?"; fail=1; continue; }
  check_mp4 "$WORK/$name.mp4" 120 24/1 5 || fail=1
  n=$mp4_frames rate=$mp4_rate dur=$mp4_seconds
  "${pull[@]}" -o "$WORK/$name/f_%05d.png" || { echo "FAIL: $name: pull to png exited $?"; fail=1; continue; }
  count=$(ls "$WORK/$name" | wc -l)
  [ "$count" = 120 ] || { echo "FAIL: $name: $count PNGs, not 120"; fail=1; }
  "${pull[@]}" -o "$WORK/$name-alone/f_%05d.png" --frames 60-60 || { echo "FAIL: $name: --frames 60-60 exited $?"; fail=1; continue; }
  cmp -s "$WORK/$name/f_00060.png" "$WORK/$name-alone/f_00060.png" ||
    { echo "FAIL: $name: frame 60 alone differs from the sequential run's"; fail=1; }
  cmp -s "$WORK/$name/f_00000.png" "$WORK/$name/f_00119.png" && { echo "FAIL: $name: the first and last frames are the same"; fail=1; }
  [ $fail = 0 ] && echo "$name: the pull across the model; mp4 $n frames at $rate over $dur s; 120 PNGs; frame 60 alone equals the sequential run's"
done
exit $fail
