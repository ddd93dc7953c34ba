#!/usr/bin/env bash
# Issue 13, point 2 (small): a pull split for render farms gives the frames of one sequential run,
# byte for byte — two shards run by the GNU parallel recipe of docs/focus.md (xargs -P, the same
# command line, where parallel is not installed), a --chunk run, and scripts/slurm-pull.sbatch
# with SLURM_ARRAY_TASK_ID/COUNT set by hand; `stylefocus encode` assembles the shards; a run
# killed mid-frame and resumed with --resume completes without re-rendering finished frames and
# leaves no partial frame.
set -u
SF=$1; DATA=$2; SBATCH=$3; WORK=$4
rm -rf "$WORK"; mkdir -p "$WORK"
scene=$DATA/pull/house_pull.json
common=(--backend cpu --msaa 1 -q)
fail=0
same() {  # same DIR WHAT: DIR holds the 12 frames of the sequential run, byte for byte
  local d=$1 what=$2 k
  [ "$(ls "$d" | wc -l)" = 12 ] || { echo "FAIL: $what wrote $(ls "$d" | wc -l) frames, not 12"; fail=1; return; }
  for k in $(seq 0 11); do
    local name; name=$(printf 'f_%05d.png' "$k")
    cmp -s "$WORK/seq/$name" "$d/$name" || { echo "FAIL: $what: $name differs from the sequential run's"; fail=1; }
  done
}
"$SF" pull "$scene" "${common[@]}" -o "$WORK/seq/f_%05d.png" || { echo "FAIL: sequential pull exited $?"; exit 1; }

# The GNU parallel recipe: parallel -j2 stylefocus pull SCENE -o 'par/f_%05d.png' --shard {}/2 ::: 0 1
if command -v parallel >/dev/null; then
  parallel -j2 "$SF" pull "$scene" "${common[@]}" -o "$WORK/par/f_%05d.png" --shard {}/2 ::: 0 1 || { echo "FAIL: parallel"; fail=1; }
  how="GNU parallel"
else
  printf '%s\n' 0 1 | xargs -P2 -I{} "$SF" pull "$scene" "${common[@]}" -o "$WORK/par/f_%05d.png" --shard {}/2 || { echo "FAIL: xargs -P2"; fail=1; }
  how="xargs -P2 (GNU parallel is not installed)"
fi
same "$WORK/par" "two shards ($how)"

"$SF" pull "$scene" "${common[@]}" -o "$WORK/chunk/f_%05d.png" --chunk 5 || { echo "FAIL: --chunk 5 exited $?"; fail=1; }
same "$WORK/chunk" "--chunk 5"
for i in 1 2; do  # a three-task array counted from 1 (sbatch --array=1-3), task 3 first
  SLURM_ARRAY_TASK_ID=$((4 - i)) SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_COUNT=3 STYLEFOCUS=$SF \
    bash "$SBATCH" "$scene" "$WORK/slurm" "${common[@]}" --chunk 2 || { echo "FAIL: slurm task $((4 - i)) exited $?"; fail=1; }
done
[ "$(ls "$WORK/slurm" | wc -l)" -lt 12 ] || { echo "FAIL: two of three Slurm tasks wrote every frame"; fail=1; }
SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_COUNT=3 STYLEFOCUS=$SF \
  bash "$SBATCH" "$scene" "$WORK/slurm" "${common[@]}" --chunk 2 || { echo "FAIL: slurm task 1 exited $?"; fail=1; }
same "$WORK/slurm" "the Slurm array job"
bash "$SBATCH" "$scene" "$WORK/slurm" 2>/dev/null && { echo "FAIL: the Slurm script ran outside an array job"; fail=1; }

"$SF" encode -q "$WORK/slurm/f_%05d.png" -o "$WORK/slurm.mp4" --fps 6 || { echo "FAIL: encode exited $?"; fail=1; }
n=$(ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=nb_read_frames -of csv=p=0 "$WORK/slurm.mp4")
[ "$n" = 12 ] || { echo "FAIL: the encoded shards hold $n frames, not 12"; fail=1; }
rm "$WORK/slurm/f_00004.png"
err=$("$SF" encode "$WORK/slurm/f_%05d.png" -o "$WORK/gap.mp4" 2>&1); 
printf '%s' "$err" | grep -q "frame 4 .* is missing" || { echo "FAIL: encode over a gap: $err"; fail=1; }
[ ! -e "$WORK/gap.mp4" ] || { echo "FAIL: encode over a gap wrote a video"; fail=1; }

# Killed mid-run (SIGKILL while it draws or writes), then resumed. Slower frames (4 samples, twice
# the size) so that the kill lands mid-run; compared with a sequential run of the same.
slow=(--backend cpu --msaa 4 --size 320x180 -q)
"$SF" pull "$scene" "${slow[@]}" -o "$WORK/seq4/f_%05d.png" || { echo "FAIL: sequential pull exited $?"; fail=1; }
"$SF" pull "$scene" "${slow[@]}" -o "$WORK/kill/f_%05d.png" &
pid=$!
for _ in $(seq 1 400); do
  [ "$(ls "$WORK/kill" 2>/dev/null | grep -c '^f_')" -ge 4 ] && break
  sleep 0.02
done
kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
had=$(ls "$WORK/kill" | grep -c '^f_')
out=$("$SF" pull "$scene" --backend cpu --msaa 4 --size 320x180 -o "$WORK/kill/f_%05d.png" --resume 2>&1) ||
  { echo "FAIL: --resume exited $?: $out"; fail=1; }
printf '%s' "$out" | grep -q "pull: $((12 - had)) frames written, $had already there" ||
  { echo "FAIL: --resume after $had frames: $out"; fail=1; }
for k in $(seq 0 11); do
  name=$(printf 'f_%05d.png' "$k")
  cmp -s "$WORK/seq4/$name" "$WORK/kill/$name" || { echo "FAIL: resumed $name differs from the sequential run's"; fail=1; }
done
[ "$(ls "$WORK/kill" | grep -c '^f_')" = 12 ] || { echo "FAIL: a stray frame file after the resume"; fail=1; }
[ $fail = 0 ] && echo "pull farm: shards ($how), chunks and the Slurm array equal the sequential run; killed after $had frames, resumed the other $((12 - had))"
exit $fail
