#!/usr/bin/env bash
# Regenerates the figures of docs/evaluation.md: `stylefocus study` on models of different kinds
# (two focal points each), a contact sheet of each study's stimuli and one of the proxy viewer's
# predicted fixation density (uniform against emphasised) in docs/images/eval/, and the proxy's E_s (BMS and spectral residual saliency) as a markdown table on stdout. Needs
# ../shared/assets for every model but the embedded house (skipped without it).
#   usage: scripts/render-study-figures.sh [BUILD_DIR]
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
SF=${1:-$ROOT/build}/bin/stylefocus
ASSETS=$ROOT/../shared/assets/models
OUT=$ROOT/docs/images/eval
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
[ -x "$SF" ] || { echo "render-study-figures: $SF is not built" >&2; exit 1; }
FONT=/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf
# name | model ("" = the embedded house) | focal point a | focal point b | pictures (no: the
# model's licence is for tests only, ../shared/assets/MANIFEST.md; its numbers alone are kept)
MODELS=(
  "fzk_haus||door=2d:0.35,0.6|roof=2d:0.65,0.3|yes"
  "fallingwater|$ASSETS/architecture/dpix_fallingwater.dae|tower=2d:0.3,0.4|terrace=2d:0.62,0.62|no"
  "temple|$ASSETS/architecture/0ad_hellenes_temple_epic.obj|front=2d:0.3,0.5|back=2d:0.7,0.45|yes"
  "city|$ASSETS/architecture/0ad_napata_city_247k.obj|left=2d:0.25,0.55|right=2d:0.75,0.5|yes"
  "kuka|$ASSETS/mechanical/kuka_kr16_links.obj|base=2d:0.12,0.55|flange=2d:0.88,0.7|yes"
  "teapot|$ASSETS/classic/npm_teapot.obj|handle=2d:0.3,0.5|spout=2d:0.8,0.45|yes"
)
mkdir -p "$OUT"
echo "| model | focal point | type 4 (colour + lines) | 5 (colour) | 6 (lines) | 7 (colour, no lines) | 8 (lines, no colour) |"
echo "|---|---|---|---|---|---|---|"
for m in "${MODELS[@]}"; do
  IFS='|' read -r name model fa fb pictures <<<"$m"
  if [ -n "$model" ] && [ ! -f "$model" ]; then echo "render-study-figures: skipping $name ($model is absent)" >&2; continue; fi
  dir=$WORK/$name
  # shellcheck disable=SC2086
  "$SF" study $model -q --backend cpu --size 640x360 --name "$name" --focus "$fa" --focus "$fb" -o "$dir"
  "$SF" evaluate "$dir/manifest.json" -q --proxy spectral --csv "$dir/proxy_spectral.csv"
  "$SF" evaluate "$dir/manifest.json" -q --proxy bms --draw "$dir/drawn"
  # The table: E_s ratio (test / control) per type, BMS then spectral residual.
  for fp in "${fa%%=*}" "${fb%%=*}"; do
    row="| $name | $fp |"
    for t in 4 5 6 7 8; do
      b=$(awk -F, -v fp="$fp" -v t="$t" '$2 == fp && $3 == t { printf "%.2f", $7 }' "$dir/proxy.csv")
      s=$(awk -F, -v fp="$fp" -v t="$t" '$2 == fp && $3 == t { printf "%.2f", $7 }' "$dir/proxy_spectral.csv")
      row="$row $b / $s |"
    done
    echo "$row"
  done
  [ "$pictures" = yes ] || { echo "rendered $name (numbers only)" >&2; continue; }
  # The sheet: the controls and both E maps on top, each focal point's types 4-8 below it.
  label() { echo "drawtext=fontfile=$FONT:text='${1//:/\\:}':x=8:y=8:fontsize=18:fontcolor=black:box=1:boxcolor=white@0.7"; }
  a=${fa%%=*}; b=${fb%%=*}
  inputs=(); filters=""; i=0
  add() {  # add FILE LABEL
    inputs+=(-i "$dir/$1")
    filters+="[$i]scale=384:216,format=rgb24,$(label "$2")[v$i];"
    i=$((i + 1))
  }
  add 1-uniform.png "1 uniform"; add 2-uniform-colour-no-lines.png "2 uniform colour, no lines"
  add 3-uniform-lines-no-colour.png "3 uniform lines, no colour"; add "emphasis-$a.png" "E(p) $a"; add "emphasis-$b.png" "E(p) $b"
  for fp in "$a" "$b"; do
    add "4-emphasis-$fp.png" "4 $fp: colour + lines"; add "5-emphasis-colour-uniform-lines-$fp.png" "5 $fp: colour"
    add "6-emphasis-lines-uniform-colour-$fp.png" "6 $fp: lines"; add "7-emphasis-colour-no-lines-$fp.png" "7 $fp: colour, no lines"
    add "8-emphasis-lines-no-colour-$fp.png" "8 $fp: lines, no colour"
  done
  layout=""
  for r in 0 1 2; do for c in 0 1 2 3 4; do layout+="$((c * 384))_$((r * 216))|"; done; done
  stack=""; for k in $(seq 0 14); do stack+="[v$k]"; done
  ffmpeg -loglevel error -y "${inputs[@]}" -filter_complex "${filters}${stack}xstack=inputs=15:layout=${layout%|}" \
    -q:v 3 "$OUT/${name}_study.jpg"
  # Where the proxy viewer (BMS) predicts the eye goes: the uniform control, then colour and lines
  # emphasised at each focal point.
  p=$dir/drawn/$name
  ffmpeg -loglevel error -y -i "$p/1-uniform.predicted.png" -i "$p/4-emphasis-$a.predicted.png" -i "$p/4-emphasis-$b.predicted.png" \
    -filter_complex "[0]scale=512:288,format=rgb24,$(label "1 uniform: predicted")[x];[1]scale=512:288,format=rgb24,$(label "4 $a: predicted")[y];[2]scale=512:288,format=rgb24,$(label "4 $b: predicted")[z];[x][y][z]hstack=3" \
    -q:v 3 "$OUT/${name}_predicted.jpg"
  echo "rendered $name" >&2
done
echo "wrote $(ls "$OUT" | wc -l) sheets in docs/images/eval/" >&2
