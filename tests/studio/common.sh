# Shared by the studio tests: the arguments, the output folder, and the studio run under Xvfb.
#   studio.sh STUDIO STYLEFOCUS STUDIO_CHECK DATA OUT
set -euo pipefail
STUDIO=$1 SF=$2 CHECK=$3 DATA=$4 OUT=$5
if ! command -v xvfb-run >/dev/null; then
  echo "SKIP: xvfb-run is not installed (apt-get install xvfb): the studio tests need a display"
  exit 77
fi
rm -rf "$OUT" && mkdir -p "$OUT"
cd "$OUT"
fail() { echo "FAIL: $*" >&2; exit 1; }
# studio ARGS...: the studio in a 1280x720 window on a fresh X server.
studio() { xvfb-run -a -s "-screen 0 1280x720x24" "$STUDIO" --size 1280x720 --backend cpu "$@"; }
# Each screenshot exists and differs from the one before it.
check_screenshots() {
  local prev=""
  for s in "$@"; do
    [[ -s $s ]] || fail "no screenshot $s"
    if [[ -n $prev ]] && cmp -s "$prev" "$s"; then fail "$s shows no change from $prev"; fi
    prev=$s
  done
}
# The viewport of a 1280x720 window (x 345-1280, y 23-545), well inside.
VIEWPORT="360 40 900 480"
# mean_diff A B: the mean difference (of 255) of two screenshots inside the viewport.
mean_diff() {
  # shellcheck disable=SC2086
  "$CHECK" diff "$1" "$2" $VIEWPORT || fail "no diff of $1 and $2"
}
