#!/usr/bin/env bash
# The study of Cole et al. 2006, §4.1, end to end on the embedded house: `stylefocus study` writes
# the thirteen stimuli, two E maps and a manifest; a fixation log in which the viewers of the
# emphasised versions look at the focal point and those of the controls anywhere gives, through
# `stylefocus evaluate`, every test type above its control with p < 0.05, the same numbers on a
# second run, and CSV tables.
#
# usage: study_evaluate.sh STYLEFOCUS WORK_DIR
set -eu
SF=$1; WORK=$2
rm -rf "$WORK"; mkdir -p "$WORK"
cd "$WORK"
fail() { echo "FAIL: $*"; exit 1; }

"$SF" study -o study --size 320x180 --msaa 1 --focus door=2d:0.3,0.6 --focus roof=2d:0.7,0.3 >study.out 2>study.err \
  || fail "study: $(cat study.err)"
n=$(ls study | wc -l)
[ "$n" -eq 19 ] || fail "study/ holds $n files, expected 13 stimuli + 2 x (pfm + png) + manifest + proxy.csv: $(ls study | tr '\n' ' ')"
grep -q '"format": "stylefocus-study"' study/manifest.json || fail "no manifest"
[ "$(grep -c '"file"' study/manifest.json)" -eq 13 ] || fail "the manifest does not list 13 stimuli"
for f in $(grep -o '"file": "[^"]*"' study/manifest.json | cut -d'"' -f4); do
  [ -s "study/$f" ] || fail "missing stimulus $f"
done
grep -q "proxy viewer" study.out || fail "study printed no proxy table: $(cat study.out)"
[ "$(wc -l <study/proxy.csv)" -eq 11 ] || fail "proxy.csv: expected a header and 10 rows"
echo "ok   study: 13 stimuli, E maps, manifest, proxy table"

# The log: 6 viewers per stimulus, 12 fixations of 0.25 s each; on a test stimulus every fixation
# near its focal point (door 96,108; roof 224,54), on a control one spread over the picture.
awk -v seed=4 'BEGIN {
  srand(seed); print "viewer,image,t,x,y,duration"; v = 0
}
/"file"/ { split($0, q, "\""); file = q[4] }
/"type"/ { gsub(/[^0-9]/, "", $0); type = $0 }
/"what"/ {
  fp = file ~ /-door\.png$/ ? "door" : (file ~ /-roof\.png$/ ? "roof" : "")
  for (k = 0; k < 6; k++) {
    v++
    for (i = 0; i < 12; i++) {
      if (type >= 4) { cx = fp == "door" ? 96 : 224; cy = fp == "door" ? 108 : 54; x = cx + 20 * (rand() - 0.5); y = cy + 20 * (rand() - 0.5) }
      else { x = 320 * rand(); y = 180 * rand() }
      printf "v%d,%s,%.2f,%.1f,%.1f,0.25\n", v, file, i * 0.3, x, y
    }
  }
}' study/manifest.json >log.csv
[ "$(wc -l <log.csv)" -eq $((1 + 13 * 6 * 12)) ] || fail "the log was not made: $(head -3 log.csv)"

"$SF" evaluate study/manifest.json --fixations log.csv --permutations 2000 --csv cond.csv --paths-csv paths.csv \
  >eval.out 2>eval.err || fail "evaluate: $(cat eval.err)"
"$SF" evaluate study/manifest.json --fixations log.csv --permutations 2000 >eval2.out 2>&1 || fail "evaluate, again"
cmp -s <(grep -v '^wrote' eval.out) eval2.out || fail "a second run printed other numbers: $(diff <(grep -v '^wrote' eval.out) eval2.out)"
[ "$(wc -l <cond.csv)" -eq 6 ] || fail "cond.csv: expected a header and 5 conditions: $(cat cond.csv)"
# Every condition: E_f of the tests above the controls', p < 0.05.
awk -F, 'NR > 1 { if (!($5 > $6 && $8 < 0.05)) { print "type " $1 ": E_f " $5 " against " $6 ", p " $8; bad = 1 } }
         END { exit bad }' cond.csv || fail "a condition is not above its control: $(cat cond.csv)"
# The paths: 10 test stimuli x 6 viewers, and 3 controls x 6 viewers under each of 2 focal points.
[ "$(wc -l <paths.csv)" -eq $((1 + 10 * 6 + 3 * 6 * 2)) ] || fail "paths.csv has $(wc -l <paths.csv) lines"
echo "ok   evaluate: $(sed -n 2p cond.csv)"

# Pictures to look at: each stimulus with its viewers' paths (13, every stimulus has viewers),
# and with the proxy each with its predicted density (13).
"$SF" evaluate study/manifest.json --fixations log.csv --permutations 100 --proxy bms --draw drawn -q || fail "evaluate --draw"
nf=$(ls drawn/fzk_haus/*.fixations.png | wc -l); np=$(ls drawn/fzk_haus/*.predicted.png | wc -l)
[ "$nf" -eq 13 ] && [ "$np" -eq 13 ] || fail "--draw wrote $nf path pictures and $np predicted ones, expected 13 and 13"
[ "$(ffprobe -v error -select_streams v -show_entries stream=width,height -of csv=p=0 drawn/fzk_haus/4-emphasis-door.fixations.png)" = "320,180" ] \
  || fail "a path picture is not the stimulus's size"
echo "ok   evaluate --draw: $nf path pictures, $np predicted densities"

# A second study into the same folder: its manifest names its own stimuli (files of the same
# names are replaced, all together; others are left).
"$SF" study -o study --size 160x90 --msaa 1 --focus 2d:0.5,0.5 -q || fail "study again"
[ "$(grep -c '"file"' study/manifest.json)" -eq 8 ] || fail "the second study's manifest should list 3 + 5 stimuli"
echo "ok   a second study over the first"

# A composition against its photo (Chen et al.): the outer region smoothed under a radial
# importance map moves the predicted viewer (spectral residual, which no map here came from)
# toward the important centre: E_s above the photo's.
ffmpeg -loglevel quiet -y -f lavfi -i testsrc2=size=320x240 -frames:v 1 photo.png || fail "ffmpeg test picture"
"$SF" compose photo.png -o composed.png --styles original,smooth --importance radial:0.5,0.5,0.6,0.6 \
  --importance-out importance.png -q || fail "compose"
"$SF" evaluate --image composed.png --control photo.png --emphasis importance.png --proxy spectral --csv pair.csv >pair.out \
  || fail "evaluate --image"
awk -F, 'NR == 2 { exit !($3 > 1.05) }' pair.csv || fail "the smoothed surround did not move the predicted viewer in: $(cat pair.csv)"
echo "ok   evaluate --image: $(sed -n 2p pair.csv)"
