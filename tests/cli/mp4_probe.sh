# Sourced by the pull tests: checks an MP4 with ffprobe.
#   check_mp4 FILE FRAMES RATE SECONDS   e.g. check_mp4 pull.mp4 120 24/1 5
# Prints one FAIL line per mismatch and returns 1 if any; sets mp4_frames, mp4_rate, mp4_seconds.
check_mp4() {
  local file=$1 frames=$2 rate=$3 seconds=$4 codec bad=0
  mp4_frames=$(ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=nb_read_frames -of csv=p=0 "$file")
  mp4_rate=$(ffprobe -v error -select_streams v:0 -show_entries stream=r_frame_rate -of csv=p=0 "$file")
  codec=$(ffprobe -v error -select_streams v:0 -show_entries stream=codec_name -of csv=p=0 "$file")
  mp4_seconds=$(ffprobe -v error -show_entries format=duration -of csv=p=0 "$file")
  [ "$mp4_frames" = "$frames" ] || { echo "FAIL: $file has $mp4_frames frames, not $frames"; bad=1; }
  [ "$mp4_rate" = "$rate" ] || { echo "FAIL: $file's rate is $mp4_rate, not $rate"; bad=1; }
  [ "$codec" = h264 ] || { echo "FAIL: $file's codec is $codec, not h264"; bad=1; }
  awk -v d="$mp4_seconds" -v s="$seconds" 'BEGIN { exit !(d > s - 0.05 && d < s + 0.05) }' ||
    { echo "FAIL: $file lasts $mp4_seconds s, not $seconds"; bad=1; }
  return $bad
}
