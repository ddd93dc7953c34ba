#!/usr/bin/env bash
# Regenerates docs/gallery.md and docs/images/gallery/: every built-in style on four models of
# different kinds, with a 2D focus on the left and on the right, so that a reader sees at a
# glance what each style does and how its emphasis moves. Needs ../shared/assets for three of the
# models (their licences allow rendered images with credit; see the page's footer).
#   usage: scripts/render-gallery.sh [BUILD_DIR]
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
SF=${1:-$ROOT/build}/bin/stylefocus
ASSETS=$ROOT/../shared/assets/models
OUT=$ROOT/docs/images/gallery
PAGE=$ROOT/docs/gallery.md
[ -x "$SF" ] || { echo "render-gallery: $SF is not built" >&2; exit 1; }
# name | model ("" = the embedded default scene) | focus left | focus right
MODELS=(
  "fzk_haus||2d:0.3,0.5|2d:0.7,0.5"
  "city|$ASSETS/architecture/0ad_napata_city_247k.obj|2d:0.25,0.55|2d:0.75,0.5"
  "temple|$ASSETS/architecture/0ad_hellenes_temple_epic.obj|2d:0.3,0.5|2d:0.7,0.5"
  "teapot|$ASSETS/classic/npm_teapot.obj|2d:0.35,0.55|2d:0.65,0.5"
)
mapfile -t STYLES < <(ls "$ROOT/assets/styles" | sed -n 's/\.json$//p')
mkdir -p "$OUT"
{
  echo "# Gallery: the built-in styles"
  echo
  echo "Each built-in style (\`--style NAME\`) on four models, with a 2D focus on the left and on the"
  echo "right (\`--focus 2d:U,V\`); \`uniform\` is the paper's control condition, emphasis switched off."
  echo "640×360 on the CPU backend; regenerate with \`scripts/render-gallery.sh\`."
  echo
} >"$PAGE"
for m in "${MODELS[@]}"; do
  IFS='|' read -r name model left right <<<"$m"
  if [ -n "$model" ] && [ ! -f "$model" ]; then echo "render-gallery: skipping $name ($model is absent)" >&2; continue; fi
  { echo "## $name"; echo; echo "| style | focus left | focus right |"; echo "|---|---|---|"; } >>"$PAGE"
  for s in "${STYLES[@]}"; do
    row="| \`$s\` |"
    for side in left right; do
      focus=$left; [ $side = right ] && focus=$right
      img="$OUT/${name}_${s}_${side}.jpg"
      # shellcheck disable=SC2086
      "$SF" render $model -q --backend cpu --size 640x360 --style "$s" --focus "$focus" -o "$img"
      row="$row ![${name} ${s} focus ${side}](images/gallery/${name}_${s}_${side}.jpg) |"
    done
    echo "$row" >>"$PAGE"
    echo "rendered $name / $s" >&2
  done
  echo >>"$PAGE"
done
cat >>"$PAGE" <<'MD'
Models: FZK-Haus (KIT, the project's embedded scene; see assets/LICENSES.md); the Napata city
crop and the Hellenes temple from 0 A.D. (Wildfire Games, CC-BY-SA-3.0); the Utah teapot
(Newell 1975, public domain). Renders of them carry the same terms.
MD
echo "wrote $PAGE and $(ls "$OUT" | wc -l) images in docs/images/gallery/"
